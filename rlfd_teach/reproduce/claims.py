"""The paper's claims as tests with fixed, stated criteria.

Every criterion is fixed before looking at the numbers and is the same at every
scale; none is tuned per claim.  "Significantly greater" is a one-sided Welch
t-test (unequal variances) on the per-trial numbers at α = 0.05.  "Near-optimal"
means at least 95% of the step cap.
"""

from __future__ import annotations

import warnings
from dataclasses import asdict, dataclass, field

import numpy as np
from scipy import stats

ALPHA = 0.05
NEAR_OPTIMAL_FRACTION = 0.95


@dataclass
class Claim:
    """One claim of the paper, the criterion we test it with, and what we measured."""

    number: int
    statement: str
    criterion: str
    held: bool | None
    evidence: dict = field(default_factory=dict)

    def as_dict(self) -> dict:
        return asdict(self)


def welch_greater(a, b) -> dict:
    """One-sided Welch t-test of mean(a) > mean(b): t, p, the two means and their difference."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if len(a) < 2 or len(b) < 2 or (np.var(a) == 0 and np.var(b) == 0):
        p = 0.0 if a.mean() > b.mean() else 1.0
        t = float("inf") if a.mean() > b.mean() else float("-inf")
    else:
        with warnings.catch_warnings():  # a sample of identical values (e.g. all 500) is fine for Welch's test
            warnings.simplefilter("ignore", RuntimeWarning)
            t, p = stats.ttest_ind(a, b, equal_var=False, alternative="greater")
    return {"mean_a": float(a.mean()), "mean_b": float(b.mean()), "difference": float(a.mean() - b.mean()),
            "t": float(t), "p": float(p), "significant": bool(p < ALPHA)}


def smallest_length(lengths, values, threshold) -> int | None:
    """The smallest demonstration length whose value reaches ``threshold`` (None if none does)."""
    for length, value in zip(lengths, values):
        if value >= threshold:
            return int(length)
    return None


def claims_markdown(title: str, claims: list[Claim], preamble: str = "", heading_level: int = 1) -> str:
    """summary.md: one section per claim, with the criterion, the verdict and the numbers.

    The title is a heading of ``heading_level`` (1 for summary.md; 3 inside a notebook, below its own
    sections) and each claim's section one level below it.
    """
    if heading_level not in range(1, 6):
        raise ValueError(f"heading_level must be 1 to 5 (got {heading_level!r}); the claims' sections sit one "
                         "level below the title, and Markdown has six levels")
    title_mark, claim_mark = "#" * heading_level, "#" * (heading_level + 1)
    lines = [f"{title_mark} {title}", ""]
    if preamble:
        lines += [preamble, ""]
    lines += ["| # | claim | held? |", "|---|---|---|"]
    for claim in claims:
        verdict = "n/a" if claim.held is None else ("**yes**" if claim.held else "**no**")
        lines.append(f"| {claim.number} | {claim.statement} | {verdict} |")
    lines.append("")
    for claim in claims:
        lines += [f"{claim_mark} Claim {claim.number}: {claim.statement}", "", f"*Criterion.* {claim.criterion}", "",
                  "*Measured.*", ""]
        for key, value in claim.evidence.items():
            lines.append(f"- {key}: {_format(value)}")
        lines.append("")
    return "\n".join(lines)


def _format(value) -> str:
    if isinstance(value, float):
        return f"{value:.4g}"
    if isinstance(value, dict):
        return ", ".join(f"{k} = {_format(v)}" for k, v in value.items())
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_format(v) for v in value) + "]"
    return str(value)
