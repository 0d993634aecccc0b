"""subdivcert: exact, re-checkable certificates for univariate subdivision schemes.

The Python API (:mod:`subdivcert.api`; README.md, "Python API"):

>>> import subdivcert as sc
>>> sc.certify_smoothness("dfh")
Smoothness(dfh is C^2: N_2(b_2) = 117/128 < 1)

The names below are imported on first use (PEP 562), so that
``python -m subdivcert.checker`` still needs nothing but the standard library.
"""
import os as _os

# One BLAS thread per process (set before numpy is first imported): the engine's matrix
# products are small enough that threads only contend on shared cores, parallelism comes
# from worker processes (``--jobs``), and one thread keeps float results reproducible.
for _v in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    _os.environ.setdefault(_v, "1")
__version__ = "0.1.0"

_API = {name: "api" for name in (
    "scheme", "family", "certify_smoothness", "norm", "omega_range", "check",
    "Smoothness", "GammaTry", "Norm", "Range", "Component", "RangeEnd", "PointNorm", "AlgebraicNumber",
    "Holder", "CheckReport", "CheckItem")}
_API.update({"Scheme": "schemes", "Family": "schemes", "SchemeError": "schemes", "InputError": "inputs"})

__all__ = ["__version__", "holder", *_API]


def __getattr__(name):
    import importlib

    if name == "holder":  # the module subdivcert.holder, callable as the API function (see holder.py)
        return importlib.import_module(".holder", __name__)
    mod = _API.get(name)
    if mod is None:
        raise AttributeError(f"module 'subdivcert' has no attribute {name!r}")
    value = getattr(importlib.import_module(f".{mod}", __name__), name)
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(_API) | {"holder"})
