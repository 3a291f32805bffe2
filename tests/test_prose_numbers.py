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

from rlfd_teach.notebook_prose import PLACEHOLDER

sys.path.insert(0, str(Path(__file__).resolve().parent))
import prose_numbers  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
FOLDERS = ("notebooks", "solutions", "exercises")

#: notebook (its name, without the folder: an exercise shares its solution's list) -> {number: why it is typed}
REVIEWED: dict[str, dict[str, str]] = {
    "00_welcome": {
        **{section: "the outline table's column of the paper's sections" for section in
           ("2.1", "2.2", "2.3", "3", "4", "5", "5.1", "5.2", "6", "7")},
        "4096": "Figure 2's longest demonstration (the paper's setting), in the outline table",
        "10": "a setting: the notebooks' live runs use 10 or 20 trials",
        "20": "a setting: the notebooks' live runs use 10 or 20 trials",
    },
    "01_mdps_and_q_learning": {
        "3": "a definition: the frozen lake's moves go each way with probability 1/3",
        "100": "a setting: the single run learns for 100 episodes",
        "1000": "a setting: the episode cap, max_steps = 1000",
        "20": "a setting: the learning curves use 20 trials; the window of the last 20 episodes",
        "0.01": "a setting: the three exploration rates the next cell runs (0.01, 0.1, 0.3)",
        "0.1": "a setting: the three exploration rates the next cell runs (0.01, 0.1, 0.3)",
        "0.3": "a setting: the three exploration rates the next cell runs (0.01, 0.1, 0.3)",
    },
    "02_tile_coding_and_q_lambda": {
        "16": "the paper's 16 tilings (section 5.1), in the objectives' table",
        "12": "Cart Pole's definition: the pole falls at |θ| > 12°",
        "2.4": "Cart Pole's definition: the cart leaves the track at |x| > 2.4",
        "3": "the asymmetric displacements 1, 3, 5, 7 (Sutton & Barto's definition)",
        "5": "the asymmetric displacements 1, 3, 5, 7 (Sutton & Barto's definition)",
        "7": "the asymmetric displacements 1, 3, 5, 7 (Sutton & Barto's definition)",
        "4": "a setting: the illustration's 4 tilings of 4 x 4 tiles",
        "0.1": "a definition: a tile's width, 1/10 of the normalised range",
        "10": "a setting: the corridor has 10 cells; the final policy is measured over 10 greedy episodes",
        "−1": "Cart Pole's definition: the reward −1 of a failure, which the traces carry back",
    },
    "03_reward_shaping": {
        "13": "the room's shortest path from S to G, a property of the domain (notebook 01 computes it)",
        "100": "a setting: the theorem is checked on 100 random potentials",
        "−20": "a setting: the misleading potential's value on the goal",
        "20": "a setting: the comparison uses 20 trials",
        "150": "a setting: the comparison learns for 150 episodes",
        "−1": "a definition: the potential −d/13 runs from −1 at S to 0 at the goal",
    },
    "04_demonstrations_and_the_gaussian_potential": {
        "0.21": "Cart Pole's definition: the tiling bounds allow θ up to ±0.21 rad (12°)",
        "12": "Cart Pole's definition: the tiling bounds allow θ up to ±0.21 rad (12°)",
        "0.2": "the paper's σ for Cart Pole (section 5.1)",
        "0.04": "a definition: σ² = 0.2², the standard-deviation reading of the paper's σ",
        "0.0005": "a setting: the tiny σ the landscapes use",
        "2": "a definition: g = 1/2, where a sample's similarity halves",
        "1000": "a setting: the 1000 fresh teacher states",
        "4096": "a setting: the 4096-step demonstration of the timing; Figure 2's longest demonstration",
        "10": "a setting: the 10 000 random states of the timing",
        "000": "a setting: the 10 000 random states of the timing",
        "0.02": "a setting: the slider's values 0.02 and 0.05",
        "0.05": "a setting: the slider's values 0.02 and 0.05",
    },
    "06_c45_decision_trees": {
        "3": "a task's number in the exercise's list (3. gain_ratio)",
        # Quinlan's worked example (C4.5: Programs for Machine Learning, 1993): the golf data and its numbers, which
        # the cells below each sentence compute and assert equal to the book's
        **{value: "Quinlan's golf data (14 days, 9 Play and 5 Don't Play; the sunny days' humidity 70, 70 | 85, 90, "
                  "95; the cut's midpoint 77.5 and the reported value 75 of day 9), the book's own numbers"
           for value in ("14", "9", "5", "70", "85", "90", "95", "77.5", "75")},
        **{value: "Quinlan's gains, split informations and gain ratios of the golf data (0.940, 0.247, 1.577, 0.156), "
                  "the book's numbers, which the cell computes and asserts"
           for value in ("0.940", "0.247", "1.577", "0.156", "4")},
        **{value: "Quinlan's pruning example (section 4.2: leaves of 6, 9 and 1 cases against one leaf of 16, the "
                  "book's 2.512 errors; J48's 0.155 and 2.476, which the cell computes and asserts)"
           for value in ("6", "16", "2.512", "0.155", "2.476")},
        "8": "C4.5's release 8",
        "2": "C4.5's parameter: at least 2 cases per branch (min_instances)",
        "10": "C4.5 release 8's parameter: 10% of the cases per class, between 2 and 25",
        "25": "C4.5 release 8's parameter (between 2 and 25); J48's default confidence factor 25%",
        "0.1": "J48's parameter: a leaf may predict 0.1 more errors than the subtree it replaces",
        "2048": "a setting: the recorded demonstration of section 6 has 2048 steps",
        "500": "Cart Pole's cap (500 steps at most)",
        "1024": "a setting: section 7's demonstrations of 1024 steps",
        "4096": "Figure 2's longest demonstration (the paper's setting)",
    },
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
        "100": "the paper's 100 trials per curve (section 5)",
        "0.5": "a definition: the normalised value of θ̇ = 0",
        "2000": "a setting: the 2000 fresh teacher states of section 1's cell",
        "0.01": "a setting: the values of B that section 3's cell runs (0.01 and 2)",
        "2": "a setting: the values of B that section 3's cell runs (0.01 and 2)",
        "4096": "Figure 2's longest demonstration (the paper's setting), named in the link to notebook 08",
    },
    "08_how_much_demonstration": {
        "4096": "Figure 2's longest demonstration (the paper's setting, quoted in section 5.1)",
        "2000": "a setting: the 2000 fresh teacher states of section 1",
        "4": "a setting: the 4-step demonstration the question asks about",
        "100": "a setting: the live run's 100 episodes; the dashboard's 100 episodes",
        "20": "a setting: LfD's policy is measured over 20 episodes",
        "13": "the paper's 13 lengths of Figure 2",
        "5,300": "the size of the shipped run: 13 lengths x 4 learners x 100 trials, plus RL",
        "1": "the criterion's margin, 1% of the cap (5 steps)",
        "5": "the criterion's margin, 1% of the cap (5 steps)",
        "90": "the criterion's 'learning quickly' level, 90% of the best average",
        "10": "the criterion for 'much', 10% (rlfd_teach.reproduce.claims.MUCH)",
        "2": "the claim's 2-step demonstration ('two demonstrated samples suffice')",
    },
    "09_mario": {
        "12": "the paper's 12 actions, the table's columns (7072 x 12)",
        "16": "a definition: four booleans make 16 combinations",
        "441": "a definition: the position index 441 for 'no enemy'",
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
    },
    "10_beyond_the_paper": {
        "0": "a setting: the hand-coded controller with 0%, 5% and 30% random moves",
        "5": "a setting: the hand-coded controller with 0%, 5% (the paper's footnote 3) and 30% random moves",
        "20": "a setting: a recording with fewer than 20 steps is skipped",
        "0.5": "a setting: the random-move probabilities p from 0 to 0.5",
        "4096": "a setting: the 4096-step demonstration of the timing",
        "20,000": "a setting: the 20,000 query states of the timing",
        "8": "MiniMario's definition: up to 8 points per tick",
        "10": "a setting: the 10 single-run demonstrations; the scales k = 1, 10, 30 and 100",
        "30": "a setting: the scales k = 1, 10, 30 and 100",
        "100": "a setting: the scales k = 1, 10, 30 and 100",
        "0.1": "a setting: the σ values 0.02, 0.1, 0.5 and 2 of section 4",
        "2": "a setting: the σ values of section 4; the sweep's lengths 2, 8, 128 and 2048",
        "2.0": "a setting: the ensemble's σ = 0.02, 0.5 and 2.0",
        "128": "a setting: the sweep's lengths 2, 8, 128 and 2048",
        "2048": "a setting: the sweep's lengths 2, 8, 128 and 2048",
    },
}

NOTEBOOKS = sorted(path.relative_to(ROOT) for folder in FOLDERS for path in (ROOT / folder).glob("*.ipynb"))


def _literal_text(cell) -> str:
    """What of a markdown cell was typed: its template with the placeholders blanked, or its text."""
    prose = cell.metadata.get("prose")
    return PLACEHOLDER.sub(" ", prose["template"]) if prose else cell.source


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
    ("JAIR 19, 2003, [doi:10.1613/jair.1190](https://doi.org/10.1613/jair.1190); pp. 3352–3358.", []),
    ("The paper's 100 trials of 1000 episodes, 128-step demonstrations with 5% random moves.", []),
    ("RL averages 464 steps, 93% of the cap; 100 episodes.", ["464", "93", "100"]),
])
def test_the_rules_tell_a_typed_result_from_a_reference(text, numbers):
    assert [value for value, _ in prose_numbers.typed_numbers(text)] == numbers
