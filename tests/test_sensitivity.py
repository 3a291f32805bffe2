"""The sensitivity study: its grid, the fixed rule for combinations, and the reduced run's files."""

import dataclasses
import json

import numpy as np
import pytest
from reproduction_checks import run_twice_and_check

from rlfd_teach.domains.cartpole import CARTPOLE
from rlfd_teach.experiments import run_trials
from rlfd_teach.methods import rlfd_shaping
from rlfd_teach.reproduce import sensitivity as study
from rlfd_teach.reproduce.cartpole import Scale, cartpole_demonstrations
from rlfd_teach.reproduce.claims import Claim

DEFAULT = study.DEFAULT


def fake_claims(held: list[bool], gain: float = 0.0) -> list[Claim]:
    """Six claims; claim 1's test and effect carry the relative gain of shaping over RL."""
    claims = []
    for number, verdict in zip(study.CLAIM_NUMBERS, held):
        test = {"difference": gain * 100, "mean_b": 100.0, "p": 0.01, "p_holm": 0.02}
        claims.append(Claim(number, f"claim {number}", "criterion", verdict,
                            tests={"test": test} if number == 1 else {},
                            effect={"estimate": gain * 100, "ci95": [gain * 100 - 1, gain * 100 + 1]}))
    return claims


def test_the_grid_varies_each_question_alone_from_the_default():
    singles = study.single_readings()
    assert singles[0] == DEFAULT and DEFAULT.label == "default" and DEFAULT.changes() == {}
    assert all(len(reading.changes()) == 1 for reading in singles[1:])
    assert len(singles) == 1 + sum(len(choices) - 1 for choices in study.QUESTIONS.values())
    assert {name: choices[0] for name, choices in study.QUESTIONS.items()} == dataclasses.asdict(DEFAULT)
    assert dataclasses.replace(DEFAULT, sigma=0.5).label == "sigma = 0.5"


def test_the_default_reading_is_the_papers_recipe_and_look_ahead_is_acting_on_q_plus_phi():
    methods = DEFAULT.methods()
    assert methods[study.SHAPING] == rlfd_shaping(0.2)
    shaped = dataclasses.replace(DEFAULT, acting="Q + Φ", next_action="greedy").methods()[study.SHAPING]
    assert shaped.look_ahead and shaped.next_action == "greedy"


def test_promising_and_combinations_follow_the_fixed_rule():
    sigma, acting, greedy, demo = (dataclasses.replace(DEFAULT, **change) for change in (
        {"sigma": 0.5}, {"acting": "Q + Φ"}, {"next_action": "greedy"}, {"demonstrator": study.DEMONSTRATORS[2]}))
    base = [False, True, False, True, True, False]
    verdicts = {DEFAULT: fake_claims(base, gain=-0.1),
                sigma: fake_claims([False, True, True, True, True, False], gain=-0.2),  # one more claim holds
                acting: fake_claims(base, gain=0.05),  # claim 1's effect is larger
                greedy: fake_claims(base, gain=-0.1),  # neither: not promising
                demo: fake_claims([False, False, False, True, True, False], gain=0.2)}  # larger effect
    assert study.promising(verdicts) == [sigma, acting, demo]
    combined = study.combinations(verdicts)
    pairs = [dataclasses.replace(DEFAULT, **a.changes(), **b.changes()) for a, b in
             [(sigma, acting), (sigma, demo), (acting, demo)]]
    assert combined == [*pairs, dataclasses.replace(DEFAULT, sigma=0.5, acting="Q + Φ",
                                                    demonstrator=study.DEMONSTRATORS[2])]


def test_smallest_readings_are_those_with_fewest_changes_where_all_claims_hold():
    one = dataclasses.replace(DEFAULT, sigma=0.5)
    two = dataclasses.replace(DEFAULT, sigma=0.1, acting="Q + Φ")
    other = dataclasses.replace(DEFAULT, acting="Q + Φ")
    verdicts = {DEFAULT: fake_claims([False] * 6), two: fake_claims([True] * 6), one: fake_claims([True] * 6),
                other: fake_claims([True] * 5 + [False])}
    assert study.smallest_readings(verdicts) == [one]
    assert study.smallest_readings({DEFAULT: fake_claims([False] * 6)}) == []


def test_the_default_reading_runs_exactly_figure_1s_trials(tmp_path, monkeypatch):
    monkeypatch.setenv("RLFD_TEACH_CACHE", str(tmp_path))
    scale = Scale(n_trials=2, n_episodes=10, n_jobs=1)
    sweep = study.Sweep(scale, study.JoblibBackend(1), bar=None)
    results = sweep.run([DEFAULT])[DEFAULT]
    figure1 = run_trials(CARTPOLE, rlfd_shaping(0.2), n_trials=2, n_episodes=10, seed=scale.seed, cache=False,
                         demonstrations=cartpole_demonstrations(128, scale), progress=False)
    np.testing.assert_array_equal(results[study.SHAPING][study.LENGTHS.index(128)].curves, figure1.curves)


@pytest.mark.parametrize("trials, episodes", [(1, 5)])
def test_reduced_sensitivity_writes_every_file_and_reruns_byte_identically(trials, episodes, tmp_path, monkeypatch):
    monkeypatch.setenv("RLFD_TEACH_CACHE", str(tmp_path / "cache"))
    folder, summary, markdown = run_twice_and_check("cartpole-sensitivity", trials, episodes, tmp_path,
                                                    ["sensitivity.png", "sensitivity.svg"], list(study.CLAIM_NUMBERS),
                                                    at_most_episodes=True)
    readings = summary["readings"]
    assert readings[0]["label"] == "default" and len(readings) >= len(study.single_readings())
    assert all(set(r["claims"]) == {str(n) for n in study.CLAIM_NUMBERS} for r in readings)
    assert "| reading | held |" in markdown and "The same claims under the reading 'sigma = 0.5'" in markdown
    assert isinstance(json.loads((folder / "summary.json").read_text())["smallest readings where all claims hold"],
                      list)


# --- the readings that change how a trial runs (Cart Pole domain, prior step) -----------------------------------

def test_fitted_initial_weights_reproduce_the_prior_through_the_tile_coder():
    from rlfd_teach.c45 import C45Classifier
    from rlfd_teach.priors.prior_step import fitted_weights_into
    from rlfd_teach.priors.spec import KIND_TREE, make_spec
    from rlfd_teach.tiles import active_tiles, make_tile_coder

    coder = make_tile_coder(4, 16, 10)
    rng = np.random.default_rng(0)
    tree = C45Classifier().fit(rng.random((40, 4)), rng.integers(0, 2, 40))
    flat = make_spec(KIND_TREE, 2, 4, tree=tree.flat_tree_, class_to_action=np.array([0, 1]), B=1.0, C=1.0)
    weights = np.zeros((2, coder.n_features))
    fitted_weights_into(coder, flat, weights)  # b ≡ 1: the fit must be exact
    for state in rng.random((20, 4)):
        assert weights[:, active_tiles(coder, state)].sum(axis=1).tolist() == [1.0, 1.0]


def test_fitted_initialisation_approximates_phi_near_the_demonstration(tmp_path, monkeypatch):
    from rlfd_teach.domains.cartpole import normalise
    from rlfd_teach.experiments import make_agent, make_trial
    from rlfd_teach.priors import build_prior
    from rlfd_teach.tiles import active_tiles

    monkeypatch.setenv("RLFD_TEACH_CACHE", str(tmp_path))
    demo = cartpole_demonstrations(128, Scale(n_trials=1))[0]
    method = rlfd_shaping(0.2, initialise_as="fitted")
    agent = make_agent(make_trial(CARTPOLE, method, demo))
    assert agent.weights.flags.writeable  # the agent learns on its own copy, not on the memoised fit
    phi = build_prior(method, demo, normalise)
    states = normalise(demo.states[:40])
    fitted = np.array([agent.weights[:, active_tiles(agent.coder, s)].sum(axis=1) for s in states])
    assert np.abs(fitted - phi.values(states)).max() < 0.05
    assert not make_agent(make_trial(CARTPOLE, rlfd_shaping(0.2), demo)).weights.any()  # the offset reading: θ₀ = 0


def test_reward_forms_and_pessimistic_initial_values():
    from rlfd_teach.domains.cartpole import REWARDS, SPEC, CartPoleSpec
    from rlfd_teach.experiments import make_trial, run_trial
    from rlfd_teach.learners.config import PAPER_LEARNER
    from rlfd_teach.methods import rl

    def curve(**overrides):
        return run_trial(make_trial(CARTPOLE, rl(), n_episodes=15, eval_episodes=0, seed=3, **overrides))["curve"]

    assert REWARDS["failure"] == (0.0, -1.0)  # the kernel's default: the paper's sparse reward
    default = curve()
    np.testing.assert_array_equal(default, curve(reward="failure", initial_q="zero"))
    assert not np.array_equal(default, curve(reward="alive"))
    assert not np.array_equal(default, curve(initial_q="pessimistic"))
    learner = dataclasses.replace(PAPER_LEARNER["cartpole"], initial_q="pessimistic")
    pessimistic = {r: learner.initial_value(CartPoleSpec(reward=r)) for r in REWARDS}
    assert pessimistic == {"failure": -1.0, "alive": 1.0, "cost": -500.0}
    with pytest.raises(ValueError, match="reward must be one of"):
        dataclasses.replace(SPEC, reward="dense")


def test_a_long_cap_keeps_to_the_step_budget():
    scale = Scale(n_trials=1, n_episodes=1000)
    assert [dataclasses.replace(DEFAULT, cap=cap).n_episodes(scale) for cap in (200, 500, 1000, 10_000)] == [
        1000, 1000, 500, 50]


def test_stage_two_combines_at_most_the_best_four_promising_changes():
    singles = study.single_readings()[1:7]
    verdicts = {DEFAULT: fake_claims([False] * 6, gain=-1.0)}
    verdicts.update({reading: fake_claims([False] * 6, gain=k / 10) for k, reading in enumerate(singles)})
    assert study.promising(verdicts) == singles[2:]  # the four largest gains, in grid order


def test_the_shipped_sweep_holds_every_reading_of_its_summary():
    from rlfd_teach.reproduce.shipped import load, shipped_path

    if not shipped_path("cartpole-sensitivity").exists():
        pytest.fail("rlfd_teach/data/cartpole-sensitivity.npz is missing: run "
                    "`rlfd-teach reproduce cartpole-sensitivity --ship`")
    shipped = load("cartpole-sensitivity")
    assert shipped["meta"]["figure"] == "cartpole-sensitivity"
    labels = {key.split("/")[0] for key in shipped if key not in ("meta", "lengths")}
    assert "default" in labels and len(labels) >= len(study.single_readings())
    n_trials = shipped["meta"]["scale"]["n_trials"]
    for label in labels:  # every reading's per-length numbers, the default's included (it once had only 128's)
        assert shipped[f"{label}/RL/average"].shape == (n_trials,)
        for arm in (study.SHAPING, study.HAT, study.LFD):
            for kind in ("average", "final"):
                assert shipped[f"{label}/{arm}/{kind}"].shape == (len(study.LENGTHS), n_trials), (label, arm, kind)
    assert shipped["default/RL/mean_curve"].ndim == 1
    # The verdicts ship with the arrays (notebook 10 shows them): exactly what the arrays give, judged again.
    readings = {reading["label"]: reading for reading in shipped["meta"]["readings"]}
    assert set(readings) == labels
    again = study.readings_summary(study.reanalyse(shipped))
    assert json.loads(json.dumps(again)) == shipped["meta"]["readings"]
    at_128 = study.LENGTHS.index(study.FIGURE1_LENGTH)
    for label, reading in readings.items():
        claims = reading["claims"]
        assert reading["claims held"] == sum(claim["held"] for claim in claims.values())
        rl_mean = shipped[f"{label}/RL/average"].astype(float).mean()
        shaping_mean = shipped[f"{label}/{study.SHAPING}/average"][at_128].astype(float).mean()
        assert claims["1"]["effect"] == pytest.approx((shaping_mean - rl_mean) / rl_mean, rel=1e-4, abs=1e-6), label
        assert claims["1"]["ci95"][0] <= claims["1"]["effect"] <= claims["1"]["ci95"][1]
        assert all(c["p_holm"] is None or c["p_holm"] >= c["p"] for c in claims.values())
    for label in shipped["meta"]["smallest readings where all claims hold"]:
        assert readings[label]["claims held"] == len(study.CLAIM_NUMBERS)


def test_the_default_readings_per_length_numbers_are_figure_2s():
    """The default reading runs Figure 2's trials, so its per-length averages (repaired in the digest without a
    rerun: they had been overwritten by Figure 1's curves' averages) and finals must be Figure 2's, exactly."""
    from rlfd_teach.reproduce.shipped import load

    sweep, figure2 = load("cartpole-sensitivity"), load("cartpole-fig2")
    at = [list(figure2["lengths"]).index(length) for length in study.LENGTHS]
    for arm in (study.SHAPING, study.HAT, study.LFD):
        for kind in ("average", "final"):
            np.testing.assert_array_equal(sweep[f"default/{arm}/{kind}"], figure2[f"{arm}/{kind}"][at])


def test_compact_keeps_a_per_length_average_beside_figure_1s_curves():
    """The digest bug: a reading's Figure 1 curves must not overwrite its per-length averages."""
    from rlfd_teach.reproduce.shipped import compact

    curves = np.random.default_rng(0).random((len(study.LENGTHS), 20, 7))
    arrays = {f"default/{study.SHAPING}/average": curves.mean(axis=-1), f"default/{study.SHAPING}/curves": curves[2]}
    small = compact(arrays, {"scale": {"n_demos": 10, "n_trials": 20}})
    assert small[f"default/{study.SHAPING}/average"].shape == (len(study.LENGTHS), 20)
    assert small[f"default/{study.SHAPING}/mean_curve"].shape == (7,)
    per_demonstration = np.stack([curves[2][d::10].mean(axis=0) for d in range(10)])
    half = small[f"default/{study.SHAPING}/ci_high"] - small[f"default/{study.SHAPING}/mean_curve"]
    expected = 2.2621571627409915 * per_demonstration.std(axis=0, ddof=1) / np.sqrt(10)  # t(0.975, 9): 10 demos
    np.testing.assert_allclose(half, expected, rtol=1e-5)


def test_the_docs_table_is_the_shipped_runs():
    from pathlib import Path

    from rlfd_teach.reproduce.shipped import load

    docs = (Path(__file__).resolve().parents[1] / "docs" / "reproduction.md").read_text(encoding="utf-8")
    block = study.docs_block(load("cartpole-sensitivity")["meta"])
    assert block.startswith(study.DOCS_BLOCK[0]) and block.endswith(study.DOCS_BLOCK[1])
    assert block in docs, "docs/reproduction.md's sensitivity table is not the shipped run's: run " \
                          "`python tools/sensitivity_docs.py`"


def test_the_docs_answer_states_the_shipped_numbers():
    """Every number of docs/reproduction.md's answer paragraphs, recomputed from the shipped digest."""
    from pathlib import Path

    from rlfd_teach.reproduce.shipped import load

    docs = " ".join((Path(__file__).resolve().parents[1] / "docs" / "reproduction.md").read_text(encoding="utf-8")
                    .split())
    sweep = load("cartpole-sensitivity")
    at_128, at_longest = study.LENGTHS.index(study.FIGURE1_LENGTH), len(study.LENGTHS) - 1

    def mean(label, arm, kind="average", at=at_128):
        values = sweep[f"{label}/{arm}/{kind}"].astype(float)
        return (values[at] if values.ndim == 2 else values).mean()

    def final(label, arm):
        return mean(label, arm, "final", at_longest)

    readings = {reading["label"]: reading for reading in sweep["meta"]["readings"]}

    def gain(label, number, digits=0):
        claim = readings[label]["claims"][number]
        low, high = claim["ci95"]
        return f"{claim['effect']:+.{digits}%} [{low:+.{digits}%}, {high:+.{digits}%}]"

    def holm(label, number):
        return f"Holm p = {readings[label]['claims'][number]['p_holm']:.2g}"

    pessimistic, alive = "initial_q = pessimistic", "reward = alive"
    look_ahead, short_cap = "acting = Q + Φ; initial_q = pessimistic", "cap = 200; initial_q = pessimistic"
    stage1 = {reading: claims for reading, claims in study.reanalyse(sweep).items() if len(reading.changes()) <= 1}
    would_combine = [reading.label for reading in study.promising(study.decide_readings(stage1))]
    sigma_gains = sorted(readings[f"sigma = {sigma}"]["claims"]["1"]["effect"] for sigma in (0.05, 0.1, 0.5))
    assert not any(readings[f"sigma = {sigma}"]["claims"]["1"]["held"] for sigma in (0.05, 0.1, 0.5))
    stated = [
        f"it averages {mean(pessimistic, 'RL'):.0f} steps per episode over the 1000 episodes instead of "
        f"{mean('default', 'RL'):.0f}",
        f"shaping {mean(pessimistic, study.SHAPING):.0f} steps per episode, {gain(pessimistic, '1')}, "
        f"{holm(pessimistic, '1')}",
        f"Claim 2 does not survive the correction across the readings ({holm(look_ahead, '2')})",
        f"shaping's final policy balances every episode ({final(look_ahead, study.SHAPING):.1f}), and HAT "
        f"({final(look_ahead, study.HAT):.1f}) and LfD ({final(look_ahead, study.LFD):.1f}) cannot beat it",
        f"({mean(short_cap, study.LFD):.0f} steps per episode, more than half the 200-step cap)",
        f"HAT {final(short_cap, study.HAT):.1f} and LfD {final(short_cap, study.LFD):.1f} against shaping's "
        f"{final(short_cap, study.SHAPING):.1f} ({gain(short_cap, '6', 1)}, {holm(short_cap, '6')})",
        f"claims 1 and 2 hold ({gain('cap = 10000', '1')} over RL)",
        f"balances for {final('cap = 10000', study.SHAPING):,.0f} steps",
        f"at 2048 steps HAT ({final(alive, study.HAT):.1f}) and LfD ({final(alive, study.LFD):.1f}) end above shaping "
        f"({final(alive, study.SHAPING):.1f}), but the smaller gain, {gain(alive, '6', 1)}, is not significant "
        f"({holm(alive, '6')})",
        f"Nor does claim 1 ({gain(alive, '1')} over RL, {holm(alive, '1')})",
        f"RL averages {mean(alive, 'RL'):.0f} steps per episode instead of {mean('default', 'RL'):.0f}",
        f"HAT ({mean(alive, study.HAT):.0f}) now beats shaping ({mean(alive, study.SHAPING):.0f})",
        f"would have combined {', '.join(would_combine[:-1])} and {would_combine[-1]}",
        f"σ never makes claim 1 hold on its own ({sigma_gains[0]:.0%} to {sigma_gains[-1]:.0%})".replace("-", "−"),
    ]
    held = {n: [label for label, r in readings.items() if r["claims"][n]["held"]] for n in "123456"}
    assert held["2"] == ["cap = 10000"] and held["6"] == []  # "Claim 2 holds under one reading only ... 6 under none"
    most = max(r["claims held"] for r in readings.values())
    assert most == 4 and [label for label, r in readings.items() if r["claims held"] == most] == [look_ahead, short_cap]
    assert not readings[alive]["claims"]["6"]["held"] and not readings[alive]["claims"]["1"]["held"]
    assert [phrase for phrase in stated if phrase not in docs] == []
    assert final(look_ahead, study.SHAPING) == 500.0  # "balances every episode"

# One trial of each of several shipped readings, chosen to cover every open question's code path: the long cap
# (episodes cut to the step budget), another reward, the pessimistic θ₀, the fitted initialisation, another
# demonstrator, look-ahead advice and a wide σ; every arm, short and long demonstrations.
SHIPPED_RERUNS = [
    ("cap = 10000", "RL", None),
    ("reward = alive", study.SHAPING, 128),
    ("initial_q = pessimistic", study.HAT, 128),
    ("initialise_as = fitted", study.SHAPING, 8),
    ("demonstrator = hand-coded, 5% random", study.LFD, 2048),
    ("acting = Q + Φ", study.SHAPING, 2048),
    ("sigma = 0.5", study.SHAPING, 2),
]


@pytest.mark.parametrize("label, arm, length", SHIPPED_RERUNS)
def test_the_shipped_sweep_is_what_the_code_computes(label, arm, length):
    """The first trial of a shipped reading's point, rerun at its scale and seed without the cache, equals it exactly.

    (Trial 0's seed and demonstration do not depend on the number of trials, so this holds at any shipped scale.)
    """
    from rlfd_teach.reproduce.shipped import load

    shipped = load("cartpole-sensitivity")
    scale = Scale(**shipped["meta"]["scale"])
    reading = next(reading for reading in study.single_readings() if reading.label == label)
    demonstrations = None if length is None else study.sensitivity_demonstrations(reading.demonstrator, length, scale)
    rerun = run_trials(CARTPOLE, reading.methods()[arm], n_trials=1, n_episodes=reading.n_episodes(scale),
                       seed=scale.seed, demonstrations=demonstrations, cache=False, progress=False,
                       **reading.overrides)
    point = () if length is None else (study.LENGTHS.index(length),)
    for kind, values in (("average", rerun.curves.mean(axis=1)), ("final", rerun.final)):
        expected = shipped[f"{label}/{arm}/{kind}"][point][:1]
        np.testing.assert_array_equal(values.astype(expected.dtype), expected, err_msg=f"{label} {arm} {kind}")


def test_the_heat_map_says_held_or_not_without_colour():
    """Each cell starts with ✓ (held) or ✗, and the two colours are not a red-green pair."""
    import matplotlib.pyplot as plt
    from matplotlib.colors import to_rgb

    readings = [{"label": "a", "claims": {str(n): {"held": n % 2 == 0, "effect": 0.1 * n, "ci95": [0.0, 0.2 * n],
                                                   "p": 0.01, "p_holm": 0.04}
                                          for n in study.CLAIM_NUMBERS}},
                {"label": "b", "claims": {str(n): {"held": n == 1, "effect": float("nan"), "ci95": None, "p": None,
                                                   "p_holm": None}
                                          for n in study.CLAIM_NUMBERS}}]
    figure = study.claims_heat_map(readings)
    texts = [text.get_text() for text in figure.axes[0].texts]
    plt.close(figure)
    expected = [("✓" if claim["held"] else "✗") for reading in readings for claim in reading["claims"].values()]
    assert [text[0] for text in texts] == expected
    assert texts[len(study.CLAIM_NUMBERS)] == "✓ –"  # reading b, claim 1: held, no effect size
    assert texts[0] == "✗ +10.0%\n[+0.0%, +20.0%]\nHolm p=0.04"  # effect, its interval, the adjusted p
    not_held, held = (to_rgb(colour) for colour in study.HELD_COLOURS.colors)
    assert held[2] > held[0] and not_held[0] > not_held[2]  # blue against orange, never red against green
