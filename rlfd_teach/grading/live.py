"""The live progress bar over the class while ``rlfd-teach grade`` runs.

One tqdm bar counts the submissions of this run as their rows are recorded
(locally or from a Dask cluster alike); beside it the class so far: the mean
total of the recorded rows and how many rows have each status, so that a run
going wrong (every row a ``timeout``, say) shows at once, not at the end.
Students already in the gradebook are not counted in the total (they are not
graded again) and are shown in the bar's description instead.
"""

from __future__ import annotations

from collections import Counter

from tqdm.auto import tqdm


class ClassBar:
    """A tqdm bar over ``total`` submissions with the class's statuses and mean so far.

    Parameters
    ----------
    description : str
        The bar's label, e.g. ``grading 04_demo_potential``.
    total : int
        Submissions this run grades.
    max_points : float
        The assignment's points (the mean is shown out of them).
    skipped : int
        Students already in the gradebook (shown, not counted).
    enabled : bool
        False shows nothing (``--no-progress``).
    """

    def __init__(self, description: str, total: int, max_points: float, skipped: int = 0, enabled: bool = True):
        self.statuses: Counter = Counter()
        self.points, self.max_points = 0.0, max_points
        label = f"{description} ({skipped} already graded)" if skipped else description
        self.bar = tqdm(total=total, desc=label, unit="nb", disable=not enabled, dynamic_ncols=True)

    def count(self, grade) -> None:
        """Count one recorded :class:`~rlfd_teach.grading.submission_grade.Grade` and redraw the bar."""
        self.statuses[grade.status] += 1
        self.points += grade.total
        self.bar.set_postfix_str(self.postfix(), refresh=False)
        self.bar.update()

    def postfix(self) -> str:
        """``mean 5.2/7 | graded 40, timeout 2``: the class so far, statuses most common first."""
        n = sum(self.statuses.values())
        mean = f"mean {self.points / n:.1f}/{self.max_points:g}" if n else "mean -"
        return mean + " | " + ", ".join(f"{status} {k}" for status, k in self.statuses.most_common())

    def close(self) -> None:
        """Close the bar."""
        self.bar.close()

    def __enter__(self) -> ClassBar:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
