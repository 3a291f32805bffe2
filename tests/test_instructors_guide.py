"""docs/instructors.md states which tasks are graded and their points: the solutions' nbgrader metadata says so too."""

import re
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parents[1]
GUIDE = ROOT / "docs" / "instructors.md"


def graded_tasks_in_the_solutions() -> list[tuple[str, str, float]]:
    """(exercise, task, points) of every test cell of every solution notebook, in notebook order."""
    found = []
    for path in sorted((ROOT / "solutions").glob("*.ipynb")):
        for cell in nbformat.read(path, as_version=4).cells:
            info = cell.metadata.get("nbgrader", {})
            if info.get("grade"):
                [task] = set(re.findall(r"check\.(\w+)\(", cell.source))
                found.append((path.stem, task, float(info["points"])))
    return found


def graded_tasks_in_the_guide() -> list[tuple[str, str, float]]:
    section = GUIDE.read_text(encoding="utf-8").split("## Graded tasks and their points", 1)[1].split("\n## ", 1)[0]
    rows = [line.strip("|").split("|") for line in section.splitlines() if re.match(r"\| \d\d_", line)]
    return [(exercise.strip(), task.strip(), float(points)) for exercise, task, points in rows]


def test_the_guides_table_of_graded_tasks_is_the_solutions_metadata():
    assert graded_tasks_in_the_guide() == graded_tasks_in_the_solutions()


#: the exercises of the paper's core: the demonstration potential Φᴰ, shaping with it, and the capstone that builds
#: RLfD from both
CORE = ("04_demo_potential", "05_rlfd_shaping", "10_capstone_rlfd")


def test_the_points_follow_the_papers_weight():
    """Every exercise of the paper's core (04 Φᴰ, 05 shaping with Φᴰ, the capstone 10) is worth strictly more
    points than every exercise outside it (issue 23, point 6): the most points are where the paper's method is."""
    totals: dict[str, float] = {}
    for exercise, _, points in graded_tasks_in_the_solutions():
        totals[exercise] = totals.get(exercise, 0.0) + points
    assert set(CORE) <= set(totals), f"a core exercise has no graded task: {sorted(set(CORE) - set(totals))}"
    lightest_core = min(CORE, key=totals.get)
    outweighing = {name: points for name, points in totals.items()
                   if name not in CORE and points >= totals[lightest_core]}
    assert not outweighing, (f"{lightest_core} (core) has {totals[lightest_core]:g} points, and exercises outside "
                             f"the core have as many or more: {outweighing}; move points to the core")


def test_the_capstone_paragraph_types_the_solutions_points():
    """The capstone's paragraph states its total and each task's points in words: they are the metadata's, and the
    total is the most of any exercise, as it says."""
    section = GUIDE.read_text(encoding="utf-8").split("## The capstone: `10_capstone_rlfd`", 1)[1].split("\n## ", 1)[0]
    totals: dict[str, float] = {}
    for exercise, _, points in graded_tasks_in_the_solutions():
        totals[exercise] = totals.get(exercise, 0.0) + points
    capstone = {task: points for exercise, task, points in graded_tasks_in_the_solutions()
                if exercise == "10_capstone_rlfd"}
    stated = {task: float(points) for task, points in re.findall(r"`(\w+)` \((\d+) points", section)}
    assert stated == capstone, f"the capstone paragraph says {stated}, the solution's metadata {capstone}"
    [total] = re.findall(r"the most points of any\s+exercise,\s+(\d+)", section)
    assert float(total) == totals["10_capstone_rlfd"]
    assert all(points < totals["10_capstone_rlfd"] for name, points in totals.items() if name != "10_capstone_rlfd")


def test_the_guide_plans_every_lecture_and_exercise():
    plan = GUIDE.read_text(encoding="utf-8").split("## A plan by week", 1)[1].split("\n## ", 1)[0]
    for folder in ("notebooks", "exercises"):
        for path in (ROOT / folder).glob("*.ipynb"):
            assert f"`{path.stem}`" in plan, f"{folder}/{path.name} is in no week of the plan"


def test_the_glossary_defines_the_courses_terms_and_links_the_paper():
    glossary = (ROOT / "docs" / "glossary.md").read_text(encoding="utf-8")
    for term in ("**Φᴰ", "**Q-value reuse**", "**Look-ahead advice**", "**B and C", "**Potential-based shaping**",
                 "**HAT", "**σ**"):
        assert term in glossary, term
    assert "https://www.ijcai.org/Abstract/15/472" in glossary
