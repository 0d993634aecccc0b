"""``python -m subdivcert.checker [PATH...] [--all DIR] [--claims CSV] [--sample N] [--jobs N] [--quiet | --verbose] [--json]``.

* a PATH that is a directory means ``--all PATH``;
* ``--all DIR`` accounts for every file of the tree (:mod:`.tree`: MANIFEST.json verified,
  every ``.json`` a certificate or a listed non-certificate), re-proves every certificate, and
  ties the ledger ``claims.csv`` beside the manifest to them (:mod:`.claims`);
* ``--claims CSV`` alone ties the ledger rows to the certificate files' contents without
  re-proving them (that is ``--all``'s job on the same files), so it runs in seconds.

Exit codes: 0 everything re-proved and accounted for; 1 some certificate not re-proved, a tree
or manifest inconsistency, or a ledger row not tied to its certificate (each named, with the
reason); 2 bad arguments, or a certificate file given as PATH that is unreadable.
"""
from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path

from . import claims as claims_mod
from . import parallel, tree
from .core import FORMAT
from .kinds import KINDS
from .result import CertificateFormatError

SCHEMA = "subdivcert-check/1"


class _Usage(Exception):
    pass


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise _Usage(message)


def _parser(prog: str = "python -m subdivcert.checker") -> argparse.ArgumentParser:
    p = _Parser(prog=prog,
                description="Independent checker: re-proves subdivcert certificates from the mask alone (standard library only).",
                epilog=("examples:\n  %(prog)s generated                     # = --all generated\n"
                        "  %(prog)s --all generated --sample 20 --quiet\n"
                        "  %(prog)s --claims generated/claims.csv    # ledger rows vs certificate contents (no re-proof)\n"
                        "  %(prog)s generated/certificates/core/dfh_C2.json --verbose\n"
                        "exit 0: every certificate re-proved and every file accounted for; 1: something failed (named);\n"
                        "2: bad arguments or an unreadable certificate file given as PATH."),
                formatter_class=argparse.RawDescriptionHelpFormatter)
    add_arguments(p)
    return p


def add_arguments(p) -> None:
    """The checker's options (shared with ``subdivcert check``)."""
    p.add_argument("paths", nargs="*", metavar="PATH", help="certificate JSON files; a directory means --all DIR")
    p.add_argument("--all", metavar="DIR", action="append", default=[],
                   help="every file under DIR: MANIFEST.json verified, every .json a certificate (re-proved) or a listed "
                        "non-certificate, and DIR's claims.csv tied to the certificates")
    p.add_argument("--claims", metavar="CSV", action="append", default=[],
                   help="tie every ledger row that names a certificate to it (without --all: to the file contents, no re-proof)")
    p.add_argument("--sample", type=int, metavar="N",
                   help="re-prove a deterministic sample of exactly N certificates, spread over folders and kinds (see sample()); "
                        "without paths it samples ./generated")
    p.add_argument("--jobs", "-j", type=int, metavar="N", default=None,
                   help="re-prove N files at a time in worker processes (default: all cores; 1: in this process)")
    p.add_argument("--verbose", "-v", action="store_true", help="also print every re-proved sub-claim")
    p.add_argument("--quiet", "-q", action="store_true", help="print only failures and a one-line total")
    p.add_argument("--json", action="store_true", help=f"one JSON summary on stdout (schema {SCHEMA}), one entry per file")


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


class _Out:
    """Text output honouring --quiet / --json (JSON is assembled and printed once at the end)."""

    def __init__(self, quiet: bool, as_json: bool):
        self.quiet, self.json = quiet, as_json

    def info(self, line: str) -> None:
        if not (self.quiet or self.json):
            print(line)

    def fail(self, line: str) -> None:
        if not self.json:
            print(line)


def main(argv=None, prog: str = "python -m subdivcert.checker", progress=None) -> int:
    """Run the checker on ``argv``; ``progress(i, n, path)`` (optional, display only) is called
    before each file is re-proved."""
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        args = _parser(prog).parse_args(argv)
    except _Usage as e:
        print(f"{prog.split()[-1] if prog.startswith('python') else prog}: {e} (see --help)", file=sys.stderr)
        return 2
    except SystemExit as e:  # --help
        return int(e.code or 0) if isinstance(e.code, int) else 0
    return run(args, prog, progress)


def _err(prog: str, msg: str) -> None:
    print(f"{'subdivcert.checker' if prog.startswith('python') else prog}: {msg}", file=sys.stderr)


def run(args, prog: str = "python -m subdivcert.checker", progress=None) -> int:
    """Run the checker on parsed arguments (``add_arguments``); returns the exit code.
    ``progress(i, n, path)`` (optional, display only) is called before each file."""
    if args.quiet and args.verbose:
        _err(prog, "--quiet and --verbose exclude each other")
        return 2
    if args.sample is not None and args.sample < 1:
        _err(prog, "--sample must be >= 1")
        return 2
    if getattr(args, "jobs", None) is not None and args.jobs < 1:
        _err(prog, "--jobs must be >= 1")
        return 2
    files, dirs = [], list(args.all)
    for p in args.paths:
        (dirs if Path(p).is_dir() else files).append(p)
    if args.sample is not None and not files and not dirs:
        if not Path("generated").is_dir():
            _err(prog, "--sample without paths needs ./generated (or give --all DIR)")
            return 2
        dirs = ["generated"]  # `--sample N` alone samples the regenerated tree
    if not files and not dirs and not args.claims:
        _err(prog, "no certificate files given (PATH..., --all DIR, --claims CSV)")
        return 2
    for d in dirs:
        if not Path(d).is_dir():
            _err(prog, f"--all {d}: not a directory")
            return 2
    out = _Out(args.quiet, args.json)
    report = {"schema": SCHEMA, "files": [], "hypotheses": [], "trees": [], "claims": []}
    hyps: list[str] = []
    n_problems = 0

    # 1. accounting of every tree (cheap, before any re-proof)
    reports = [tree.account(d, FORMAT, KINDS) for d in dirs]
    found: list[Path] = []
    for rep in reports:
        for msg in rep.problems:
            out.fail(f"FAIL {msg}")
        n_problems += len(rep.problems)
        found += rep.certificates
        report["trees"].append({"root": str(rep.root), "manifest": str(rep.manifest) if rep.manifest else None,
                                "manifest_format": rep.manifest_format or None, "files": rep.n_files,
                                "certificates": len(rep.certificates), "non_certificates": len(rep.non_certificates),
                                "problems": rep.problems})
        if rep.manifest is None:
            out.info(f"tree {rep.root}: no MANIFEST.json: the file list is not verified (every .json must be a certificate)")
        else:
            out.info(f"tree {rep.root}: {rep.n_files} files against {rep.manifest} ({rep.manifest_format}): "
                     + ("consistent (sha256, nothing missing or extra)" if not rep.problems else f"{len(rep.problems)} problem(s)"))
    paths = [Path(p) for p in files] + found
    if args.sample is not None and paths:
        n_all = len(paths)
        paths = sample(paths, args.sample)
        out.info(f"sample: {len(paths)} of {n_all} certificate files (spread over folders and kinds)")

    # 2. re-prove
    n_ok = n_fail = n_bad = 0
    results = {}
    explicit = {Path(p) for p in files}
    proofs = parallel.results(paths, getattr(args, "jobs", None))  # in the order of paths (--jobs: several at a time)
    for i, p in enumerate(paths):
        if progress is not None:
            progress(i, len(paths), p)
        entry = {"path": str(p)}
        try:
            res = next(proofs)[1]()
        except CertificateFormatError as e:
            entry.update(status="unreadable", reasons=[str(e)])
            report["files"].append(entry)
            if p in explicit:
                n_bad += 1
                _err(prog, str(e))
            else:
                n_fail += 1
            out.fail(f"UNREADABLE {e}")
            results[p.resolve()] = None
            continue
        except Exception as e:  # a checker bug must not pass as a proof, nor print a traceback
            n_fail += 1
            out.fail(f"FAIL {p}: checker error {type(e).__name__}: {e}")
            entry.update(status="fail", reasons=[f"checker error {type(e).__name__}: {e}"])
            report["files"].append(entry)
            results[p.resolve()] = None
            continue
        results[p.resolve()] = res
        idx = []
        for h in res.hypotheses:
            if h not in hyps:
                hyps.append(h)
            idx.append(hyps.index(h) + 1)
        entry.update(status="ok" if res.ok else "fail", kind=res.kind, name=res.name, claim=res.claim,
                     reasons=list(res.reasons), hypotheses=idx)
        if args.verbose:
            entry["checked"] = list(res.checked)
        report["files"].append(entry)
        if res.ok:
            n_ok += 1
            out.info(f"OK   {p}")
            out.info(f"     claim: {res.claim}")
            out.info("     relies on: " + " ".join(f"[{i}]" for i in idx))
            if args.verbose:
                for c in res.checked:
                    out.info(f"     re-proved: {c}")
        else:
            n_fail += 1
            out.fail(f"FAIL {p}: {'; '.join(res.reasons)}")
            out.fail(f"     claim: {res.claim}")

    # 3. the ledger: every --claims CSV, and claims.csv at the root of every --all tree
    csvs = [Path(c) for c in args.claims]
    for rep in reports:
        root = rep.manifest.parent if rep.manifest else rep.root
        if (root / "claims.csv").is_file() and all((root / "claims.csv").resolve() != c.resolve() for c in csvs):
            csvs.append(root / "claims.csv")
    n_rows_bad = 0
    for c in csvs:
        reproved = results if dirs else None
        cr = claims_mod.check_ledger(c, reproved)
        for msg in cr.failures:
            out.fail(f"FAIL {c}: {msg}")
        n_rows_bad += len(cr.failures)
        if cr.unreadable:
            _err(prog, cr.unreadable)
            n_bad += 1
        report["claims"].append(cr.summary())
        out.info(f"claims {c}: {cr.line()}")

    if hyps:
        out.info("hypotheses (the theorems the claims above rely on):")
        for i, h in enumerate(hyps, 1):
            out.info(f"  [{i}] {h}")
    report["hypotheses"] = hyps
    total = (f"{n_ok} re-proved, {n_fail} not re-proved, {n_bad} unreadable, {n_problems} tree problem(s), "
             f"{n_rows_bad} ledger row(s) not tied")
    rc = 2 if n_bad else (1 if (n_fail or n_problems or n_rows_bad) else 0)
    report["totals"] = {"reproved": n_ok, "not_reproved": n_fail, "unreadable": n_bad, "tree_problems": n_problems,
                        "ledger_rows_not_tied": n_rows_bad, "exit": rc}
    if args.json:
        sys.stdout.write(json.dumps(report, sort_keys=True, indent=1, ensure_ascii=False) + "\n")
    else:
        print(total)
    return rc
