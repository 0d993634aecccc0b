"""The independent checker: re-proves subdivcert certificates from the mask alone.

Trust model (``docs/certificates.md`` is the contract): this package imports
only the Python standard library and nothing from the rest of ``subdivcert``
(``tests/test_checker.py`` enforces both by parsing every module with
``ast``).  It shares no code with the fast path and trusts none of its
numbers: ``b_gamma`` is re-derived from the mask by exact synthetic division,
``b^[l]`` by an exact Kronecker product in Python integers, and every test
(cover, outside, brackets, degenerate ends, exact endpoints) is decided in exact
integers and rationals: exact class polynomials (:mod:`.classpoly`), root
exclusion and counting by Descartes' rule with Sturm as the fallback
(:mod:`.rootfree`).  A fixed-point Taylor store with a proved error bound
(:mod:`.store`, packed integers :mod:`.packed`) only decides which classes need
their exact test.  No float is used anywhere.

Public API:

* :func:`check_certificate` ``(obj: dict) -> CheckResult``
* :func:`check_file` ``(path) -> CheckResult`` (raises
  :class:`CertificateFormatError`, a ``ValueError``, on unreadable input)
* :func:`main` ``(argv) -> int``: ``python -m subdivcert.checker [PATH...]
  [--all DIR] [--sample N] [--jobs N] [--verbose]``; exit 0 / 1 / 2
  (``--jobs``: :mod:`.parallel`, default all cores).

What is proved: the mathematical claim of the certificate kind (norm equality,
``N_l < 1`` hence C^gamma, the parameter set's components with certified or
exact ends).  What is assumed: the theorems listed in ``CheckResult.hypotheses``.
"""
from __future__ import annotations

from .cli import main, sample
from .core import FORMAT, check_certificate, check_file, load_file
from .result import CertificateFormatError, CheckResult

__all__ = ["check_certificate", "check_file", "load_file", "main", "sample", "CheckResult", "CertificateFormatError", "FORMAT"]
