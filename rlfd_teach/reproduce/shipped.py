"""Paper-scale results shipped with the package, for notebooks that cannot rerun them live.

A reproduction's raw ``curves.npz`` holds every trial's every episode (megabytes).
The notebooks need much less: per method, the mean learning curve with its 95% CI
band, and each trial's average and final performance.  :func:`compact` keeps
exactly that (as float32), plus the run's scale and seed (and a sweep's verdicts), in ``package_data.npz``;
``rlfd-teach reproduce NAME --ship`` copies it to ``rlfd_teach/data/NAME.npz`` and
:func:`load` reads it back.
"""

from __future__ import annotations

import json
import shutil
from importlib import resources
from pathlib import Path

import numpy as np

from ..experiments.results import t_interval
from .summaries import PAPER_DEMONSTRATIONS

DATA_PACKAGE = "rlfd_teach.data"
#: Parts of a summary that are shipped whole, when a reproduction has them: the sensitivity study's verdicts
#: (claims held, effect and p per reading), which its stage-2 readings and its answer are made of, and the
#: hold-out's confirmation of them.
VERDICT_KEYS = ("readings", "promising", "smallest readings where all claims hold", "confirmation", "exploratory seed")
#: Parts of a summary that say how to judge the shipped arrays (Figure 3's early window, in episodes).
SETTING_KEYS = ("figure", "scale", "early_episodes")


def compact(arrays: dict[str, np.ndarray], summary: dict) -> dict[str, np.ndarray]:
    """Mean curves with CI bands and per-trial summaries instead of every trial's every episode.

    A band is the 95% t-interval over demonstrations (trial i used demonstration i mod
    ``n_demos``): over the per-demonstration mean curves, or over the trials of RL, which uses none.
    A ``label/average`` given in ``arrays`` (e.g. per length) is kept, not replaced by the curves' own.
    """
    meta = {key: summary[key] for key in (*SETTING_KEYS, *VERDICT_KEYS) if key in summary}
    small = {"meta": np.array(json.dumps(meta, sort_keys=True))}
    n_demos = min(summary["scale"]["n_demos"], summary["scale"]["n_trials"]) if "scale" in summary else None
    for key, value in arrays.items():
        if key.endswith("/curves"):
            label = key[: -len("/curves")]
            mean, low, high = t_interval(_per_demonstration(value, n_demos, label), axis=value.ndim - 2)
            small[f"{label}/mean_curve"] = mean.astype(np.float32)
            small[f"{label}/ci_low"] = low.astype(np.float32)
            small[f"{label}/ci_high"] = high.astype(np.float32)
            if f"{label}/average" not in arrays:
                small[f"{label}/average"] = value.mean(axis=-1).astype(np.float32)
        elif np.issubdtype(value.dtype, np.floating):
            small[key] = value.astype(np.float32)
        else:
            small[key] = value
    return small


def _per_demonstration(curves: np.ndarray, n_demos: int | None, label: str) -> np.ndarray:
    """(..., n_trials, n_episodes) curves -> (..., n_demos, n_episodes) per-demonstration means (RL: unchanged)."""
    if n_demos is None or "RL" in label.split("/"):
        return curves
    trials = curves.shape[-2]
    ids = np.arange(trials) % n_demos
    return np.stack([curves[..., ids == d, :].mean(axis=-2) for d in range(n_demos)], axis=-2)


def digest_name(name: str, n_demos: int) -> str:
    """The shipped name of reproduction ``name`` with ``n_demos`` demonstrations per type.

    ``name`` at the paper's 10; ``"name.30demos"`` for a powered replication with 30, shipped beside the faithful one.
    """
    return name if n_demos == PAPER_DEMONSTRATIONS else f"{name}.{n_demos}demos"


def data_folder() -> Path:
    """The package's folder of shipped results."""
    return Path(str(resources.files(DATA_PACKAGE)))


def shipped_path(name: str) -> Path:
    """Where the package keeps the shipped results of reproduction ``name``."""
    return data_folder() / f"{name}.npz"


def ship(name: str, out: Path) -> Path:
    """Copy a reproduction's ``package_data.npz`` into the package's data folder."""
    target = shipped_path(name)
    shutil.copyfile(Path(out) / "package_data.npz", target)
    return target


def load(name: str) -> dict:
    """The shipped results of reproduction ``name``: arrays by key, and ``"meta"`` as a dict."""
    path = shipped_path(name)
    if not path.exists():
        raise FileNotFoundError(f"no shipped results for {name!r} ({path}); run `rlfd-teach reproduce {name} --ship`")
    with np.load(path, allow_pickle=False) as stored:
        data = {key: stored[key] for key in stored.files}
    data["meta"] = json.loads(str(data["meta"]))
    return data
