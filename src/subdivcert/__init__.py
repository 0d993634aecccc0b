"""subdivcert: exact, re-checkable certificates for univariate subdivision schemes."""
import os as _os

# One BLAS thread per process (set before numpy is first imported): the engine's matrix
# products are small enough that threads only contend on shared cores, parallelism comes
# from worker processes (``--jobs``), and one thread keeps float results reproducible.
for _v in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    _os.environ.setdefault(_v, "1")
__version__ = "0.1.0"
