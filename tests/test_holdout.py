"""The confirmatory hold-out: it reruns what the study's fixed rule selected, on seeds the study never used."""

import dataclasses

import pytest
from test_sensitivity import fake_claims

from rlfd_teach.reproduce import holdout
from rlfd_teach.reproduce import sensitivity as study
from rlfd_teach.reproduce.shipped import load
from rlfd_teach.reproduce.summaries import Scale

DEFAULT = study.DEFAULT


def test_the_holdout_reruns_the_default_and_what_the_fixed_rule_selects_from_stage_one(monkeypatch):
    sigma, acting, greedy = (dataclasses.replace(DEFAULT, **change) for change in (
        {"sigma": 0.5}, {"acting": "Q + Φ"}, {"next_action": "greedy"}))
    stage2 = dataclasses.replace(DEFAULT, sigma=0.5, next_action="greedy")
    base = [False, True, False, True, True, False]
    verdicts = {DEFAULT: fake_claims(base, gain=-0.1),
                sigma: fake_claims([False, True, True, True, True, False], gain=-0.2),  # one more claim holds
                acting: fake_claims(base, gain=0.05),  # a larger gain on claim 1
                greedy: fake_claims(base, gain=-0.1),  # neither
                stage2: fake_claims([True] * 6, gain=9.0)}  # a stage-2 reading of the study selects nothing
    judged = []
    monkeypatch.setattr(holdout, "shipped_results", lambda data: dict.fromkeys(verdicts))
    monkeypatch.setattr(holdout, "judge", lambda reading, results: judged.append(reading) or verdicts[reading])
    monkeypatch.setattr(holdout, "decide_readings", lambda v: v)
    readings = holdout.holdout_readings({})
    assert readings == [DEFAULT, sigma, acting, dataclasses.replace(DEFAULT, sigma=0.5, acting="Q + Φ")]
    assert stage2 not in judged  # the choice is made on stage 1 alone, as the study makes it


def test_the_holdout_seed_is_fresh_and_the_studys_seed_is_refused():
    assert holdout.holdout_scale(Scale(), exploratory_seed=2015).seed == 2015 + holdout.HOLDOUT_SEED_OFFSET
    with pytest.raises(ValueError, match="seed=2014.*reuse the exploratory study's seed 2015"):
        holdout.holdout_scale(Scale(seed=2014), exploratory_seed=2015)


def test_readings_that_change_the_task_are_flagged():
    assert study.task_change(DEFAULT) is None
    assert study.task_change(dataclasses.replace(DEFAULT, acting="Q + Φ", initial_q="pessimistic")) is None
    assert "50 episodes" in study.task_change(dataclasses.replace(DEFAULT, cap=10_000))
    assert "failing early" in study.task_change(dataclasses.replace(DEFAULT, reward="cost"))
    both = study.task_change(dataclasses.replace(DEFAULT, reward="cost", cap=200))
    assert "failing early" in both and "200-step cap" in both


def _summary(label: str, changes: dict, held: list[bool], gain: float = 0.0) -> dict:
    claims = {str(n): {"held": h, "effect": gain, "ci95": [gain - 0.1, gain + 0.1], "p": 0.01, "p_holm": 0.02}
              for n, h in zip(study.CLAIM_NUMBERS, held)}
    return {"label": label, "changes": changes, "claims held": sum(held), "claims": claims}


def test_a_selection_is_confirmed_only_where_the_holdout_beats_its_own_default():
    study_rows = [_summary("default", {}, [True] + [False] * 5),
                  _summary("cap = 200", {"cap": 200}, [True] * 3 + [False] * 3),
                  _summary("acting = Q + Φ", {"acting": "Q + Φ"}, [True] * 2 + [False] * 4)]
    held_out = [_summary("default", {}, [True, True] + [False] * 4),
                _summary("cap = 200", {"cap": 200}, [True] * 3 + [False] * 3, gain=0.2),
                _summary("acting = Q + Φ", {"acting": "Q + Φ"}, [True] * 2 + [False] * 4)]
    rows = {row["label"]: row for row in holdout.confirmation(study_rows, held_out)}
    assert rows["default"]["confirmed"] is None
    assert rows["cap = 200"]["confirmed"] is True and "200-step cap" in rows["cap = 200"]["task change"]
    assert rows["acting = Q + Φ"]["confirmed"] is False  # as many claims as the hold-out's default: not confirmed
    assert rows["cap = 200"]["held (study)"] == ["1", "2", "3"]
    assert rows["cap = 200"]["claim 1 (hold-out)"]["effect"] == 0.2


def test_the_selection_from_the_shipped_study_is_its_promising_singles_and_their_combinations():
    readings = holdout.holdout_readings(load(holdout.EXPLORATORY))
    singles = [reading for reading in readings if len(reading.changes()) == 1]
    assert readings[0] == DEFAULT and 1 <= len(singles) <= study.MAX_PROMISING
    for reading in readings[1 + len(singles):]:  # every combination is made of selected single changes only
        assert len(reading.changes()) >= 2
        assert all(dataclasses.replace(DEFAULT, **{name: value}) in singles
                   for name, value in reading.changes().items())


# --- the shipped hold-out ----------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def shipped_holdout():
    return load("cartpole-holdout")


def test_the_shipped_holdout_reran_exactly_the_selection_on_a_fresh_seed(shipped_holdout):
    meta, study_data = shipped_holdout["meta"], load(holdout.EXPLORATORY)
    assert meta["figure"] == "cartpole-holdout"
    assert meta["exploratory seed"] == study_data["meta"]["scale"]["seed"]
    assert meta["scale"]["seed"] == meta["exploratory seed"] + holdout.HOLDOUT_SEED_OFFSET
    assert {k: v for k, v in meta["scale"].items() if k not in ("seed", "n_jobs")} == \
        {k: v for k, v in study_data["meta"]["scale"].items() if k not in ("seed", "n_jobs")}  # the study's size
    assert [r["label"] for r in meta["readings"]] == [r.label for r in holdout.holdout_readings(study_data)]


def test_the_shipped_holdouts_verdicts_and_confirmation_are_what_its_arrays_give(shipped_holdout):
    import json

    meta = shipped_holdout["meta"]
    # the verdicts were computed from the run's float64 numbers, the digest keeps float32: verdicts exact, numbers close
    again = json.loads(json.dumps(study.readings_summary(study.reanalyse(shipped_holdout))))
    assert [(r["label"], r["claims held"], {n: c["held"] for n, c in r["claims"].items()}) for r in again] == \
        [(r["label"], r["claims held"], {n: c["held"] for n, c in r["claims"].items()}) for r in meta["readings"]]
    for mine, theirs in zip(again, meta["readings"]):
        for number, claim in mine["claims"].items():
            for key, value in claim.items():
                expected = theirs["claims"][number][key]
                assert value == (expected if value is None or isinstance(value, bool)
                                 else pytest.approx(expected, rel=1e-5, abs=1e-9)), (mine["label"], number, key)
    study_meta = load(holdout.EXPLORATORY)["meta"]
    assert json.loads(json.dumps(holdout.confirmation(study_meta["readings"], meta["readings"]))) == \
        meta["confirmation"]
    n_trials = meta["scale"]["n_trials"]
    for reading in meta["readings"]:
        for arm in (study.SHAPING, study.HAT, study.LFD):
            assert shipped_holdout[f"{reading['label']}/{arm}/final"].shape == (len(study.LENGTHS), n_trials)


def test_the_docs_hold_out_table_is_the_shipped_ones(shipped_holdout):
    from pathlib import Path

    docs = (Path(__file__).resolve().parents[1] / "docs" / "reproduction.md").read_text(encoding="utf-8")
    assert holdout.docs_block(shipped_holdout["meta"]) in docs, "run `python tools/sensitivity_docs.py`"


@pytest.mark.parametrize("label, arm, length", [("default", "RL", None), ("initial_q = pessimistic", study.SHAPING, 8)])
def test_the_shipped_holdout_is_what_the_code_computes(shipped_holdout, label, arm, length):
    """Trial 0 of a shipped point, rerun without the cache at the hold-out's seed, with its fresh demonstrations."""
    from rlfd_teach.domains.cartpole import CARTPOLE
    from rlfd_teach.experiments import run_trials

    scale = Scale(**shipped_holdout["meta"]["scale"])
    reading = next(r for r in holdout.holdout_readings(load(holdout.EXPLORATORY)) if r.label == label)
    demonstrations = None if length is None else study.sensitivity_demonstrations(reading.demonstrator, length, scale)
    rerun = run_trials(CARTPOLE, reading.methods()[arm], n_trials=1, n_episodes=reading.n_episodes(scale),
                       seed=scale.seed, demonstrations=demonstrations, cache=False, progress=False, **reading.overrides)
    point = () if length is None else (study.LENGTHS.index(length),)
    for kind, values in (("average", rerun.curves.mean(axis=1)), ("final", rerun.final)):
        expected = shipped_holdout[f"{label}/{arm}/{kind}"][point][:1]
        assert values.astype(expected.dtype).tolist() == expected.tolist(), (label, arm, kind)


def test_the_docs_prose_states_the_shipped_holdouts_answer(shipped_holdout):
    from pathlib import Path

    docs = " ".join((Path(__file__).resolve().parents[1] / "docs" / "reproduction.md").read_text(
        encoding="utf-8").split())
    rows = {row["label"]: row for row in shipped_holdout["meta"]["confirmation"]}
    readings = {r["label"]: r for r in shipped_holdout["meta"]["readings"]}
    default = rows["default"]["held (hold-out)"]
    confirmed = [label for label, row in rows.items() if row["confirmed"]]
    best = max(readings, key=lambda label: readings[label]["claims held"])
    gain = rows["initial_q = pessimistic"]["claim 1 (hold-out)"]
    held_by = {n: [label for label, r in readings.items() if r["claims"][n]["held"]] for n in ("2", "6")}
    stated = [
        f"The hold-out's default holds {len(default)} of the six claims (claim {', '.join(default)})",
        f"Of the {len(rows) - 1} selected readings, {len(confirmed)} make more claims hold than that",
        f"(cap = 200 and cap = 10000 hold {readings['cap = 200']['claims held']} each)",
        f"holds {readings[best]['claims held']} of 6 (claims {', '.join(rows[best]['held (hold-out)'])})",
        f"(+{gain['effect']:.0%} [+{gain['ci95'][0]:.0%}, +{gain['ci95'][1]:.0%}] per demonstration, against "
        f"+{rows['initial_q = pessimistic']['claim 1 (study)']['effect']:.0%} in the study)",
    ]
    assert [phrase for phrase in stated if phrase not in docs] == []
    # the words: every combination with acting = Q + Φ or a pessimistic θ₀ is confirmed but one; the caps alone are
    # not; the best reading is the study's; nothing holds all six; claim 6 never; claim 2 only with the long cap and
    # look-ahead
    combinations = [label for label in rows if ";" in label]
    assert [label for label in combinations if label not in confirmed] == ["cap = 10000; initial_q = pessimistic"]
    assert {"acting = Q + Φ", "initial_q = pessimistic"} <= set(confirmed)
    assert not rows["cap = 200"]["confirmed"] and not rows["cap = 10000"]["confirmed"]
    assert readings["cap = 200"]["claims held"] == readings["cap = 10000"]["claims held"]
    assert best == "acting = Q + Φ; initial_q = pessimistic" == max(
        load(holdout.EXPLORATORY)["meta"]["readings"], key=lambda r: r["claims held"])["label"]
    assert not shipped_holdout["meta"]["smallest readings where all claims hold"] and not held_by["6"]
    assert held_by["2"] and all("cap = 10000" in label and "acting = Q + Φ" in label for label in held_by["2"])
