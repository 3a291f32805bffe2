"""No computed number is typed in the prose (issue 23, point 1).

Every markdown cell of ``notebooks/``, ``solutions/`` and ``exercises/`` is scanned (answers inside
``<details>`` included).  A number passes when it was rendered from a placeholder (the literal text of the
cell's template, kept in its ``prose`` metadata, is what is scanned), when a structural rule of
:mod:`prose_numbers` says what kind of number it is (a section's number, a citation's year, a parameter's
definition, ...), or when the short reviewed lists below allow it: ``REVIEWED``, each literal a reason and the
phrases of one notebook it stands in, and ``PAPER_QUOTES``, each quotation of the paper checked once against
the paper and frozen with its numbers and section.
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

def literal(reason: str, *contexts: str) -> prose_numbers.Literal:
    return prose_numbers.Literal(reason, contexts)


#: notebook ("notebooks/NAME" for a lecture, "solutions/NAME" for a solution and the exercise released from it) ->
#: its reviewed literals: each a reason and the phrases of that notebook whose numbers it allows (regexes, a space
#: matching any white space), so that a number approved in one phrase of one notebook approves nothing else
REVIEWED: dict[str, list[prose_numbers.Literal]] = {
    "notebooks/00_welcome": [
        literal("the outline table's column of the paper's sections", r"\| (?:\d(?:\.\d)?, )*\d(?:\.\d)? \|"),
        literal("Figure 2's range of demonstration lengths (the paper's setting), in the outline table",
                r"Figure 2: 1 to 4096 demonstrated steps"),
        literal("a setting: the notebooks' live runs use 10 or 20 trials", r"experiments \(10 or 20 trials"),
    ],
    "notebooks/01_mdps_and_q_learning": [
        literal("a definition: the frozen lake's moves go each way with probability 1/3", r"probability 1/3"),
        literal("a setting: the single run learns for 100 episodes, with the episode cap max_steps = 1000",
                r"run of 100 episodes", r"the 1000-step cap", r"cap of 1000 steps", r"After 100 episodes"),
        literal("a setting: the learning curves use 20 trials and the window of the last 20 episodes",
                r"Here are 20 trials", r"the last 20 episodes", r"the 20 trials agree"),
        literal("a setting: the three exploration rates the next cell runs", r"episode: 0\.01, 0\.1 or 0\.3\?"),
    ],
    "notebooks/02_tile_coding_and_q_lambda": [
        literal("the paper's 16 tilings (section 5.1), in the objectives' table", r"= 0\.25/16; run"),
        literal("Cart Pole's definition: the pole falls at |θ| > 12°, the cart leaves the track at |x| > 2.4",
                r"\(\|θ\| > 12°\) or the cart leaves the track \(\|x\| > 2\.4\)"),
        literal("the asymmetric displacements 1, 3, 5, 7 (Sutton & Barto's definition) and the illustration's "
                "setting, 4 tilings of 4 x 4 tiles",
                r"\(displacements 1, 3, 5, 7, \.\.\.\)\. Here are 4 tilings of 4 × 4"),
        literal("a definition: a tile's width, 1/10 of the normalised range", r"one tile width \(0\.1\)"),
        literal("a setting: the corridor has 10 cells; the final policy is measured over 10 greedy episodes",
                r"the 10-cell corridor", r"\(10 greedy episodes"),
        literal("Cart Pole's definition: the reward −1 of a failure, which the traces carry back", r"^−1 back"),
    ],
    "notebooks/03_reward_shaping": [
        literal("a setting: the theorem is checked on 100 random potentials", r"on 100 random", r"are 100 random"),
        literal("a setting: the misleading potential's value on the goal", r"a potential of −20 on the goal"),
        literal("a setting: the comparison uses 20 trials of 150 episodes", r"\$Q_0 = 0\$, 20 trials\)",
                r"[Aa]fter 150 episodes"),
        literal("a definition: the potential −d/13 runs from −1 at S to 0 at the goal", r"\(from −1 at `S`"),
    ],
    "notebooks/04_demonstrations_and_the_gaussian_potential": [
        literal("Cart Pole's definition: the tiling bounds allow θ up to ±0.21 rad (12°)", r"±0\.21 rad \(12°\)"),
        literal("the paper's σ for Cart Pole (section 5.1), its standard-deviation reading σ² = 0.04, and the "
                "landscapes' tiny σ, settings of the cells", r"the paper's 0\.2, the",
                r"standard-deviation reading 0\.04", r"a tiny 0\.0005", r"even 0\.0005\)"),
        literal("a definition: g = 1/2, where a sample's similarity halves", r"g = 1/2 at", r"above 1/2, but"),
        literal("a setting: the 1000 fresh teacher states", r"in 1000 \*new\*"),
        literal("a setting of the timing: a 4096-step demonstration (Figure 2's longest) and 10 000 random states",
                r"a 4096-step demonstration and 10 000 random states"),
        literal("Figure 2's longest demonstration (the paper's setting)", r"demonstrations up to 4096 steps",
                r"from 1 to 4096 steps"),
        literal("a setting: the slider's values 0.02 and 0.05", r"slider offers 0\.02 and 0\.05"),
    ],
    "notebooks/05_rlfd_shaping_on_cartpole": [
        literal("the smallest difference that matters, 1% of the step cap (5 steps), stated in section 0",
                r"matters, 1% of the step cap \(5 steps\)", r"a difference of 1% is"),
        literal("section 0's made-up example: 100 \"trials\" of a baseline about 450 steps, a method 1% better, 12% "
                "better, 80 steps worse (the parameters the next cell draws)",
                r'100 "trials" of a baseline averaging about 450 steps',
                r"a method 1% better, 12% better, and 80 steps",
                r'A 1% gain is significant but not "much"; a 12% gain', r"a method 80 steps worse"),
        literal("the paper's 100 trials (10 demonstrations x 10 trials) counted as observations",
                r"Treated as 100 independent", r"counted as 100 observations", r"nowhere near 100\. Counted as 100"),
        literal("the significance level α = 0.05 written as a percentage", r"than the 5% a test",
                r'"significant at 5%"', r"as a 5% test should"),
        literal("a setting: each final policy is measured over 10 episodes", r"twice, over 10 episodes"),
        literal("a setting: the windows of the first and the last 50 episodes that section 3's cell compares",
                r"(?:first|last) 50 episodes"),
        literal("a setting: the windows of episodes 51-100 and of the last 200 that section 4's cell compares",
                r"episodes 51–100 to", r"in the last 200\)"),
        literal("a setting: the 1000 fresh teacher states of section 5's cell", r"in 1000 states of the teacher"),
        literal("the criterion for 'much', 10% (rlfd_teach.reproduce.claims.MUCH)", r"so a 10% gain"),
        literal("a setting: the recorder's fewest steps", r"at least 10 steps, it uses"),
        literal("a setting of the powered replication: the command's 30 demonstrations (the next cell loads that run "
                "and prints its number) and the 80% power it was sized for",
                r"Figure 1 with 30 distinct", r"for 80% power\)"),
    ],
    "notebooks/06_c45_decision_trees": [
        literal("C4.5's release 8", r"\(C4\.5 release 8\) builds", r"release 8 asks"),
        literal("Quinlan's golf data (C4.5, 1993): 14 days, 9 Play and 5 Don't Play, the sunny days' humidity "
                "70, 70 | 85, 90, 95, the cut's midpoint 77.5 and the reported 75 of day 9; the cells assert them",
                r"on 14 days,", r"On all 14 days", r"^9 days of Play and 5 of Don't Play",
                r"humidity 70, 70 \| 85, 90, 95", r"is 77\.5\.", r"That is 75 \(day 9,", r'"humidity ≤ 75"'),
        literal("Quinlan's gains, split informations and gain ratios of the golf data (0.940, 0.247, 1.577, 0.156), "
                "the book's numbers, which the cell computes and asserts",
                r"gain \(0\.940 bits", r"gain ratio \(0\.247", r"outlook's 0\.156\)",
                r"gains 0\.247 bits and its 5/4/5 partition costs 1\.577, so its gain ratio is 0\.156",
                r"everything, 0\.940 bits", r"^0\.247: still"),
        literal("C4.5's parameters: at least 2 cases per branch (min_instances); release 8's 10% of the cases per "
                "class, between 2 and 25", r"at least 2 cases", r"at least 2 here;",
                r"10% of the cases per class, between 2 and 25\)"),
        literal("J48's default confidence factor, CF = 25%", r"\$CF\$ \(25% by default\)"),
        literal("J48's parameter: a leaf may predict 0.1 more errors than the subtree it replaces", r"^0\.1 more\)"),
        literal("Quinlan's pruning example (section 4.2 of his book: leaves of 6, 9 and 1 cases against one leaf of "
                "16, the book's 2.512 errors; J48's 0.155 and 2.476, which the cell computes and asserts)",
                r"leaves of 6, 9 and 1 cases", r"one leaf of 16 cases", r"2\.512 errors;", r"^0\.155, 2\.476\."),
        literal("a setting: the recorded demonstration of section 6 has 2048 steps", r"recorded for 2048 steps"),
        literal("Cart Pole's cap (500 steps at most)", r"\(500 at most\)"),
        literal("a setting of the next cell: 5 demonstrations of 1024 steps, each tree run for 5 episodes",
                r"fitted on 5 demonstrations of 1024 steps", r"executed for 5 episodes"),
        literal("Figure 2's range of lengths (the paper's setting) and its 10 demonstrations x 10 trials (section 5), "
                "next to the course's settings (rendered)",
                r"from 1 to 4096 steps\. We do the same", r"\(the paper: 10 and 10\)"),
        literal("the lengths of the two samples the sentence compares (the settings of section 7's cell)",
                r"with 4096 samples, +with 1024\)"),
    ],
    "notebooks/07_hat": [
        literal("a definition: the normalised value of θ̇ = 0", r"\(0\.5 is"),
        literal("a setting: the 2000 fresh teacher states of section 1's cell", r"in 2000 states of new teacher"),
        literal("a setting: the values of B that section 3's cell runs", r"is 0\.01 or 2\?", r"from 0\.01 to 2\. In"),
        literal("Figure 2's range of demonstration lengths (the paper's setting), named in the link to notebook 08",
                r"^1 to 4096 steps, and the local"),
    ],
    "notebooks/08_how_much_demonstration": [
        literal("Figure 2's longest demonstration, 4096 steps (the paper's setting, section 5.1)",
                r"(?:[Aa]t|to|of|[Ww]ith|draws) 4096(?: steps|-step|\.)?", r"^4096-step demonstration"),
        literal("a setting: the 2000 fresh teacher states of section 1", r"median state of 2000 states"),
        literal("a setting: the 4-step demonstration the question asks about",
                r"demonstration of \*\*4\*\* steps", r"With 4 steps the local", r"from 4 demonstrated steps"),
        literal("a setting: the live run's 100 episodes; the dashboard's 100 episodes; LfD measured over 20 episodes",
                r"Five trials of 100 episodes", r"20 episodes measure it", r"and 100 episodes, so"),
        literal("the size of the shipped run: the paper's 13 lengths x 4 learners x 100 trials, plus RL",
                r"13 lengths × 4 learners", r"about 5,300 trials"),
        literal("the criterion's margin, 1% of the cap (5 steps)", r"at least 1% of the cap", r"^\(5 steps\),",
                r"by at least 5 steps", r"with a 5-step margin"),
        literal("the criterion's 'learning quickly' level, 90% of the best average", r"level, 90% of the best"),
        literal("the criterion for 'much', 10% (rlfd_teach.reproduce.claims.MUCH)", r'the 10% of "much"'),
        literal("the claim's 2-step demonstration ('two demonstrated samples suffice')", r"the 2-step trials",
                r"Try a 2-step"),
    ],
    "notebooks/09_mario": [
        literal("the size of the paper's abstraction, 2^4 x (21 x 21 + 1), derived in the notebook's section 2",
                r"index \(7072 states\)"),
        literal("MiniMario's level size (80 x 15 tiles), a definition of the domain", r"80 tiles long and 15 high"),
        literal("the paper's 21x21 enemy window (section 5.2), a definition of the abstraction", r"21×21 window"),
        literal("a definition: MiniMario's most points per tick for running right", r"up to 8 points per tick"),
        literal("the demonstrators' table: the suboptimal learner stopped after 100 episodes, the near-optimal one "
                "after up to 20,000, and the paper's points of each (section 5.2), in the column 'paper's points'",
                r"stopped after 100 episodes, 5% random moves \| 962 \|", r"\| 1250\.4 \|", r"\| 1923\.6 \|",
                r"up to 20,000 episodes", r"\| 2619\.4 \|"),
        literal("a definition: the simulated human reacts every 4 to 8 ticks", r"every 4 to 8 ticks"),
        literal("the paper's setting of Figure 3 (10 single-run demonstrations, each in 10 trials)",
                r"^10 single-run demonstrations"),
        literal("a definition: the human player's 2, 4 or 8 ticks per press", r"selector, 2, 4 or 8\) ticks"),
        literal("a setting: the fewest recorded ticks the player's cell learns from", r"fewer than 20 recorded ticks"),
    ],
    "notebooks/10_beyond_the_paper": [
        literal("a setting: the hand-coded controller with 0%, 5% (the paper's footnote 3) and 30% random moves",
                r"with 0%, 5% \(the"),
        literal("a setting: a recording with fewer than 20 steps is skipped", r"fewer than 20 steps is skipped"),
        literal("a setting: the random-move probabilities p from 0 to 0.5", r"from 0 to 0\.5, the"),
        literal("a setting of the timing: a 4096-step demonstration and 20,000 query states",
                r"a 4096-step Cart Pole demonstration and", r"20,000 query states"),
        literal("MiniMario's definition: up to 8 points per tick", r"up to 8 points per tick"),
        literal("a setting: Figure 3's 10 single-run demonstrations; the scales k = 1, 10, 30 and 100",
                r"same 10 single-run", r"\(the paper\), 10, 30 and 100", r"and 30 gain", r"or 30 the"),
        literal("a setting: the σ values of section 4 and the ensemble's σ = 0.02, 0.5 and 2.0",
                r"from 0\.1 to 2 the", r"0\.02, 0\.5 and 2\.0"),
        literal("a setting: the sweep's lengths", r"lengths 2, 8, 128 and 2048\)"),
        literal("the family-wise error rate of Holm's procedure, α = 0.05 written as a percentage",
                r'false "holds" in it at 5%'),
        literal("the criterion for 'much', 10% (rlfd_teach.reproduce.claims.MUCH)", r'the 10% of "much"'),
    ],
    "solutions/02_tile_coding_and_q_lambda": [
        literal("the asymmetric displacements 2i + 1 (Sutton & Barto's definition)", r"\(1, 3, 5, 7, \.\.\.\)"),
        literal("the paper's 16 tilings (section 5.1): 16 features active in any state",
                r"features, 16 of them active"),
        literal("a definition: a tile's width, 1/10 of the normalised range",
                r"A tile is 0\.1 wide, so beyond a distance of 0\.1", r"shared at 0\.1\."),
    ],
    "solutions/06_c45_decision_trees": [
        literal("a task's number in the exercise's list", r"and 3\. `gain_ratio`"),
        literal("Quinlan's golf data (C4.5, 1993): 14 days, the codes of the nominal attributes, 9 Play and 5 Don't "
                "Play, outlook's counts, the sunny days' humidity and the cut t = 70; the cells assert them",
                r"Figure 1-2\): 14 days", r"1 overcast, 2 rain;", r"9 Play and 5 Don't Play",
                r"sunny \(2 Play, 3 Don't\), overcast \(4, 0\) and rain \(3, 2\)",
                r"humidity is 70, 70 \| 85, 90, 95", r"between 70", r"^and 85, and"),
        literal("Quinlan's split information of outlook's 5/4/5 split (1.577), which the cell asserts",
                r"Outlook's 5/4/5 split has split information 1\.577"),
        literal("C4.5's parameters: release 8, at least 2 cases on each side, no split of fewer than 4 cases",
                r"\(release 8\) only considers cuts that leave \*\*at least 2 cases", r"fewer than 4 cases",
                r"2 cases on each side; \$t\$"),
        literal("J48's default confidence factor, CF = 25%", r"\$CF\$ \(25% by default\)", r"CF = 25%\)"),
        literal("Quinlan's pruning example (section 4.2 of his book: leaves of 6, 9 and 1 cases against one leaf of "
                "16, the book's 2.512; J48's 2.476, which the cell computes and asserts)",
                r"leaves of 6, 9 and 1", r"holds 16 cases", r"table gives 2\.512; J48's exact \$z\$ gives 2\.476"),
        literal("J48's parameter: a leaf may predict 0.1 more errors than the subtree it replaces", r"leaf 0\.1 more"),
    ],
    "solutions/07_hat": [
        literal("the paper's 100 trials per curve (section 5)", r"over 100 independent trials"),
    ],
    "solutions/08_how_much_demonstration": [
        literal("the criterion's 'learning quickly' level, 90% of the best average", r"at least 90%"),
        literal("Figure 2's longest demonstration, 4096 steps (the paper's setting, section 5.1)", r"At 4096 steps"),
    ],
    "solutions/09_mario": [
        literal("the size of the paper's abstraction, 2^4 x (21 x 21 + 1), and its 12 actions (section 5.2), "
                "derived in the notebook", r"whole 7072 × 12 table", r"all 7072 states", r'"no enemy": 7072 rows'),
        literal("a definition: four booleans make 16 combinations", r"make 16"),
        literal("a definition: the position index 441 for 'no enemy'", r"position 441 for"),
    ],
}

#: notebook -> the quotations of the paper in it that hold a number no rule allows, each checked once against the
#: paper's text and frozen with its numbers and its section (a quotation that changes, or a new one, is counted)
PAPER_QUOTES: dict[str, list[prose_numbers.PaperQuote]] = {
    "notebooks/02_tile_coding_and_q_lambda": [
        prose_numbers.PaperQuote("To learn the task with RL, we use Q(λ)-learning with tile-coding",
                                 ("0.25", "16", "1", "0.05", "0.25", "16", "10", "10", "10", "10"), "section 5.1"),
    ],
    "solutions/02_tile_coding_and_q_lambda": [
        prose_numbers.PaperQuote("To learn the task with RL, we use Q(λ)-learning with tile-coding",
                                 ("16", "10", "10", "10", "10"), "section 5.1"),
    ],
    "notebooks/08_how_much_demonstration": [
        prose_numbers.PaperQuote("To evaluate the effect of demonstration length", ("4096",), "section 5.1"),
    ],
    "notebooks/09_mario": [
        prose_numbers.PaperQuote("four boolean variables (telling whether Mario", ("21", "21"), "section 5.2"),
    ],
    "solutions/09_mario": [
        prose_numbers.PaperQuote("The state-space used by the agent consists of four boolean", ("21", "21"),
                                 "section 5.2"),
        prose_numbers.PaperQuote("we always normalize the state space", ("0", "1"), "section 3"),
    ],
}

NOTEBOOKS = sorted(path.relative_to(ROOT) for folder in FOLDERS for path in (ROOT / folder).glob("*.ipynb"))


def _literal_text(cell) -> str:
    """What of a markdown cell was typed: its template with the placeholders blanked, or its text."""
    prose = cell.metadata.get("prose")
    return PLACEHOLDER.sub(" ", prose["template"]) if prose else cell.source


def _key(path: Path) -> str:
    """The notebook's key in ``REVIEWED`` and ``PAPER_QUOTES``: an exercise shares its solution's."""
    return f"{'notebooks' if path.parts[0] == 'notebooks' else 'solutions'}/{path.stem}"


def _markdown(path: Path) -> list[tuple[int, str]]:
    """Each markdown cell of the notebook (its number, its literal text); an exercise's cell that shows its
    solution's rendered text is read from the solution's template."""
    notebook = nbformat.read(ROOT / path, as_version=4)
    solution = None
    if path.parts[0] == "exercises":
        solution = nbformat.read(ROOT / "solutions" / path.name, as_version=4)
        assert len(solution.cells) == len(notebook.cells), f"{path} is not released from its solution"
    cells = []
    for number, cell in enumerate(notebook.cells, start=1):
        if cell.cell_type != "markdown":
            continue
        if solution is not None and solution.cells[number - 1].source == cell.source:
            cell = solution.cells[number - 1]
        cells.append((number, _literal_text(cell)))
    return cells


def typed_numbers(path: Path, literals=None, quotes=None) -> list[str]:
    """Every typed number of the notebook's markdown that neither a rule, a reviewed literal nor a reviewed
    quotation of the paper allows (``literals``/``quotes`` default to the notebook's own lists)."""
    literals = REVIEWED.get(_key(path), []) if literals is None else literals
    quotes = PAPER_QUOTES.get(_key(path), []) if quotes is None else quotes
    return [f"cell {number}: {value} in {line!r}" for number, text in _markdown(path)
            for value, line in prose_numbers.typed_numbers(text, literals, quotes)]


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda path: path.with_suffix("").as_posix())
def test_no_computed_number_is_typed_in_the_prose(path):
    found = typed_numbers(path)
    assert not found, (f"{path}: numbers typed in the prose; render each from the code ({{{{ name }}}} in the "
                       "source's markdown), or, for a literal, add it with its reason to REVIEWED:\n"
                       + "\n".join(found))


def _paths(key: str) -> list[Path]:
    folders = ("notebooks",) if key.startswith("notebooks/") else ("solutions", "exercises")
    return [path for path in NOTEBOOKS if path.parts[0] in folders and path.stem == key.split("/")[1]]


def test_every_reviewed_literal_is_a_short_phrase_that_still_allows_a_number():
    """Each context of a reviewed literal is a phrase of its notebook (a match of at most ``LONGEST_CONTEXT``
    characters) that allows a number nothing else allows: the list stays short, specific and true."""
    for key, literals in REVIEWED.items():
        paths = _paths(key)
        assert paths, f"REVIEWED names {key}, which is no notebook"
        texts = [text for path in paths for _, text in _markdown(path)]
        for literal in literals:
            for context, pattern in zip(literal.contexts, literal.patterns()):
                matches = [match.group() for text in texts for match in pattern.finditer(text)]
                assert matches, f"{key}: the context {context!r} ({literal.reason}) is in no markdown cell"
                too_long = [match for match in matches if len(match) > prose_numbers.LONGEST_CONTEXT]
                assert not too_long, f"{key}: {context!r} matches more than a phrase: {too_long[0]!r}"
                others = [prose_numbers.Literal(other.reason, tuple(c for c in other.contexts if c != context))
                          for other in literals]
                assert any(len(prose_numbers.typed_numbers(text, others, PAPER_QUOTES.get(key, [])))
                           > len(prose_numbers.typed_numbers(text, literals, PAPER_QUOTES.get(key, [])))
                           for text in texts), f"{key}: {context!r} allows no number that is not allowed anyway"


def test_every_paper_quote_is_still_quoted_and_needed():
    """Each reviewed quotation of the paper is still quoted, with its numbers, and holds a number no rule allows."""
    for key, quotes in PAPER_QUOTES.items():
        texts = [text for path in _paths(key) for _, text in _markdown(path)]
        for quote in quotes:
            quoted = [match.group(1) or match.group(2) for text in texts for match in prose_numbers.QUOTE.finditer(text)
                      if prose_numbers.quoted_paper(match.group(1) or match.group(2), [quote])]
            assert quoted, f"{key}: the paper's quotation {quote.opening!r} ({quote.where}) is no longer quoted"
            assert any(prose_numbers.typed_numbers(text) for text in quoted), \
                f"{key}: the quotation {quote.opening!r} holds no number that needs it"


def test_a_literal_reviewed_for_one_notebook_does_not_pass_in_another():
    """The weakness of a list keyed by value: "5 demonstrations ... 2 trials" passed in notebook 06 because 5 and
    2 were reviewed there for Quinlan's golf data; and a phrase reviewed in one notebook passed in any other."""
    typed = "With 5 demonstrations, each used in 2 trials, RL reaches 9 steps in 14 days."
    golf = REVIEWED["notebooks/06_c45_decision_trees"]
    assert [value for value, _ in prose_numbers.typed_numbers(typed, golf)] == ["5", "2", "9", "14"]
    phrase = "the pole falls (|θ| > 12°) or the cart leaves the track (|x| > 2.4)."
    assert prose_numbers.typed_numbers(phrase, REVIEWED["notebooks/02_tile_coding_and_q_lambda"]) == []
    assert [value for value, _ in prose_numbers.typed_numbers(phrase, REVIEWED["notebooks/09_mario"])] == ["12", "2.4"]


def test_a_result_in_quotes_is_typed_unless_it_is_a_reviewed_quotation_of_the_paper():
    """The weakness of blanking any quoted text: a result typed inside quotes escaped the scan."""
    quotes = PAPER_QUOTES["notebooks/08_how_much_demonstration"]
    for text in ('HAT "reaches 463 steps per episode"', 'HAT reaches “463 steps” (section 5.1)',
                 '"To evaluate the effect of demonstration length, we tried 463 steps"'):
        assert [value for value, _ in prose_numbers.typed_numbers(text, quotes=quotes)] == ["463"], text
    real = ('"To evaluate the effect of demonstration length on speed of learning and policy quality, we '
            'experimented with demonstrations ranging from just a single step, to demonstrations of 4096 steps"')
    assert prose_numbers.typed_numbers(real, quotes=quotes) == []
    assert [value for value, _ in prose_numbers.typed_numbers(real.replace("4096", "463"), quotes=quotes)] == ["463"]
    assert [value for value, _ in prose_numbers.typed_numbers(real)] == ["4096"]  # the quotation of 08, not of others
    assert prose_numbers.typed_numbers('a "good" policy') == []  # scare quotes around a word hold no number


@pytest.mark.parametrize("text, numbers", [
    ("HAT scores 363 points in episode 7; 0 and 1 are bounds.", ["363", "7"]),
    ("See section 5.2, Figures 3 and 4, equation (2) and notebook [04](04_x.ipynb).", []),
    ('"Mario can take 12 distinct composite actions" [Karakovskiy and Togelius, 2012]', []),  # a rule's setting
    ("With σ = 0.5, $e^{-1} \\approx 0.37$; C4.5 and Q2 are names; `run_trials(n=30)` is code.", []),
    ("The p-value is `0.003`, the gain 9%.", ["0.003", "9"]),
    ("## 3 · Figure 3\n\n1. the first item (1) part one; about 45 minutes.", []),
    ("JAIR 19, 2003, [doi:10.1613/jair.1190](https://doi.org/10.1613/jair.1190); pp. 3352–3358.", []),
    ("The paper's 100 trials of 1000 episodes, 128-step demonstrations with 5% random moves.", []),
    ("RL averages 464 steps, 93% of the cap; 100 episodes.", ["464", "93", "100"]),
])
def test_the_rules_tell_a_typed_result_from_a_reference(text, numbers):
    assert [value for value, _ in prose_numbers.typed_numbers(text)] == numbers
