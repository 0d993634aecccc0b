"""The checker's result type and its one error type (standard library only)."""
from __future__ import annotations

from dataclasses import dataclass, field


class CertificateFormatError(ValueError):
    """The input is not a readable certificate (empty, corrupt, wrong structure).

    The message is one line.  This is "unreadable input" (exit code 2), as
    opposed to a well-formed certificate whose claim is not re-proved
    (``CheckResult.ok == False``, exit code 1).
    """


class Reject(Exception):
    """Internal: a sub-claim is false or not re-provable; carries the reason."""


@dataclass
class CheckResult:
    """Outcome of re-proving one certificate.

    ``ok`` is True only if every sub-claim was re-proved from the mask alone.
    ``claim`` is the checker's own statement of what was proved (built from the
    re-checked data, not copied from the certificate's ``claim`` field).
    ``reasons`` says why it failed; ``hypotheses`` lists the theorems relied
    on; ``checked`` lists each sub-claim re-proved.
    """

    ok: bool
    claim: str
    reasons: list[str] = field(default_factory=list)
    hypotheses: list[str] = field(default_factory=list)
    checked: list[str] = field(default_factory=list)
    kind: str = ""
    name: str = ""
