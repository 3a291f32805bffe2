"""The Cart Pole reproductions at reduced scale: every file, the summary's structure, byte-identical reruns."""

import pytest
from reproduction_checks import run_twice_and_check

from rlfd_teach.reproduce import reproduce

FILES = {"cartpole-fig1": ["figure1.png", "figure1.svg", "curves.csv"],
         "cartpole-fig2": ["figure2.png", "figure2.svg"],
         "cartpole-ablation": ["ablation.png", "ablation.svg"]}
CLAIMS = {"cartpole-fig1": [1, 2], "cartpole-fig2": [3, 4, 5, 6, 7, 8], "cartpole-ablation": [1, 2, 3, 4, 5]}


@pytest.fixture(scope="module")
def cache_dir(tmp_path_factory):
    return tmp_path_factory.mktemp("cache")


@pytest.mark.parametrize("name, trials, episodes", [("cartpole-fig1", 3, 30), ("cartpole-fig2", 2, 10),
                                                    ("cartpole-ablation", 2, 20)])
def test_reduced_reproduction_writes_every_file_and_reruns_byte_identically(name, trials, episodes, tmp_path,
                                                                             cache_dir, monkeypatch):
    monkeypatch.setenv("RLFD_TEACH_CACHE", str(cache_dir))
    run_twice_and_check(name, trials, episodes, tmp_path, FILES[name], CLAIMS[name])


def test_ablation_identity_holds_exactly_even_at_reduced_scale(tmp_path, cache_dir, monkeypatch):
    """Initialising with Φ and shaping with look-ahead advice are the same algorithm: identical curves.

    This is the only claim checked at reduced scale: it is exact, not statistical.  The
    statistical claims need the paper's 100 trials (see docs/reproduction.md).
    """
    monkeypatch.setenv("RLFD_TEACH_CACHE", str(cache_dir))
    summary = reproduce("cartpole-ablation", tmp_path, n_trials=2, n_episodes=20, n_jobs=1, progress=False)
    assert summary["claims"][0]["held"] is True


def test_unknown_reproduction_is_a_clear_error(tmp_path):
    with pytest.raises(ValueError, match="name must be one of"):
        reproduce("cartpole-fig9", tmp_path)


def test_claims_markdown_heads_its_report_at_the_level_asked():
    from rlfd_teach.reproduce.claims import Claim, claims_markdown

    claims = [Claim(3, "shaping needs fewer samples", "smallest length reaching 90%", True, {"shaping": 4})]
    summary = claims_markdown("Figure 2", claims).splitlines()
    in_notebook = claims_markdown("Figure 2", claims, heading_level=3).splitlines()
    assert summary[0] == "# Figure 2" and "## Claim 3: shaping needs fewer samples" in summary
    assert in_notebook[0] == "### Figure 2" and "#### Claim 3: shaping needs fewer samples" in in_notebook
    assert not any(line.startswith(("# ", "## ")) for line in in_notebook)
    with pytest.raises(ValueError, match="heading_level must be 1 to 5 \\(got 6\\)"):
        claims_markdown("Figure 2", claims, heading_level=6)
