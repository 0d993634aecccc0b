"""``check --all DIR``: account for every file of a certificate tree (standard library only).

Two checks, both before any certificate is re-proved:

* **the manifest** (``MANIFEST.json`` in DIR or the nearest ancestor that has one,
  written by ``subdivcert reproduce``): every listed file exists with the listed sha256,
  and every regular file under the tree (other than the manifest itself) is listed:
  nothing missing, nothing extra.  Format ``subdivcert-manifest/2`` also lists the JSON
  files that are *not* certificates (``non_certificates``); ``/1`` has no such list.
* **every ``.json`` file** under DIR is either a listed non-certificate or a certificate
  (format ``subdivcert-cert/1`` exactly, a known kind); anything else (a trailing space in
  the format, no format, corrupt JSON, a special file) fails the run.

What is proved: the tree is the one the manifest describes (sha256, Merkle-free: the
manifest itself is trusted only as the list of files the producer wrote).  Without a
manifest only the second check applies, and the summary says so.
"""
from __future__ import annotations

import hashlib
import json
import os
import stat
from dataclasses import dataclass, field
from pathlib import Path

MANIFEST = "MANIFEST.json"
MANIFEST_FORMATS = ("subdivcert-manifest/1", "subdivcert-manifest/2")
MAX_MANIFEST_BYTES = 64 * 2 ** 20


@dataclass
class TreeReport:
    """What ``--all DIR`` found: the certificate files to re-prove and the accounting problems."""

    root: Path
    certificates: list[Path] = field(default_factory=list)
    non_certificates: list[str] = field(default_factory=list)  # relative to the manifest root
    problems: list[str] = field(default_factory=list)          # each fails the run
    manifest: Path | None = None
    manifest_format: str = ""
    n_files: int = 0


def find_manifest(root: Path) -> Path | None:
    """``root/MANIFEST.json`` or the nearest ancestor's (at most 3 levels up)."""
    d = root.resolve()
    for _ in range(4):
        if (d / MANIFEST).is_file():
            return d / MANIFEST
        if d.parent == d:
            break
        d = d.parent
    return None


def sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def _walk(root: Path):
    """Every entry under root, sorted, without following symlinks to directories."""
    for dirpath, dirnames, filenames in os.walk(root, followlinks=False):
        dirnames.sort()
        for name in sorted(filenames):
            yield Path(dirpath) / name


def _read_manifest(path: Path, rep: TreeReport):
    try:
        if path.stat().st_size > MAX_MANIFEST_BYTES:
            rep.problems.append(f"{path}: manifest larger than {MAX_MANIFEST_BYTES} bytes")
            return None
        obj = json.loads(path.read_text("utf-8"))
    except (OSError, UnicodeDecodeError, ValueError, RecursionError) as e:
        rep.problems.append(f"{path}: unreadable manifest ({type(e).__name__})")
        return None
    if not isinstance(obj, dict) or obj.get("format") not in MANIFEST_FORMATS or not isinstance(obj.get("files"), dict):
        rep.problems.append(f"{path}: not a subdivcert manifest (format {obj.get('format') if isinstance(obj, dict) else None!r})")
        return None
    files = obj["files"]
    if not all(isinstance(k, str) and isinstance(v, str) for k, v in files.items()):
        rep.problems.append(f"{path}: malformed file list")
        return None
    nonc = obj.get("non_certificates", [])
    if not isinstance(nonc, list) or not all(isinstance(x, str) for x in nonc):
        rep.problems.append(f"{path}: malformed non_certificates list")
        return None
    rep.manifest_format = obj["format"]
    return files, set(nonc)


def _classify_json(path: Path, fmt: str, kinds) -> str | None:
    """None if ``path`` is a certificate (by its format and kind fields), else the reason it is not."""
    try:
        st = os.stat(path)
        if not stat.S_ISREG(st.st_mode):
            return "not a regular file"
        with open(path, "rb") as fh:
            data = fh.read(8 * 2 ** 20 + 1)
        if len(data) > 8 * 2 ** 20:
            return None  # large: the certificate reader decides (and refuses it with the reason)
        obj = json.loads(data.decode("utf-8"))
    except (OSError, UnicodeDecodeError, ValueError, RecursionError) as e:
        return f"unreadable JSON ({type(e).__name__})"
    if not isinstance(obj, dict):
        return "not a JSON object"
    if obj.get("format") != fmt:
        return f"format {obj.get('format')!r} is not {fmt!r}"
    if obj.get("kind") not in kinds:
        return f"unknown kind {obj.get('kind')!r}"
    return None


def account(root, fmt: str, kinds) -> TreeReport:
    """The accounting of ``--all root`` (see the module docstring)."""
    root = Path(root)
    rep = TreeReport(root)
    man = find_manifest(root)
    listed: dict[str, str] = {}
    nonc: set[str] = set()
    mroot = root.resolve()
    if man is not None:
        rep.manifest = man
        mroot = man.parent
        got = _read_manifest(man, rep)
        if got is not None:
            listed, nonc = got
    try:
        sub = root.resolve().relative_to(mroot).as_posix()
    except ValueError:
        sub = "."
    prefix = "" if sub == "." else sub + "/"
    seen = set()
    for p in _walk(root):
        rel = p.resolve().relative_to(mroot).as_posix() if p.resolve().is_relative_to(mroot) else p.as_posix()
        if man is not None and p.resolve() == man:
            continue
        rep.n_files += 1
        seen.add(rel)
        if p.is_symlink() or not stat.S_ISREG(os.lstat(p).st_mode):
            rep.problems.append(f"{p}: not a regular file (symlink, FIFO or device)")
            continue
        if man is not None and rep.manifest_format:
            if rel not in listed:
                rep.problems.append(f"{p}: extra file, not in {man}")
            elif sha256(p) != listed[rel]:
                rep.problems.append(f"{p}: sha256 differs from {man}")
        if p.suffix != ".json":
            continue
        if rel in nonc and rel in listed:
            rep.non_certificates.append(rel)
            continue
        why = _classify_json(p, fmt, kinds)
        if why is None:
            rep.certificates.append(p)
        else:
            rep.problems.append(f"{p}: not a valid certificate ({why}) and not listed as a non-certificate in "
                                f"{man if man else 'a MANIFEST.json'}")
    if man is not None and rep.manifest_format:
        for rel in sorted(listed):
            if rel.startswith(prefix) and rel not in seen:
                rep.problems.append(f"{mroot / rel}: listed in {man} but missing")
        for rel in sorted(nonc - set(listed)):
            rep.problems.append(f"{man}: non-certificate {rel} is not in the file list")
    return rep
