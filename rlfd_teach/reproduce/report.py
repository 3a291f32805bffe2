"""The files every reproduction writes: figure, raw curves, tidy CSVs, the claims summary, the shipped digest."""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt

from . import outputs, shipped
from .claims import Claim, claims_markdown

TRIAL_COLUMNS = ["trial", "average", "final", "final_explore"]
CURVE_COLUMNS = ["method", "episode", "mean", "ci95_low", "ci95_high"]


def write_reproduction(out: Path, name: str, figure, arrays: dict, trial_header: list[str], trial_rows: list,
                       curve_rows: list | None, summary: dict, claims, title: str, preamble: str,
                       shipped_arrays: dict | None = None, **headings) -> None:
    """``name``.png/.svg, curves.npz, trials.csv (+ curves.csv), summary.json/.md and package_data.npz in ``out``.

    ``trial_header`` names the columns before :data:`TRIAL_COLUMNS` (e.g. method and
    demonstration length); ``claims``, ``shipped_arrays`` and ``headings`` as for :func:`write_summary`.
    """
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    outputs.write_figure(figure, out / name)
    plt.close(figure)
    outputs.write_npz(out / "curves.npz", arrays)
    outputs.write_csv(out / "trials.csv", [*trial_header, *TRIAL_COLUMNS], trial_rows)
    if curve_rows is not None:
        outputs.write_csv(out / "curves.csv", CURVE_COLUMNS, curve_rows)
    write_summary(out, arrays if shipped_arrays is None else shipped_arrays, summary, claims, title, preamble,
                  **headings)


def write_summary(out: Path, arrays: dict, summary: dict, claims, title: str, preamble: str, *,
                  reading_title: str = "The same claims with '{label}' as RLfD (shaping)",
                  reading_note: str = "Not the paper's reading: see docs/reproduction.md.") -> None:
    """summary.json, summary.md and the compact package_data.npz (of ``arrays``) of a reproduction.

    ``claims`` is a list of :class:`Claim`, or a dict of such lists by the method
    that stood for RLfD (shaping): the paper's reading first, then other readings
    (look-ahead advice), each judged by the same criteria.  Each other reading's section is
    headed ``reading_title`` (``{label}``: its key) and opens with ``reading_note``.
    """
    readings = claims if isinstance(claims, dict) else {None: claims}
    (_, main_claims), *others = readings.items()
    summary["claims"] = [claim.as_dict() for claim in main_claims]
    text = claims_markdown(title, main_claims, preamble)
    for label, other in others:
        summary[f"claims[{label}]"] = [claim.as_dict() for claim in other]
        text += "\n" + claims_markdown(reading_title.format(label=label), other, reading_note).replace("# ", "## ", 1)
    outputs.write_json(out / "summary.json", summary)
    outputs.write_text(out / "summary.md", text)
    outputs.write_npz(out / "package_data.npz", shipped.compact(arrays, summary))


__all__ = ["Claim", "write_reproduction", "write_summary"]
