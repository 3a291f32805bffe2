"""Every claim judged from the shipped digests: docs/reproduction.md's tables and prose, and the README's findings.

Each number the docs' per-claim, power, Figure 1 and ablation tables show, and each number of the prose about the
claims (Figures 1-4, the ablation) and of the README's "What we found", is recomputed here from the shipped data.
"""

from pathlib import Path

import numpy as np
import pytest

from rlfd_teach.reproduce import verdicts
from rlfd_teach.reproduce.claims import EQUIVALENCE_MARGIN, MUCH, SESOI_CAP_FRACTION
from rlfd_teach.reproduce.shipped import load
from rlfd_teach.reproduce.statistics import Sample

ROOT = Path(__file__).resolve().parents[1]
SHAPING, LOOK_AHEAD = verdicts.SHAPING, verdicts.LOOK_AHEAD


def flat(path: Path) -> str:
    return " ".join(path.read_text(encoding="utf-8").split())


@pytest.fixture(scope="module")
def claims():
    return {key: {claim.number: claim for claim in figure} for key, figure in verdicts.shipped_claims().items()}


@pytest.fixture(scope="module")
def docs():
    return (ROOT / "docs" / "reproduction.md").read_text(encoding="utf-8")


def test_the_generated_tables_are_the_shipped_datas(claims, docs):
    as_lists = {key: list(figure.values()) for key, figure in claims.items()}
    for block in (verdicts.claims_block(as_lists), verdicts.power_block(as_lists), verdicts.ablation_block(),
                  verdicts.figure1_block(), verdicts.replication_block(), verdicts.powered_block()):
        assert block in docs, f"a generated table of docs/reproduction.md is stale: run `python " \
                              f"tools/sensitivity_docs.py` ({block.splitlines()[0]})"


def test_every_claim_of_every_figure_is_judged_with_its_effect_and_interval(claims):
    numbers = {key[0]: sorted(figure) for key, figure in claims.items()}
    assert numbers == {"Figure 1": [1, 2], "Figure 2": [3, 4, 5, 6, 7, 8], "ablation": [1, 2, 3, 4, 5],
                       "Figure 3": [1, 2, 3, 4], "Figure 4": [5, 6, 7, 8, 9, 10]}
    for (figure, _), figure_claims in claims.items():
        for number, claim in figure_claims.items():
            assert claim.held in (True, False) and claim.section
            for t in claim.tests.values():
                assert t["p"] <= t["p_holm"] <= 1 and t["ci95"][0] <= t["difference"] <= t["ci95"][1]
                assert t["trial_level"]["n"][0] == 100 and max(t["clusters"]) <= 100
            if claim.effect:
                low, high = claim.effect["ci95"]
                assert low <= claim.effect["estimate"] <= high


def test_figure_2s_claims_use_the_same_shipped_numbers_as_its_table(claims):
    figure2 = load("cartpole-fig2")
    at_4 = list(figure2["lengths"]).index(4)
    claim_5 = claims[("Figure 2", SHAPING)][5]
    (test,) = claim_5.tests.values()
    assert test["mean_a"] == pytest.approx(figure2[f"{SHAPING}/average"][at_4].astype(float).mean())
    assert test["mean_b"] == pytest.approx(figure2["RL/average"].astype(float).mean())


def signed(value: float) -> str:
    return f"{value:+.1f}"


def interval(t: dict) -> str:
    return f"[{signed(t['ci95'][0])}, {signed(t['ci95'][1])}]"


def only(claim) -> dict:
    (t,) = claim.tests.values()
    return t


def test_the_docs_prose_states_the_shipped_verdicts(claims, docs):
    text = " ".join(docs.split())
    figure1, look1 = claims[("Figure 1", SHAPING)], claims[("Figure 1", LOOK_AHEAD)]
    figure2, look2 = claims[("Figure 2", SHAPING)], claims[("Figure 2", LOOK_AHEAD)]
    ablation, figure3, figure4 = claims[("ablation", None)], claims[("Figure 3", None)], claims[("Figure 4", None)]
    data1 = load("cartpole-fig1")
    hat_means = Sample.by_demonstration(data1["RLfD (HAT)/average"]).means()
    worse, poor = figure1[2].tests.values()
    look_worse = next(iter(look1[2].tests.values()))
    speed5, speed5_look = only(figure2[5]), only(look2[5])
    hat6, lfd6 = figure2[6].tests.values()
    last7 = list(figure2[7].tests.values())[-1]
    init_test, shape_test = ablation[5].tests.values()
    fig3_rl, fig3_hat = figure3[1].tests["shaping > 1.1 × RL (average)"], figure3[2].tests["shaping > HAT (average)"]
    early3, late3 = figure3[3].tests.values()
    assert not figure3[3].held and figure3[4].held  # the prose: HAT's early gain is the opposite; LfD is poor
    (lfd4,) = figure3[4].tests.values()
    early_episodes = load("mario-fig3")["meta"]["early_episodes"]
    t4 = figure4[6].tests
    points = {t: load("mario-fig4")[f"demonstrator/{t}/points"].astype(float).mean()
              for t in ("suboptimal RL", "hand-coded", "simulated human", "near-optimal RL")}
    eight = figure2[8].effect
    much = MUCH * speed5["mean_b"]
    stated = [
        f"shaping − RL = {signed(only(figure1[1])['difference'])} {interval(only(figure1[1]))} per demonstration",
        f"Shaping − HAT is {signed(worse['difference'])} {interval(worse)} steps per episode (Holm p = "
        f"{worse['p_holm']:.2g}): the ten demonstrations' HAT means range from {hat_means.min():.0f} to "
        f"{hat_means.max():.0f}, and the trial-level test of the same contrast (p = {worse['trial_level']['p']:.2g})",
        f"poor ({poor['mean_a']:.0f} < {poor['mean_b']:.0f}, Holm p = {poor['p_holm']:.2g})",
        f"claim 2 holds ({signed(look_worse['difference'])} {interval(look_worse)}, Holm p = "
        f"{look_worse['p_holm']:.2g})",
        f"{only(look1[1])['mean_a']:.1f} vs {only(look1[1])['mean_b']:.1f} steps per episode "
        f"({signed(only(look1[1])['difference'])} {interval(only(look1[1]))} per demonstration)",
        f"averages {init_test['mean_a']:.1f} against {init_test['mean_b']:.1f} for initialising alone "
        f"({signed(init_test['difference'])} {interval(init_test)} per demonstration); it does beat shaping alone "
        f"({signed(shape_test['difference'])} {interval(shape_test)})",
        f"(90% of the best average, {figure2[3].evidence['threshold (steps per episode)']:.1f}), which HAT reaches at "
        f"{figure2[3].evidence['smallest length, HAT']} steps (bootstrap probability that the verdict holds: "
        f"{figure2[3].probability:.2f})",
        f"(≥ 475 steps only at {figure2[4].evidence['lengths where LfD is near-optimal'][0]} of the judged lengths; "
        f"bootstrap probability {figure2[4].probability:.2f}, since "
        f"{figure2[4].evidence['LfD final by length'][-1]:.1f} is close",
        f"{figure2[5].effect['estimate']:.0f}× fewer than LfD needs (2048; bootstrap probability "
        f"{figure2[5].probability:.2f})",
        f"shaping averages {speed5['mean_a']:.1f} steps per episode over learning against RL's {speed5['mean_b']:.1f} "
        f"(shaping − RL = {signed(speed5['difference'])} {interval(speed5)} per demonstration, where \"much\" asks for "
        f"at least {signed(much)})",
        f"averages {eight['estimate']:.1f} [{eight['ci95'][0]:.1f}, {eight['ci95'][1]:.1f}]",
        f"HAT − shaping is {signed(hat6['difference'])} {interval(hat6)} and LfD − shaping "
        f"{signed(lfd6['difference'])} {interval(lfd6)} steps",
        f"({signed(last7['difference'])} {interval(last7)}, Holm p = {last7['p_holm']:.2g})",
        f"shaping averages {speed5_look['mean_a']:.1f}, {signed(speed5_look['difference'])} {interval(speed5_look)} "
        "steps above RL",
        f"HAT − shaping = {signed(next(iter(look2[6].tests.values()))['difference'])} "
        f"{interval(next(iter(look2[6].tests.values())))}",
        f"({fig3_rl['mean_a']:.0f} vs {fig3_rl['mean_b']:.0f} points per episode, {signed(fig3_rl['difference'])} "
        f"{interval(fig3_rl)}; +{fig3_rl['difference'] / fig3_rl['mean_b']:.0%}",
        f"and than HAT ({signed(fig3_hat['difference'])} {interval(fig3_hat)}, claim 2 holds)",
        f"over the first {early_episodes} episodes HAT averages {early3['mean_a']:.0f} points against RL's "
        f"{early3['mean_b']:.0f} ({signed(early3['difference'])} {interval(early3)}), and over the rest it is not "
        f"equivalent to RL either ({signed(late3['difference'])} {interval(late3)}); LfD is poor (claim 4 holds: "
        f"{lfd4['mean_b']:.0f} points, {signed(lfd4['difference'])} {interval(lfd4)} below RL's last "
        f"{early_episodes} episodes, Holm p = {lfd4['p_holm']:.2g})",
        f"agent ({points['suboptimal RL']:.0f} points) ties the hand-coded one ({points['hand-coded']:.0f})",
        f"the *simulated* human ({points['simulated human']:.0f})",
        f"the near-optimal agent is best ({points['near-optimal RL']:.0f})",
        f"hand-coded (Holm p = {t4['shaping > RLfD (HAT), hand-coded']['p_holm']:.2g}) and near-optimal (Holm "
        f"p = {t4['shaping > RLfD (HAT), near-optimal RL']['p_holm']:.2g}) demonstrations",
        f"suboptimal (Holm p = {figure4[8].tests['shaping > LfD, final, suboptimal RL']['p_holm']:.2g}) and "
        f"near-optimal (Holm p = {figure4[8].tests['shaping > LfD, final, near-optimal RL']['p_holm']:.2g}) ones",
        f"(claim 9; bootstrap probability {figure4[9].probability:.2f})",
    ]
    assert [phrase for phrase in stated if phrase not in text] == []
    # The verdicts the prose states in words.
    assert (figure1[1].held, figure1[2].held, look1[2].held) == (False, False, True)
    assert [n for n, c in figure2.items() if c.held] == [4] and [n for n, c in look2.items() if c.held] == [3, 4]
    assert figure2[5].conditions["near-optimal ≥ 100× shorter than LfD"] and not figure2[5].held
    assert not ablation[5].held and not figure3[1].held and figure3[2].held
    assert not any(figure4[n].held for n in (5, 6, 7, 8, 9, 10))
    assert all(t4[f"shaping > RL, {t}"]["significant"] for t in points)  # faster than RL for every demonstrator
    assert not any(t["significant"] for name, t in figure4[10].tests.items() if name.startswith("HAT > RL"))
    assert [t["significant"] for t in figure2[7].tests.values()] == [True] * 10 + [False]  # 1 ... 512, not 1024


def test_the_readme_states_the_shipped_verdicts(claims):
    readme = flat(ROOT / "README.md")
    figure1, figure2 = claims[("Figure 1", SHAPING)], claims[("Figure 2", SHAPING)]
    worse = next(iter(figure1[2].tests.values()))
    look = only(claims[("Figure 1", LOOK_AHEAD)][1])
    sweep = {r["label"]: r for r in load("cartpole-sensitivity")["meta"]["readings"]}
    pessimistic = sweep["initial_q = pessimistic"]["claims"]["1"]
    stated = [
        f"shaping − HAT = {signed(worse['difference'])} {interval(worse)} steps per episode, Holm p = "
        f"{worse['p_holm']:.2g}",
        f"(493 vs 464, {signed(look['difference'])} {interval(look)} per demonstration)",
        f"({figure2[5].evidence['shortest near-optimal length, shaping']} steps vs LfD's 2048)",
        f"+{pessimistic['effect']:.0%} [+{pessimistic['ci95'][0]:.0%}, +{pessimistic['ci95'][1]:.0%}]",
    ]
    data1, figure3 = load("cartpole-fig1"), claims[("Figure 3", None)][1]
    mean = {label: data1[f"{label}/average"].astype(float).mean() for label in ("RL", SHAPING)}
    rl_pessimistic = load("cartpole-sensitivity")["initial_q = pessimistic/RL/average"].astype(float).mean()
    fig3 = only(figure3)
    stated += [
        f"({mean[SHAPING]:.0f} vs {mean['RL']:.0f} steps per episode)",
        f"not by the {MUCH:.0%} we fixed for \"much\"",
        f"{len(sweep)} readings at the paper's 100 trials × 1000 episodes",
        f"RL averages {rl_pessimistic:.0f} steps per episode instead of {mean['RL']:.0f}",
        f"shaping learns faster than RL (+{fig3['difference'] / fig3['mean_b']:.0%}, short of \"much\")",
        f"(an equivalence test within ±{EQUIVALENCE_MARGIN:.0%})",
        f"below our smallest effect of interest, {SESOI_CAP_FRACTION:.0%} of the cap",
    ]
    held_out = {r["label"]: r for r in load("cartpole-holdout")["meta"]["confirmation"]}
    out_gain = held_out["initial_q = pessimistic"]["claim 1 (hold-out)"]
    powered = {claim.number: claim for claim in verdicts.POWERED["cartpole-fig1"][1](
        load("cartpole-fig1.30demos"))[SHAPING]}[2].tests["shaping > HAT + SESOI (average)"]
    stated += [
        f"the {len(held_out) - 1} readings the study's fixed rule selected",
        f"confirms {sum(bool(r['confirmed']) for r in held_out.values())} of them",
        f"+{out_gain['effect']:.0%} [+{out_gain['ci95'][0]:.0%}, +{out_gain['ci95'][1]:.0%}]",
        f"({signed(powered['difference'])} [{powered['ci95'][0]:+.1f}, {powered['ci95'][1]:+.0f}], Holm p = "
        f"{powered['p_holm']:.2g})",
    ]
    assert [phrase for phrase in stated if phrase not in readme] == []
    most = max(r["claims held"] for r in sweep.values())
    assert most == 4 and not any(r["claims"]["6"]["held"] for r in sweep.values())  # "Four hold", "none all six"
    assert [label for label, r in sweep.items() if r["claims"]["2"]["held"]] == ["cap = 10000"]


def test_a_simulated_replication_with_more_demonstrations_firms_up_a_verdict_near_its_threshold():
    """Claim 9's ranking at the demonstration level: more demonstrations drawn from a population where it fails
    make it fail more surely; with the observed number the probability is the claim's own bootstrap probability."""
    from rlfd_teach.reproduce.mario_claims import ranking_replications

    order, arms = verdicts._figure4(load("mario-fig4"))
    simulated = ranking_replications(order, arms, (10, 40))
    assert simulated[40] <= simulated[10] < 0.05


def test_the_power_search_finds_the_textbook_sample_size():
    """A paired design with unit SD of the differences and a true effect of 0.5 SD needs 27 pairs for 80% power
    (one-sided α = 0.05; the non-central t gives 27, the normal approximation 25)."""
    from scipy import stats

    half = stats.t.ppf(0.975, 9) / np.sqrt(10)  # the 95% half-width of 10 differences with SD 1
    t = {"clusters": [10, 10], "df": 9.0, "difference": 0.0, "ci95": [-half, half]}
    assert verdicts.demonstrations_for_power(t, 0.5) == 27
    assert verdicts.demonstrations_for_power(t, -0.1) is None


def test_a_powered_replication_extends_the_faithful_one_and_the_docs_say_where_they_disagree(docs):
    """The powered digests: the paper's design with more demonstrations, whose first trials are the faithful run's."""
    stems = verdicts.powered_replications()
    assert {"cartpole-fig1.30demos", "cartpole-fig2.30demos", "cartpole-ablation.30demos", "mario-fig3.30demos",
            "mario-fig4.30demos"} <= set(stems)
    for stem in stems:
        powered, faithful = load(stem), load(stem.split(".")[0])
        scale = powered["meta"]["scale"]
        assert (scale["n_demos"], scale["n_trials"]) == (30, 300)
        assert scale["seed"] == faithful["meta"]["scale"]["seed"]
        # RL uses no demonstration: its first 100 trials are the faithful run's; trial 0 of every arm (at every
        # demonstration length, for Figure 2) uses demonstration 0 with the same seed in both
        assert powered["RL/average"][:100].tolist() == faithful["RL/average"].tolist()
        arms = [key for key in faithful if key.endswith("/average") and key != "RL/average"]
        assert arms and set(arms) <= set(powered)
        for key in arms:
            assert powered[key].shape[:-1] == faithful[key].shape[:-1], (stem, key)
            assert powered[key][..., 0].tolist() == faithful[key][..., 0].tolist(), (stem, key)
    text = " ".join(docs.split())
    figure1 = {claim.number: claim for claim in verdicts.POWERED["cartpole-fig1"][1](
        load("cartpole-fig1.30demos"))[SHAPING]}
    faithful1 = {claim.number: claim for claim in verdicts.POWERED["cartpole-fig1"][1](load("cartpole-fig1"))[SHAPING]}
    name = "shaping > HAT + SESOI (average)"
    worse, before = figure1[2].tests[name], faithful1[2].tests[name]
    assert figure1[2].held and not faithful1[2].held  # the prose: claim 2 holds with 30 demonstrations only
    assert (f"(shaping − HAT = {signed(worse['difference'])} [{worse['ci95'][0]:+.1f}, {worse['ci95'][1]:+.0f}], "
            f"Holm p = {worse['p_holm']:.2g}), where 10 demonstrations could not tell {signed(before['difference'])} "
            f"from noise (p = {before['p_holm']:.2g})") in text
    figure4 = {claim.number: claim for claim in verdicts.POWERED["mario-fig4"][1](load("mario-fig4.30demos"))[None]}
    faithful4 = {claim.number: claim for claim in verdicts.POWERED["mario-fig4"][1](load("mario-fig4"))[None]}
    weakest = min(figure4[8].tests.values(), key=lambda t: t["difference"])
    assert figure4[8].held and not faithful4[8].held  # the prose: claim 8 holds with 30 demonstrations only
    assert (f"+{weakest['difference']:.0f} [+{weakest['ci95'][0]:.0f}, +{weakest['ci95'][1]:.0f}] points, Holm p = "
            f"{weakest['p_holm']:.2g}") in text
    assert weakest is figure4[8].tests["shaping > LfD, final, near-optimal RL"]  # "the weakest, near-optimal RL"
    for arm in (SHAPING, LOOK_AHEAD):  # "for either shaping arm": claim 7 judges HAT against LfD, not shaping
        figure2 = {claim.number: claim for claim in verdicts.POWERED["cartpole-fig2"][1](
            load("cartpole-fig2.30demos"))[arm]}
        faithful2 = {claim.number: claim for claim in verdicts.POWERED["cartpole-fig2"][1](load("cartpole-fig2"))[arm]}
        assert figure2[7].held and not faithful2[7].held
    weakest, before = (min(claims[7].tests.values(), key=lambda t: t["difference"]) for claims in (figure2, faithful2))
    assert weakest is figure2[7].tests["HAT > LfD + SESOI (final, 1024-step demonstrations)"]  # "the weakest, 1024"
    assert (f"{signed(weakest['difference'])} [{signed(weakest['ci95'][0])}, {signed(weakest['ci95'][1])}] steps, Holm "
            f"p = {weakest['p_holm']:.2g}, where 10 demonstrations could not tell {signed(before['difference'])} from "
            f"noise, p = {before['p_holm']:.2g}") in text
