"""What every reduced-scale reproduction test checks: all files, byte-identical reruns, the summary's structure."""

import dataclasses
import json

import numpy as np

from rlfd_teach.cli import main
from rlfd_teach.reproduce import reproduce
from rlfd_teach.reproduce.claims import Claim

COMMON_FILES = ["curves.npz", "trials.csv", "summary.json", "summary.md", "package_data.npz"]


def run_twice_and_check(name: str, trials: int, episodes: int, tmp_path, files: list[str], claims: list[int],
                        at_most_episodes: bool = False):
    """Run ``name`` through the CLI and through :func:`reproduce`; check both runs; return (folder, summary, md).

    ``at_most_episodes``: some curves may be shorter than ``episodes`` (the sensitivity study's long caps).
    """
    first, second = tmp_path / "first", tmp_path / "second"
    assert main(["reproduce", name, "--trials", str(trials), "--episodes", str(episodes), "--n-jobs", "1",
                 "--out", str(first), "--no-progress"]) == 0
    reproduce(name, second, n_trials=trials, n_episodes=episodes, n_jobs=1, progress=False)
    for file in [*files, *COMMON_FILES]:
        assert (first / file).stat().st_size > 0, file
        assert (first / file).read_bytes() == (second / file).read_bytes(), f"{file} differs between reruns"

    summary = json.loads((first / "summary.json").read_text())
    assert summary["scale"]["n_trials"] == trials and summary["scale"]["n_episodes"] == episodes
    assert [claim["number"] for claim in summary["claims"]] == claims
    for claim in summary["claims"]:
        assert set(claim) == {field.name for field in dataclasses.fields(Claim)}
        assert claim["held"] in (True, False) and claim["criterion"]
        assert claim["evidence"] or claim["tests"] or claim["conditions"]
        for test in claim["tests"].values():  # every test at the demonstration level, Holm-adjusted, with its CI
            assert test["p_holm"] >= test["p"] and test["ci95"][0] <= test["difference"] <= test["ci95"][1]
            assert "trial_level" in test
    markdown = (first / "summary.md").read_text()
    assert "REDUCED scale" in markdown and all(f"## Claim {n}" in markdown for n in claims)

    with np.load(first / "curves.npz") as arrays:
        curves = {key: arrays[key] for key in arrays.files if key.endswith("curves")}
    assert curves and all(c.shape[-2] == trials for c in curves.values())
    lengths = {c.shape[-1] for c in curves.values()}
    assert max(lengths) == episodes and (at_most_episodes or lengths == {episodes})
    return first, summary, markdown
