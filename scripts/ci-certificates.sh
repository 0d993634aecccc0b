#!/usr/bin/env bash
# ci-certificates.sh: regenerate the certificates into a temporary folder, re-prove them with
# `subdivcert check`, and compare them with the committed tree with `subdivcert diff`.
# It fails (exit 1) with a Markdown summary when a claim changed or a certificate does not
# re-prove, and exits 2 on bad input.  The recipe and a GitHub Actions example: docs/ci.md.
set -euo pipefail

usage() {
  cat <<'EOF'
usage: scripts/ci-certificates.sh [--committed DIR] [--only NAMES] [--jobs N] [--python PY]
                                  [--regenerate CMD] [--markdown FILE] [--strict] [--keep]

  --committed DIR   the committed tree to compare against (default: generated)
  --only NAMES      regenerate only these producers (comma-separated: core,dfh2005,clly2006,figures);
                    the rest of the committed tree is copied unchanged, as `reproduce --only` keeps it
  --jobs N          worker processes for `subdivcert reproduce` (default 2)
  --python PY       the Python that has subdivcert installed (default: $PYTHON, ./.venv/bin/python, python3)
  --regenerate CMD  your own producer instead of `subdivcert reproduce`: a shell command that writes
                    the tree into "$1" (also $SUBDIVCERT_OUT), e.g. 'python make_certs.py --out "$1"'
  --markdown FILE   also write the Markdown summary to FILE (e.g. to post it as a pull-request comment)
  --strict          fail also when only proofs or bytes changed (the determinism promise)
  --keep            keep the temporary folder and print its path

exit: 0 every certificate re-proved and no semantic change; 1 regeneration failed, a certificate
did not re-prove, or a claim changed (the summary says which); 2 bad input.
The summary is printed on stdout and, under GitHub Actions, appended to $GITHUB_STEP_SUMMARY.
EOF
}

die() { echo "ci-certificates: $*" >&2; exit 2; }

committed=generated only="" jobs=2 python="${PYTHON:-}" regen="" md_out="" strict="" keep=0
while [ $# -gt 0 ]; do
  case "$1" in
    --committed) [ $# -ge 2 ] || die "--committed needs a directory"; committed=$2; shift 2 ;;
    --only) [ $# -ge 2 ] || die "--only needs producer names"; only=$2; shift 2 ;;
    --jobs) [ $# -ge 2 ] || die "--jobs needs a number"; jobs=$2; shift 2 ;;
    --python) [ $# -ge 2 ] || die "--python needs an interpreter"; python=$2; shift 2 ;;
    --regenerate) [ $# -ge 2 ] || die "--regenerate needs a command"; regen=$2; shift 2 ;;
    --markdown) [ $# -ge 2 ] || die "--markdown needs a file"; md_out=$2; shift 2 ;;
    --strict) strict=--strict; shift ;;
    --keep) keep=1; shift ;;
    -h|--help) usage; exit 0 ;;
    *) die "unknown argument '$1' (see --help)" ;;
  esac
done

if [ -z "$python" ]; then
  if [ -x .venv/bin/python ]; then python=.venv/bin/python; else python=python3; fi
fi
[ -d "$committed" ] || die "the committed tree '$committed' is not a directory"
case "$jobs" in ''|*[!0-9]*) die "--jobs must be a positive integer (got '$jobs')" ;; esac
[ -n "$only" ] && [ -n "$regen" ] && die "--only applies to subdivcert reproduce, not to --regenerate"
"$python" -c "import subdivcert.diff" 2>/dev/null || die "'$python' cannot import subdivcert (give --python)"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/subdivcert-ci.XXXXXX")
if [ "$keep" = 1 ]; then echo "ci-certificates: keeping $tmp" >&2; else trap 'rm -rf "$tmp"' EXIT; fi
out="$tmp/generated"
summary="$tmp/summary.md"

# publish FILE: the summary goes to stdout, to --markdown FILE and to the GitHub job summary
publish() {
  cat "$1"
  if [ -n "$md_out" ]; then cp "$1" "$md_out"; fi
  if [ -n "${GITHUB_STEP_SUMMARY:-}" ]; then cat "$1" >> "$GITHUB_STEP_SUMMARY"; fi
}

# fail TITLE LOG: a Markdown note with the last lines of LOG, then exit 1
fail() {
  { echo "### subdivcert CI: $1"; echo; echo '```'; tail -n 40 "$2"; echo '```'; } > "$summary"
  publish "$summary"
  exit 1
}

# 1. regenerate into the temporary folder
if [ -n "$regen" ]; then
  mkdir -p "$out"
  echo "ci-certificates: regenerating with: $regen" >&2
  SUBDIVCERT_OUT="$out" sh -c "$regen" ci-certificates "$out" > "$tmp/regenerate.log" 2>&1 \
    || fail "regeneration failed ($regen)" "$tmp/regenerate.log"
else
  if [ -n "$only" ]; then
    mkdir -p "$out" && cp -R "$committed/." "$out"
    set -- --only "$only"
  else
    mkdir -p "$out"
    set --
  fi
  echo "ci-certificates: subdivcert reproduce --out $out --jobs $jobs $*" >&2
  "$python" -m subdivcert reproduce --out "$out" --jobs "$jobs" "$@" > "$tmp/regenerate.log" 2>&1 \
    || fail "regeneration failed (subdivcert reproduce)" "$tmp/regenerate.log"
fi

# 2. re-prove the regenerated certificates with the independent checker
check_args=()
if [ -n "$only" ]; then
  IFS=',' read -r -a names <<< "$only"
  for name in "${names[@]}"; do
    if [ -d "$out/certificates/$name" ]; then check_args+=(--all "$out/certificates/$name"); fi
  done
else
  check_args=(--all "$out")
fi
if [ ${#check_args[@]} -gt 0 ]; then
  echo "ci-certificates: subdivcert check ${check_args[*]}" >&2
  "$python" -m subdivcert check "${check_args[@]}" > "$tmp/check.log" 2>&1 \
    || fail "a regenerated certificate does not re-prove (subdivcert check)" "$tmp/check.log"
  tail -n 1 "$tmp/check.log" >&2
else
  echo "ci-certificates: the regenerated producers wrote no certificates to check" >&2
fi

# 3. compare with the committed tree
set +e
"$python" -m subdivcert diff --markdown $strict "$committed" "$out" > "$summary" 2> "$tmp/diff.err"
rc=$?
set -e
case $rc in
  0) publish "$summary"; echo "ci-certificates: no semantic change against $committed" >&2; exit 0 ;;
  1) publish "$summary"; echo "ci-certificates: the certificates changed against $committed (summary above)" >&2; exit 1 ;;
  *) cat "$tmp/diff.err" >&2; exit 2 ;;
esac
