"""The progress bar of a batch of trials: it counts, and times, only the trials that run.

A trial already in the cache, or shared with another plan of the same batch (RL in every reading
of a sweep that does not change it), costs nothing.  Counted as done, such trials make a bar's
rate and remaining time meaningless: a sweep whose first second "finished" 5,200 shared slots
promised 26 minutes for a run of 2.6 hours.  So a reused trial leaves the bar's total instead,
and the bar shows how many were reused beside it.
"""

from __future__ import annotations

from tqdm.auto import tqdm


class TrialBar(tqdm):
    """A tqdm bar over trials to run; :meth:`reuse` takes trials that need not run out of its total."""

    def __init__(self, total: int, desc: str, progress: bool = True, **options):
        super().__init__(total=total, desc=desc, unit="trial", disable=not progress, **options)
        self.reused = 0

    def reuse(self, n: int) -> None:
        """``n`` trials of the total were found in the cache or shared: they leave the total."""
        if n <= 0:
            return
        self.reused += n
        self.total = max(self.n, (self.total or 0) - n)
        self.set_postfix_str(f"{self.reused} reused from the cache or shared")


def count_reused(bar, n: int) -> None:
    """Tell ``bar`` that ``n`` trials need not run: :meth:`TrialBar.reuse`, or ``update(n)`` for any other bar."""
    if bar is None or n <= 0:
        return
    if isinstance(bar, TrialBar):
        bar.reuse(n)
    else:
        bar.update(n)
