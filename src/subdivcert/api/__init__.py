"""The Python API of subdivcert (re-exported from :mod:`subdivcert`).

A tour (every line runs under ``pytest --doctest-modules``):

>>> import subdivcert as sc
>>> s = sc.scheme("-1/16,0,9/16,1,9/16,0,-1/16", offset=-3)     # the DD four-point scheme
>>> sc.certify_smoothness(s)
Smoothness(user is C^1: N_2(b_1) = 3/4 < 1)
>>> r = sc.omega_range("dgl", gamma=1, ell=6, window=("1/100", "1/10"))
>>> r.summary()
'dgl C^1 (ell 6): w in [1/100, 1/10]'
>>> sc.check(r).ok
True

Functions: :func:`scheme`, :func:`family`, :func:`certify_smoothness`,
:func:`norm`, :func:`omega_range`, :func:`holder`, :func:`check`.  Results:
:class:`Smoothness`, :class:`Norm`, :class:`Range` (with :class:`Component`,
:class:`RangeEnd`, :class:`AlgebraicNumber`), :class:`Holder`,
:class:`CheckReport`.  Each result is immutable, prints what the CLI prints
(``str()``), gives the CLI's ``--json`` document (``to_json()``) and displays
itself in Jupyter (HTML, LaTeX).
"""
from .functions import certify_smoothness, check, family, holder, norm, omega_range, scheme
from .numbers import AlgebraicNumber
from .ranges import Component, PointNorm, Range, RangeEnd
from .results import CheckItem, CheckReport, GammaTry, Holder, Norm, Smoothness

__all__ = ["scheme", "family", "certify_smoothness", "norm", "omega_range", "holder", "check",
           "Smoothness", "GammaTry", "Norm", "Range", "Component", "RangeEnd", "PointNorm", "AlgebraicNumber",
           "Holder", "CheckReport", "CheckItem"]
