"""subdivcert: exact, re-checkable certificates for univariate subdivision schemes."""
__version__ = "0.1.0"
