"""The paper's claims as tests with fixed, stated criteria, at the demonstration level.

The rule, fixed before any rerun and the same at every scale (none is tuned per claim):

1. **The unit is the demonstration.**  Trial i of an arm used demonstration i mod 10 (section 5: "10
   distinct demonstrations, each of which is used in 10 distinct trials"), so every test, interval and
   band is computed on per-demonstration means (:mod:`rlfd_teach.reproduce.statistics`): paired by
   demonstration when two arms used the same demonstrations, Welch on the cluster means otherwise; an
   arm without demonstrations (RL) has independent trials, each its own cluster.  Every report shows
   the trial-level figure beside it, labelled "trial level (pseudo-replicated)"; it never decides.
2. **Each test is one-sided at α = 0.05**, in the direction the paper asserts, and is a *positive*
   test of that assertion: "greater" by a smallest effect of interest, "much greater" by
   :data:`MUCH`, "as good as" by an equivalence test (TOST, :data:`EQUIVALENCE_MARGIN`),
   "matches or outperforms" by a non-inferiority test (the same margin).  A non-significant
   difference never counts as "the same".
3. **Smallest effect of interest.**  A Cart Pole "greater" must exceed :data:`SESOI_CAP_FRACTION` of the
   episode's step cap: near the cap every learner balances almost every episode, and a gain of a few
   steps in 500 is then "significant" without being a difference anyone could see in the paper's
   figures.  MiniMario's points have no such ceiling: its "greater" is plain superiority.
4. **Families.**  The tests behind the claims of one figure are one family (Figure 1; Figure 2;
   Figure 3; Figure 4; the ablation); in the sensitivity study each claim across all readings is one
   family.  p-values are Holm-adjusted within the family (:func:`decide`), and a claim holds when
   every test of its criterion rejects at its *adjusted* p < α and every non-test condition holds.
5. **Thresholds** ("the smallest length that learns quickly", "near-optimal") are judged on the
   point estimates, and reported with the cluster-bootstrap probability (:data:`N_BOOT` draws of the
   demonstrations, seed :data:`BOOTSTRAP_SEED`) that the verdict holds.

"Near-optimal" means at least :data:`NEAR_OPTIMAL_FRACTION` of the step cap.
"""

from __future__ import annotations

import warnings
from dataclasses import asdict, dataclass, field

import numpy as np
from scipy import stats

from .statistics import ALPHA, Sample, contrast, holm

NEAR_OPTIMAL_FRACTION = 0.95
#: "Much faster": by at least 10% of the comparator's mean, tested as mean(a) − 1.1 · mean(b) > 0.
MUCH = 0.10
#: Cart Pole's smallest effect of interest: 1% of the step cap (5 steps of 500).  Fixed when the trial-level
#: results were already published (claim 6's 4-step gap at the cap among them), before this analysis.
SESOI_CAP_FRACTION = 0.01
#: "As good as" / "matches": within 5% of the comparator's mean (equivalence and non-inferiority margin),
#: a difference the paper's bar charts (Figure 4) could not resolve.
EQUIVALENCE_MARGIN = 0.05
#: The cluster bootstrap of threshold verdicts: draws and seed.
N_BOOT = 2000
BOOTSTRAP_SEED = 2015


@dataclass
class Claim:
    """One claim of the paper, the criterion we test it with, and what we measured.

    ``tests`` are the hypothesis tests of the criterion by name (each a :func:`contrast` result with
    its ``trial_level`` figure and, once :func:`decide` has run, its Holm-adjusted ``p_holm``);
    ``conditions`` the criterion's non-test parts (thresholds on point estimates).  ``quote`` and
    ``section`` are the paper's words; ``probability`` the bootstrap probability that a threshold
    verdict holds.
    """

    number: int
    statement: str
    criterion: str
    held: bool | None
    evidence: dict = field(default_factory=dict)
    tests: dict = field(default_factory=dict)
    conditions: dict = field(default_factory=dict)
    quote: str = ""
    section: str = ""
    effect: dict | None = None
    probability: float | None = None

    def as_dict(self) -> dict:
        """The claim as plain JSON-ready values."""
        return asdict(self)


def measure(a: Sample, b: Sample | None = None, *, test=contrast, **arguments) -> dict:
    """A criterion's test at the demonstration level, with the trial-level figure beside it (labelled).

    ``test`` is :func:`~rlfd_teach.reproduce.statistics.contrast` (``arguments``: ratio, shift,
    alternative) or another test of the same form (``equivalent``, ``non_inferior``: the margin).
    """
    result = test(a, b, **arguments)
    pseudo = test(a.trial_level(), None if b is None else b.trial_level(), **arguments)
    result["trial_level"] = {"p": pseudo["p"], "ci95": pseudo["ci95"], "n": pseudo["clusters"]}
    return result


def effect_of(name: str, t: dict, relative: bool = False) -> dict:
    """A claim's headline effect: a test's difference, its per-demonstration 95% CI, the trial-level CI beside it.

    ``relative``: also the difference as a fraction of the comparator's mean.
    """
    effect = {"name": name, "estimate": t["difference"], "ci95": list(t["ci95"]),
              "trial_level_ci95": list(t["trial_level"]["ci95"])}
    if relative:
        effect["relative"] = t["difference"] / abs(t["mean_b"])
    return effect


def decide(claims: list[Claim]) -> list[Claim]:
    """Holm-adjust every test of one family of claims; a claim holds when all its tests and conditions do.

    Sets each test's ``p_holm`` and ``significant`` and each claim's ``held`` (claims with neither
    tests nor conditions keep theirs).  Tests with identical numbers (the same arms' data, e.g. LfD's
    under every reading that does not change LfD) are one hypothesis and counted once.  Returns ``claims``.
    """
    tests = [t for claim in claims for t in claim.tests.values()]
    distinct = {_hypothesis(t): None for t in tests}  # one test of the same data under two readings: one hypothesis
    adjusted = dict(zip(distinct, holm([dict(key)["p"] for key in distinct]))) if distinct else {}
    for t in tests:
        p = adjusted[_hypothesis(t)]
        t["p_holm"], t["significant"] = float(p), bool(p < ALPHA)
    for claim in claims:
        if claim.tests or claim.conditions:
            claim.held = (all(t["significant"] for t in claim.tests.values())
                          and all(bool(v) for v in claim.conditions.values()))
    return claims


def _hypothesis(t: dict) -> tuple:
    """What identifies a test's hypothesis and data: its numbers (not its name)."""
    return tuple((key, t[key]) for key in ("p", "difference", "mean_a", "mean_b") if key in t)


def welch_greater(a, b) -> dict:
    """One-sided Welch t-test of mean(a) > mean(b) on the values as given: t, p, the two means and their difference.

    The trial-level test: with trials that reuse demonstrations it is pseudo-replicated (the claims use
    :func:`measure` instead); notebook 05 shows the difference.
    """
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
    """summary.md: one section per claim, with the criterion, the verdict, every test and the numbers.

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
        lines += [f"{claim_mark} Claim {claim.number}: {claim.statement}", ""]
        if claim.quote:
            lines += [f"> {claim.quote} ({claim.section})", ""]
        lines += [f"*Criterion.* {claim.criterion}", ""]
        if claim.tests:
            lines += ["| test | difference [95% CI], per demonstration | p | Holm p | trial level (pseudo-replicated): "
                      "[95% CI], p |", "|---|---|---|---|---|"]
            lines += [f"| {name} | {test_cells(t)} |" for name, t in claim.tests.items()]
            lines.append("")
        if claim.conditions:
            lines.append("*Conditions.* " + "; ".join(f"{name}: {'yes' if value else 'no'}"
                                                      for name, value in claim.conditions.items()))
            lines.append("")
        if claim.probability is not None:
            lines += [f"*Bootstrap probability that the threshold verdict holds:* {claim.probability:.2f}", ""]
        lines += ["*Measured.*", ""]
        for key, value in claim.evidence.items():
            lines.append(f"- {key}: {_format(value)}")
        lines.append("")
    return "\n".join(lines)


def test_cells(t: dict) -> str:
    """A test as table cells: difference [CI] | p | Holm p | the trial-level interval and p."""
    low, high = t["ci95"]
    holm_p = t.get("p_holm")
    trial = t.get("trial_level")
    return (f"{t['difference']:+.1f} [{low:+.1f}, {high:+.1f}] | {t['p']:.2g} | "
            + ("–" if holm_p is None else f"{holm_p:.2g}") + " | "
            + ("–" if trial is None else f"[{trial['ci95'][0]:+.1f}, {trial['ci95'][1]:+.1f}], p = {trial['p']:.2g}"))


def _format(value) -> str:
    if isinstance(value, float):
        return f"{value:.4g}"
    if isinstance(value, dict):
        return ", ".join(f"{k} = {_format(v)}" for k, v in value.items())
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_format(v) for v in value) + "]"
    return str(value)
