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
