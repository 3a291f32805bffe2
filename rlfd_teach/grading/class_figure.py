"""What an instructor looks at after grading: the class's scores as a figure, and the students far below.

:func:`class_scores` reads a gradebook; :func:`class_figure` draws, for each
task, the distribution of the points earned, the distribution of the totals and
how many rows have each status; ``rlfd-teach class-progress`` writes it beside
the gradebook.

Distributions are over the students whose code ran (statuses ``graded``,
``error`` and ``flagged``, what the grader's summary counts as "ran"): the
other rows (``timeout``, ``memory``, ``corrupt``, ``duplicate-id``, ...) already
stand out by their status, and are counted in the status panel instead.  An **outlier** is such a student whose
total is below Tukey's lower fence,

    total < Q₁ − 1.5 · (Q₃ − Q₁),

with the quartiles Q₁, Q₃ of those students' totals (linear interpolation
between order statistics, NumPy's default).  When more than three quarters of
the class share one total the interquartile range is 0 and the fence is Q₁
itself: every student below it is flagged.  With fewer than
:data:`MIN_STUDENTS` students whose code ran nothing is flagged (quartiles of so
few say nothing).
"""

from __future__ import annotations

import csv
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .gradebook import unescape_cell
from .submission_grade import RAN

#: Fewest students whose code ran for which outliers are flagged.
MIN_STUDENTS = 4
#: Tukey's multiple of the interquartile range.
TUKEY_K = 1.5
#: Bars per histogram of points.
BINS = 10
RAN_COLOUR, FAILED_COLOUR = "#0072b2", "#d55e00"  # Okabe & Ito's blue and vermillion


@dataclass(frozen=True)
class ClassScores:
    """A gradebook's scores: statuses of all rows, points and totals of the students whose code ran.

    Attributes
    ----------
    students : tuple of str
        The students whose code ran, in the gradebook's order.
    points : dict
        Task name → array of their points on it.
    totals : numpy.ndarray
        Their totals.
    statuses : collections.Counter
        Rows per status, over the whole gradebook.
    max_points : dict
        Task name → its points.
    """

    students: tuple
    points: dict
    totals: np.ndarray
    statuses: Counter
    max_points: dict

    @property
    def fence(self) -> float | None:
        """Tukey's lower fence ``Q₁ − 1.5 IQR`` of the totals (None below :data:`MIN_STUDENTS` students)."""
        if len(self.totals) < MIN_STUDENTS:
            return None
        q1, q3 = np.percentile(self.totals, [25, 75])
        return float(q1 - TUKEY_K * (q3 - q1))

    def outliers(self) -> list[tuple[str, float]]:
        """(student, total) of each student whose total is below :attr:`fence`, lowest first."""
        fence = self.fence
        if fence is None:
            return []
        low = [(student, float(total)) for student, total in zip(self.students, self.totals) if total < fence]
        return sorted(low, key=lambda pair: (pair[1], pair[0]))

    def outlier_text(self) -> str:
        """One line for the terminal: the rule, the fence and the students below it."""
        if self.fence is None:
            return (f"outliers: none flagged (only {len(self.totals)} student(s) whose code ran; the rule needs "
                    f"≥ {MIN_STUDENTS})")
        found = self.outliers()
        names = ", ".join(f"{student} ({total:g})" for student, total in found[:20])
        return (f"outliers (total < Q1 - 1.5 IQR = {self.fence:.2f}, over the {len(self.totals)} students whose "
                f"code ran): {len(found)}" + (f": {names}" if found else "") + (" ..." if len(found) > 20 else ""))


def _number(text: str) -> float:
    try:
        return float(text)
    except ValueError:
        return 0.0


def class_scores(gradebook, max_points: dict) -> ClassScores:
    """The :class:`ClassScores` of the gradebook at ``gradebook``, whose tasks are worth ``max_points``.

    Raises
    ------
    ValueError
        When the gradebook lacks a column it needs (naming the file, the columns missing and those it has).
    """
    with open(gradebook, newline="", encoding="utf-8") as file:
        reader = csv.DictReader(file)
        needed = ["student", "status", *max_points, "total"]
        missing = [name for name in needed if name not in (reader.fieldnames or [])]
        if missing:
            raise ValueError(f"{gradebook} has no column {', '.join(missing)} (its columns are "
                             f"{', '.join(reader.fieldnames or [])}); pass the assignment this gradebook grades")
        rows = [{name: unescape_cell(row[name] or "") for name in needed} for row in reader]
    ran = [row for row in rows if row["status"] in RAN]
    return ClassScores(tuple(row["student"] for row in ran),
                       {task: np.array([_number(row[task]) for row in ran]) for task in max_points},
                       np.array([_number(row["total"]) for row in ran]), Counter(row["status"] for row in rows),
                       dict(max_points))


def class_figure(scores: ClassScores, title: str = ""):
    """The figure of a class: one histogram per task, the totals with the outlier fence, the status counts.

    A :class:`matplotlib.figure.Figure` of its own, outside pyplot: drawing it changes no global state and
    needs no display (it renders with Agg).
    """
    from matplotlib.figure import Figure
    from matplotlib.ticker import MaxNLocator

    panels = len(scores.points) + 2
    columns = min(3, panels)
    rows = -(-panels // columns)
    figure = Figure(figsize=(4.2 * columns, 3.2 * rows))
    axes = figure.subplots(rows, columns, squeeze=False).ravel()
    n = len(scores.totals)
    for ax, (task, points) in zip(axes, scores.points.items()):
        ax.hist(points, bins=np.linspace(0, scores.max_points[task], BINS + 1), color=RAN_COLOUR)
        ax.set(title=task, xlabel=f"points (of {scores.max_points[task]:g})", ylabel="students")
    total_ax = axes[len(scores.points)]
    top = sum(scores.max_points.values())
    total_ax.hist(scores.totals, bins=np.linspace(0, top, BINS + 1), color=RAN_COLOUR)
    if scores.fence is not None:
        total_ax.axvline(scores.fence, color=FAILED_COLOUR, ls="--",
                         label=f"Q1 - 1.5 IQR = {scores.fence:.2f}\n({len(scores.outliers())} below)")
        total_ax.legend(loc="upper left", fontsize="small")
    total_ax.set(title="total", xlabel=f"points (of {top:g})", ylabel="students")
    status_ax = axes[len(scores.points) + 1]
    statuses = sorted(scores.statuses.items(), key=lambda pair: (-pair[1], pair[0]))
    status_ax.barh([status for status, _ in statuses], [count for _, count in statuses],
                   color=[RAN_COLOUR if status in RAN else FAILED_COLOUR for status, _ in statuses])
    status_ax.invert_yaxis()
    status_ax.set(title="rows per status (blue: code ran)", xlabel="rows")
    for ax in axes[:panels - 1]:
        ax.yaxis.set_major_locator(MaxNLocator(integer=True))
    status_ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    for ax in axes[panels:]:
        ax.set_visible(False)
    figure.suptitle(f"{title}: {sum(scores.statuses.values())} rows, {n} whose code ran (histograms)")
    figure.tight_layout()
    return figure


def write_class_figure(scores: ClassScores, path, title: str = "") -> Path:
    """Draw :func:`class_figure` into ``path`` (``.png`` or ``.svg``), atomically, without dates; return it."""
    from ..reproduce.outputs import write_figure

    path = Path(path)
    if path.suffix not in (".png", ".svg"):
        raise ValueError(f"--figure must end in .png or .svg (got {path}); e.g. --figure class.png")
    write_figure(class_figure(scores, title), path.with_suffix(""), (path.suffix,))
    return path
