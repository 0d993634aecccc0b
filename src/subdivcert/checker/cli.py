"""``python -m subdivcert.checker [PATH...] [--all DIR] [--sample N] [--jobs N] [--verbose]``.

Exit codes: 0 every certificate re-proved; 1 some certificate not re-proved
(each named, with the reason); 2 unreadable input (or bad arguments).
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from . import parallel
from .core import FORMAT
from .result import CertificateFormatError


class _Usage(Exception):
    pass


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise _Usage(message)


def _parser() -> argparse.ArgumentParser:
    p = _Parser(prog="python -m subdivcert.checker",
                description="Independent checker: re-proves subdivcert certificates from the mask alone (standard library only).",
                epilog="example:\n  python -m subdivcert.checker --all generated --sample 20",
                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("paths", nargs="*", metavar="PATH", help="certificate JSON files")
    p.add_argument("--all", metavar="DIR", action="append", default=[], help="every certificate (*.json) under DIR")
    p.add_argument("--sample", type=int, metavar="N",
                   help="a deterministic sample of exactly N files (see sample()); without paths it samples ./generated")
    p.add_argument("--jobs", "-j", type=int, metavar="N", default=None,
                   help="check N files at a time (default: all cores)")
    p.add_argument("--verbose", "-v", action="store_true", help="print every re-proved sub-claim")
    return p


def _kind_of(path: Path) -> str:
    try:
        obj = json.loads(path.read_text("utf-8"))
        return str(obj.get("kind", ""))
    except Exception:
        return ""


def sample(paths: list[Path], n: int) -> list[Path]:
    """Exactly ``min(n, len(paths))`` files, deterministic and spread over kinds and papers.

    The files are grouped by (folder, kind); the groups take turns (sorted order) until n
    files are chosen, and each group's files are taken evenly spaced in sorted order."""
    paths = sorted(set(paths))
    groups: dict[tuple[str, str], list[Path]] = {}
    for p in paths:
        groups.setdefault((str(p.parent), _kind_of(p)), []).append(p)
    keys = sorted(groups)
    quota = {k: 0 for k in keys}
    left = min(n, len(paths))
    while left:
        for k in keys:
            if left and quota[k] < len(groups[k]):
                quota[k] += 1
                left -= 1
    out = []
    for k in keys:
        g, q = groups[k], quota[k]
        out += [g[(2 * i + 1) * len(g) // (2 * q)] for i in range(q)]
    return sorted(out)


def _collect(dirs) -> tuple[list[Path], int]:
    out, skipped = [], 0
    for d in dirs:
        root = Path(d)
        if not root.is_dir():
            raise CertificateFormatError(f"--all {d}: not a directory")
        for p in sorted(root.rglob("*.json")):
            if p.name.startswith("."):
                continue
            try:  # skip other JSON documents (MANIFEST.json, tables as JSON); corrupt files are kept and reported
                obj = json.loads(p.read_text("utf-8"))
                if isinstance(obj, dict) and (obj.get("format", FORMAT) != FORMAT or ("format" not in obj and "kind" not in obj)):
                    skipped += 1
                    continue
            except Exception:
                pass
            out.append(p)
    return out, skipped


def main(argv=None, progress=None) -> int:
    """Run the checker on ``argv``; ``progress(i, n, path)`` (optional, display only)
    is called before each file is re-proved."""
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        args = _parser().parse_args(argv)
    except _Usage as e:
        print(f"subdivcert.checker: {e} (see --help)", file=sys.stderr)
        return 2
    except SystemExit as e:  # --help
        return int(e.code or 0) if isinstance(e.code, int) else 0
    if args.jobs is not None and args.jobs < 1:
        print("subdivcert.checker: --jobs must be >= 1", file=sys.stderr)
        return 2
    if args.sample is not None and args.sample < 1:
        print("subdivcert.checker: --sample must be >= 1", file=sys.stderr)
        return 2
    if args.sample is not None and not args.paths and not args.all:
        args.all = ["generated"]  # `--sample N` alone samples the regenerated tree
        if not Path("generated").is_dir():
            print("subdivcert.checker: --sample without paths needs ./generated (or give --all DIR)", file=sys.stderr)
            return 2
    try:
        found, skipped = _collect(args.all)
    except CertificateFormatError as e:
        print(f"subdivcert.checker: {e}", file=sys.stderr)
        return 2
    paths = [Path(p) for p in args.paths] + found
    if not paths:
        print("subdivcert.checker: no certificate files given (PATH..., --all DIR)", file=sys.stderr)
        return 2
    if args.sample is not None:
        n_all = len(paths)
        paths = sample(paths, args.sample)
        print(f"sample: {len(paths)} of {n_all} certificate files (spread over folders and kinds)")
    results = parallel.results(paths, args.jobs)  # in the order of paths (--jobs: several at a time)
    n_ok = n_fail = n_bad = 0
    hyps: list[str] = []
    for i, p in enumerate(paths):
        if progress is not None:
            progress(i, len(paths), p)
        try:
            res = next(results)[1]()
        except CertificateFormatError as e:
            n_bad += 1
            print(f"UNREADABLE {e}")
            print(f"subdivcert.checker: {e}", file=sys.stderr)
            continue
        except Exception as e:  # a checker bug must not pass as a proof, nor print a traceback
            n_fail += 1
            print(f"FAIL {p}: checker error {type(e).__name__}: {e}")
            continue
        if res.ok:
            n_ok += 1
            print(f"OK   {p}")
            print(f"     claim: {res.claim}")
            for h in res.hypotheses:
                print(f"     relies on: {h}")
                if h not in hyps:
                    hyps.append(h)
            if args.verbose:
                for c in res.checked:
                    print(f"     re-proved: {c}")
        else:
            n_fail += 1
            print(f"FAIL {p}: {'; '.join(res.reasons)}")
            print(f"     claim: {res.claim}")
    if skipped:
        print(f"(skipped {skipped} JSON files that are not certificates)")
    print(f"{n_ok} re-proved, {n_fail} not re-proved, {n_bad} unreadable")
    return 2 if n_bad else (1 if n_fail else 0)
