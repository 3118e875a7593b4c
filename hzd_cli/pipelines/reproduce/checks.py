"""The reproduced numbers checked against the tolerance stated for each: ``hzd reproduce`` fails on a miss.

Each paper's reproduction states, per claim it reproduces (a paper's number or statement, or a
property of the shipped reference gaits), the interval our number must lie in: ``low <= value <
high``. A NaN (a stage that failed) is a miss. The report lists every check; the command writes
the report and the artifacts and then exits non-zero if any check missed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from hzd_cli.pipelines.reproduce.markdown import table


@dataclass(frozen=True)
class Check:
    """One reproduced number and the interval [low, high) its reference allows.

    Attributes:
        claim: What is compared and where it is stated (``Ames Sect. 4: ... [rad/s]``).
        value: Our number (NaN when the stage that computes it failed).
        low: Smallest allowed value (inclusive; ``-inf`` for none).
        high: Bound the value must stay below (exclusive; ``inf`` for none).
    """

    claim: str
    value: float
    low: float = -math.inf
    high: float = math.inf

    @property
    def passed(self) -> bool:
        """True iff ``low <= value < high`` (never for NaN)."""
        return self.low <= self.value < self.high

    def tolerance(self) -> str:
        """The allowed interval as text: '>= 12', '< 1', '[0, 1e-06)'."""
        if self.low == -math.inf:
            return f"< {self.high:g}"
        if self.high == math.inf:
            return f">= {self.low:g}"
        return f"[{self.low:g}, {self.high:g})"

    def summary(self) -> dict[str, Any]:
        return {"claim": self.claim, "value": self.value, "tolerance": self.tolerance(), "passed": self.passed}


def stable(claim: str, max_eigenvalue: float) -> Check:
    """A gait's largest Poincare eigenvalue magnitude must be below 1."""
    return Check(claim, float(max_eigenvalue), 0.0, 1.0)


def quotes(claim: str, text: str, quoted: list[str]) -> Check:
    """The report quotes every string of ``quoted`` (the paper's numbers as its tables print them):
    1 if all are in ``text``, else 0, which misses."""
    return Check(f"{claim} (1 = yes)", 1.0 if all(q in text for q in quoted) else 0.0, low=1.0)


def checks_section(checks: list[Check]) -> str:
    """The report's table of every check, its value, its tolerance and whether it passed."""
    missed = sum(not c.passed for c in checks)
    rows = [[c.claim, c.value, c.tolerance(), "yes" if c.passed else "MISSED"] for c in checks]
    return ("## Checks against the stated tolerances\n\n"
            + table(["claim", "ours", "tolerance", "within"], rows)
            + f"\n\n{len(checks) - missed} of {len(checks)} within their tolerance.")


def missed_message(checks: list[Check]) -> str | None:
    """The error message naming every missed check, or None if all passed."""
    missed = [c for c in checks if not c.passed]
    if not missed:
        return None
    return (f"{len(missed)} of {len(checks)} reproduced numbers outside their stated tolerance: "
            + "; ".join(f"{c.claim} = {c.value:.4g}, allowed {c.tolerance()}" for c in missed))
