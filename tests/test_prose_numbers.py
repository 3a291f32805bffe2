"""No computed number is typed in the prose (issue 23, point 1).

Every markdown cell of ``notebooks/``, ``solutions/`` and ``exercises/`` is scanned (answers inside
``<details>`` included).  A number passes when it was rendered from a placeholder (the literal text of the
cell's template, kept in its ``prose`` metadata, is what is scanned), when a structural rule of
:mod:`prose_numbers` says what kind of number it is (a section's number, a citation's year, the paper
quoted, a parameter's definition, ...), or when it is on the short reviewed list below with its reason.
Any other number is a computed result typed by hand: render it (``{{ name:.0f }}``) from the cell that
computes it.
"""

import sys
from pathlib import Path

import nbformat
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
import prose_numbers  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
FOLDERS = ("notebooks", "solutions", "exercises")

#: notebook (its name, without the folder: an exercise shares its solution's list) -> {number: why it is typed}
REVIEWED: dict[str, dict[str, str]] = {
    "05_rlfd_shaping_on_cartpole": {
        "450": "a parameter of section 0's made-up example (the baseline's mean), which the next cell draws",
        "1": "a parameter of section 0's made-up example (a method 1% better)",
        "12": "a parameter of section 0's made-up example (a method 12% better)",
        "80": "a parameter of section 0's made-up example (a method 80 steps worse)",
        "50": "a setting: the windows of the first and the last 50 episodes that section 3's cell compares",
        "51": "a setting: the window of episodes 51-100 that section 4's cell compares",
        "200": "a setting: the window of the last 200 episodes that section 4's cell compares",
        "1000": "a setting: the 1000 fresh teacher states of section 5's cell",
        "10": "a setting: each final policy is measured over 10 episodes; the recorder's fewest steps (10)",
        "5": "the smallest difference that matters, 1% of the step cap (5 steps), stated in section 0",
        "100": "section 0's made-up 100 \"trials\"; the window of episodes 51-100 that section 4's cell compares",
    },
    "07_hat": {
        "0.5": "a definition: the normalised value of θ̇ = 0",
        "2000": "a setting: the 2000 fresh teacher states of section 1's cell",
        "0.01": "a setting: the values of B that section 3's cell runs (0.01 and 2)",
        "2": "a setting: the values of B that section 3's cell runs (0.01 and 2)",
        "4096": "Figure 2's longest demonstration (the paper's setting), named in the link to notebook 08",
    },
    "09_mario": {
        "962": "the paper's points of its suboptimal RL demonstrator (section 5.2), in the column 'paper's points'",
        "1250.4": "the paper's points of its hand-coded demonstrator (section 5.2)",
        "1923.6": "the paper's points of its human demonstrator (section 5.2)",
        "2619.4": "the paper's points of its near-optimal RL demonstrator (section 5.2)",
        "80": "MiniMario's level size (80 x 15 tiles), a definition of the domain",
        "15": "MiniMario's level size (80 x 15 tiles), a definition of the domain",
        "21": "the paper's 21x21 enemy window, a definition of the abstraction",
        "8": "a definition: MiniMario's most points per tick for running right; the simulated human reacts every 4 "
             "to 8 ticks; the human player's 2, 4 or 8 ticks per press",
        "4": "a definition: the simulated human's reaction time (4 to 8 ticks) and the player's 2, 4 or 8 ticks",
        "2": "a definition: the human player's 2, 4 or 8 ticks per press",
        "20,000": "a setting: the near-optimal demonstrator's training episodes",
        "20": "a setting: the fewest recorded ticks the player's cell learns from",
        "100": "a setting: the suboptimal RL demonstrator is the learner stopped after 100 episodes",
        "10": "the course's criterion for 'much' (10% of RL's mean, fixed in advance); 10 single-run demonstrations",
        "7072": "the size of the paper's abstraction, 2^4 x (21 x 21 + 1), derived in the notebook's section 2",
        "10⁻⁵": "a bound that the cell above the sentence asserts for every p-value it states",
    },
}

#: notebooks whose prose has not been converted yet: the test asserts they still hold typed numbers, so that
#: one converted leaves this list (the lead's issue 23 tracks the rest)
PENDING = {
    "notebooks/00_welcome", "notebooks/01_mdps_and_q_learning", "notebooks/02_tile_coding_and_q_lambda",
    "notebooks/03_reward_shaping", "notebooks/04_demonstrations_and_the_gaussian_potential",
    "notebooks/06_c45_decision_trees",
    "notebooks/08_how_much_demonstration", "notebooks/10_beyond_the_paper",
    *(f"{folder}/{name}" for folder in ("solutions", "exercises") for name in (
        "01_mdps_and_q_learning", "02_tile_coding_and_q_lambda", "03_reward_shaping", "04_demo_potential",
        "05_rlfd_shaping", "06_c45_decision_trees", "07_hat", "08_how_much_demonstration", "09_mario")),
}

NOTEBOOKS = sorted(path.relative_to(ROOT) for folder in FOLDERS for path in (ROOT / folder).glob("*.ipynb"))


def _literal_text(cell) -> str:
    """What of a markdown cell was typed: its template with the placeholders blanked, or its text."""
    prose = cell.metadata.get("prose")
    return prose_numbers.load_sync().PLACEHOLDER.sub(" ", prose["template"]) if prose else cell.source


def typed_numbers(path: Path) -> list[str]:
    """Every typed number of the notebook's markdown that neither a rule nor the reviewed list allows."""
    notebook = nbformat.read(ROOT / path, as_version=4)
    solution = None
    if path.parts[0] == "exercises":  # an exercise shows its solution's rendered text; the template is there
        solution = nbformat.read(ROOT / "solutions" / path.name, as_version=4)
        assert len(solution.cells) == len(notebook.cells), f"{path} is not released from its solution"
    reviewed = REVIEWED.get(path.stem, {})
    found = []
    for number, cell in enumerate(notebook.cells, start=1):
        if cell.cell_type != "markdown":
            continue
        source = cell
        if solution is not None and solution.cells[number - 1].source == cell.source:
            source = solution.cells[number - 1]
        found += [f"cell {number}: {value} in {line!r}"
                  for value, line in prose_numbers.typed_numbers(_literal_text(source)) if value not in reviewed]
    return found


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda path: path.with_suffix("").as_posix())
def test_no_computed_number_is_typed_in_the_prose(path):
    found = typed_numbers(path)
    if path.with_suffix("").as_posix() in PENDING:
        assert found, f"{path} has no typed number left: take it off PENDING"
        return
    assert not found, (f"{path}: numbers typed in the prose; render each from the code ({{{{ name }}}} in the "
                       "source's markdown), or, for a literal, add it with its reason to REVIEWED:\n"
                       + "\n".join(found))


def test_every_reviewed_literal_is_still_in_its_notebook():
    """A reviewed literal that the notebook no longer types leaves the list (it stays short and true)."""
    for name, literals in REVIEWED.items():
        paths = [path for path in NOTEBOOKS if path.stem == name]
        assert paths, f"REVIEWED names {name}, which is no notebook"
        text = "\n".join(_literal_text(cell) for path in paths
                         for cell in nbformat.read(ROOT / path, as_version=4).cells if cell.cell_type == "markdown")
        typed = {value for value, _ in prose_numbers.typed_numbers(text)}
        assert set(literals) <= typed, f"{name}: reviewed but no longer typed: {sorted(set(literals) - typed)}"


@pytest.mark.parametrize("text, numbers", [
    ("HAT scores 363 points in episode 7; 0 and 1 are bounds.", ["363", "7"]),
    ("See section 5.2, Figures 3 and 4, equation (2) and notebook [04](04_x.ipynb).", []),
    ('"Mario can take 12 distinct composite actions" [Karakovskiy and Togelius, 2012]', []),
    ("With σ = 0.5, $e^{-1} \\approx 0.37$; C4.5 and Q2 are names; `run_trials(n=30)` is code.", []),
    ("The p-value is `0.003`, the gain 9%.", ["0.003", "9"]),
    ("## 3 · Figure 3\n\n1. the first item (1) part one; about 45 minutes.", []),
])
def test_the_rules_tell_a_typed_result_from_a_reference(text, numbers):
    assert [value for value, _ in prose_numbers.typed_numbers(text)] == numbers
