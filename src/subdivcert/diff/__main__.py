"""``python -m subdivcert.diff OLD NEW``: the same as ``subdivcert diff``."""
import os
import sys

from .cli import main

try:
    sys.exit(main(prog="python -m subdivcert.diff"))
except KeyboardInterrupt:
    print("python -m subdivcert.diff: interrupted (SIGINT)", file=sys.stderr)
    sys.exit(130)
except Exception as e:  # an internal error: one line (SUBDIVCERT_DEBUG=1 shows the traceback)
    if os.environ.get("SUBDIVCERT_DEBUG") == "1":
        raise
    print(f"python -m subdivcert.diff: internal error: {type(e).__name__}: {e}", file=sys.stderr)
    sys.exit(1)
