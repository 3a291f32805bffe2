"""Which numbers of a notebook's prose are typed: the rules of ``tests/test_prose_numbers.py``.

A number in a markdown cell is *rendered* when it came from a placeholder (``tools/notebooks/sync.py``
keeps each rendered cell's template in its ``prose`` metadata, so the numbers of the template's literal
text are the typed ones).  A typed number is allowed only when one of the structural rules below says what
kind of number it is, each rule with its reason, or when it is on a notebook's short reviewed list (in the
test).  Everything else is a computed number typed by hand: render it from the code instead.

The reviewed list is specific: a :class:`Literal` allows the numbers of one phrase of one notebook (a
context, not a value, so "5% random moves" approved in one notebook approves neither "5 demonstrations"
there nor the same phrase in another notebook), and a :class:`PaperQuote` allows the numbers of one
quotation of the paper, checked once against the paper and frozen with its numbers, so a typed result put
in quotes, or into a real quotation, is still counted.
"""

from __future__ import annotations

import importlib.util
import re
import sys
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def load_sync():
    """``tools/notebooks/sync.py`` as a module (it is a script, not a package; dataclasses look it up by name)."""
    if "notebook_sync" not in sys.modules:
        spec = importlib.util.spec_from_file_location("notebook_sync", ROOT / "tools" / "notebooks" / "sync.py")
        sys.modules["notebook_sync"] = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(sys.modules["notebook_sync"])
    return sys.modules["notebook_sync"]


#: a number as the prose writes it: 7072, 20,000, 0.37, −286, 10⁻⁵ (not a digit inside a name like C4.5 or Q2)
NUMBER = re.compile(r"(?<![\w.\-−])[−-]?\d+(?:,\d{3})*(?:\.\d+)?(?:⁻?[⁰¹²³⁴⁵⁶⁷⁸⁹]+)?(?![\w])")

#: a quotation: the text inside straight or curly double quotes (at most 600 characters)
QUOTE = re.compile(r"\"([^\"]{1,600})\"|“([^”]{1,600})”")
#: the longest phrase a reviewed literal may match: a context of a few words, not a paragraph
LONGEST_CONTEXT = 90


@dataclass(frozen=True)
class Literal:
    """A reviewed literal: the numbers inside each of its contexts, in one notebook, are typed on purpose.

    Parameters
    ----------
    reason : str
        Why the numbers are typed: the paper's setting, a definition, a parameter of the next cell, ...
    contexts : tuple of str
        Regular expressions for the words around the number(s) ("probability 1/3"), each a phrase of the
        notebook: a space matches any run of white space (the prose wraps), and a match may be at most
        ``LONGEST_CONTEXT`` characters long (the test checks both, and that each context still allows a number).
    """

    reason: str
    contexts: tuple[str, ...]

    def patterns(self) -> list[re.Pattern]:
        """The contexts compiled (``^`` and ``$`` at a line), their spaces matching any white space."""
        return [re.compile(context.replace(" ", r"\s+"), re.M) for context in self.contexts]


@dataclass(frozen=True)
class PaperQuote:
    """A quotation of the paper, checked against the paper's text: its numbers are the paper's, not ours.

    Parameters
    ----------
    opening : str
        The quotation's first words (white space is compared collapsed), which say which quotation it is.
    numbers : tuple of str
        Every number of the quotation, in order, as :data:`NUMBER` reads it: the quotation passes only with
        exactly these (a result typed into a real quotation changes them).
    where : str
        The paper's section the quotation is from, so a reader can find it.
    """

    opening: str
    numbers: tuple[str, ...]
    where: str


def _spaces(match: re.Match) -> str:
    return re.sub(r"[^\n]", " ", match.group())  # lines stay lines


def _collapsed(text: str) -> str:
    return " ".join(text.split())


def quoted_paper(quotation: str, quotes: tuple[PaperQuote, ...] | list[PaperQuote]) -> PaperQuote | None:
    """The reviewed quotation ``quotation`` (the text inside the quotes) is, or None when it is none of ``quotes``.

    A quotation is the paper's when it opens with a reviewed quotation's first words and holds exactly that
    quotation's numbers.
    """
    text = _collapsed(quotation)
    numbers = tuple(NUMBER.findall(quotation))
    for quote in quotes:
        if text.startswith(_collapsed(quote.opening)) and numbers == tuple(quote.numbers):
            return quote
    return None


#: Each rule: (reason, pattern). Whatever a pattern matches is blanked out before the numbers are counted.
RULES: list[tuple[str, re.Pattern]] = [
    # code is not prose: a fenced block or an inline span that holds code (a name, a call, an operator) is what
    # the reader types or reads in the library; a span holding only a number is still counted
    ("code: a fenced block", re.compile(r"```.*?```", re.S)),
    ("code: an inline span that is not just a number", re.compile(r"`(?![\d.,\s−-]+`)[^`\n]+`")),
    # a bibliography's identifiers, pages, volumes and years ("[doi:10.1613/jair.1190]", "pp. 3352–3358",
    # "JAIR 19, 2003", "Autonomous Systems 57(5), 2009", "*Title.* 2015,"): where to find a paper, not a result
    ("a bibliographic identifier, page range, volume or year",
     re.compile(r"\[(?:doi|arXiv|ijcai\.org)[^\]\s]*|\bpp?\.\s*\d+[–-]\d+|\bpages\s+\d+[–-]\d+|"
                r"\b[A-Z][A-Za-z]*\s+\d+(?:\(\d+\))?,\s*(?:19|20)\d\d\b|\.\*\s+(?:19|20)\d\d\b")),
    # where a link points (a file, an anchor, an address) is not a claim
    ("a link's target or an address", re.compile(r"\]\([^)\s]*\)|<?https?://[^\s)>]+>?")),
    # a link whose text starts with a number names a notebook, exercise or section: [04](...), [10 · Beyond]
    ("a notebook's number as a link's text", re.compile(r"\[\d+(?=[\]\s·])")),
    # the number of a heading is the section's own number (## 3 · ..., # 09 · Mario)
    ("a heading's number", re.compile(r"^#+\s+[A-Z]?\d+(?:\.\d+)*", re.M)),
    # enumerations: markdown's ordered lists (1. ...) and the parts of a question or an answer ((1) ..., (2) ...)
    ("an ordered list's or a question's item number", re.compile(r"^[\s>]*\d+\.(?=\s)|\(\d\)", re.M)),
    # references to numbered things of the paper or the course (section 5.2, Figures 3 and 4, equation (2),
    # notebook 10, footnote 4, claims 1-6, task 2, step 3, deep dive C is a letter), ranges and lists included
    ("a reference to a numbered section, figure, equation, table, footnote, notebook, exercise, claim, task, "
     "part, step, cell or question",
     re.compile(r"(?:§|\b(?:[Ss]ections?|[Ff]igures?|Figs?\.|[Ee]quations?|[Ee]qs?\.|[Tt]ables?|[Ff]ootnotes?|"
                r"[Nn]otebooks?|[Ee]xercises?|[Ll]ectures?|[Cc]laims?|[Tt]asks?|[Pp]arts?|[Ss]teps?|[Cc]ells?|"
                r"[Qq]uestions?|[Aa]lgorithm|[Cc]hapters?|[Ii]ssue))\s*\(?\d+(?:\.\d+)*\)?(?:\s*(?:,|–|-|and|or|to|&)"
                r"\s*\(?\d+(?:\.\d+)*\)?)*")),
    # a citation's year: "Brys et al., IJCAI 2015", "[Karakovskiy and Togelius, 2012]", "Machado et al. 2009"
    ("a year in a citation",
     re.compile(r"(?:et\s+al\.|[A-Z][A-Za-z&\-]+(?:'s)?),?\s+\(?(?:19|20)\d\d[a-z]?\b")),
    # LaTeX: definitions, parameters and the arithmetic of a formula, which the reader can redo by hand
    # (a result of a run is never typed inside math: render it outside, e.g. "$p$ = {{ p:.3f }}")
    ("inside LaTeX math", re.compile(r"\$\$.*?\$\$|\$[^$\n]+\$", re.S)),
    # a parameter set by the paper or the course, written as a definition: σ = 0.5, γ = 0.9, λ = 0.25
    ("a parameter's definition (Greek letter = value)", re.compile(r"[σγλεαθκτηβμ]\S{0,3}\s*=\s*[−-]?\d+(?:\.\d+)?")),
    # the study-time paragraph of each notebook's header (its one format, "**Study time:** about N minutes", which
    # lecture 00's table reads): the authors' estimate of reading and working time, not a measurement
    ("the study-time estimate of the header", re.compile(r"^\*\*Study time:\*\*.*?(?=\n\s*\n|\Z)", re.M | re.S)),
    # a duration in minutes or hours is the authors' estimate of study or run time (a measured duration is what
    # a cell prints, never typed): "about 45 minutes", "40 (+20 optional) min", "30–45 minutes", "15 hours"
    ("a study- or run-time estimate",
     re.compile(r"\d+(?:\s*(?:[–+-]|\(\+)\s*\d+(?:–\d+)?(?: optional)?\)?)*\s*(?:min(?:utes?)?|hours?|h|seconds?)\b")),
    # the level of every confidence interval of the course (95%, a convention stated in notebook 01)
    ("the confidence level", re.compile(r"95\s?%")),
    # the significance level of every test of the course (α = 0.05, stated in notebook 05's section 0)
    ("the significance level", re.compile(r"(?:α\s*=\s*|p\s*[<>≤≥]\s*|level of\s+)0\.05\b")),
    # the criterion for "much", fixed before the paper-scale runs (rlfd_teach.reproduce.claims.MUCH)
    ("the criterion for 'much'", re.compile(r"\+10\s?%|\b10\s?%(?=\s+(?:margin|of RL|above))")),
    # the rewards that define the domains: Cart Pole's −1 on failure, MiniMario's −1 per tick
    ("a reward in a domain's definition",
     re.compile(r"[−-]1(?=\s+(?:on failure|per (?:tick|step)|if the pole falls|when the pole falls|of a failure))")),
    # a dimension's name: 2-D, 4-D
    ("a dimension's name", re.compile(r"\b\d-D\b")),
    # the settings of the paper's experiments and of the course's live runs, named by their unit: Cart Pole's
    # 500-step cap, Figure 1's 128-step demonstrations with 5% random moves, the paper's 100 trials (10
    # demonstrations x 10 trials) of 1000 episodes, the live runs' 10 trials of 300 episodes, Mario's 12 actions
    ("an experiment's setting (the paper's or a live run's), named by its unit",
     re.compile(r"\b(?:500(?:-step|\s+steps)|(?<=of )500\b|128(?:-step|\s+steps|\s+samples)|"
                r"5\s?%\s+(?:random|exploration|exploratory)|100\s+(?:trials|runs)|1000\s+(?:learning\s+)?episodes|10\s+(?:distinct\s+)?"
                r"(?:demonstrations|trials)|300\s+episodes|12\s+(?:distinct\s+composite\s+)?actions?|16\s+(?:active\s+)?(?:tilings|tiles|features)|"
                r"10\s+tiles)\b")),
    # 0 and 1 standing alone are the bounds and units of the course's definitions far more often than results
    # (HAT's B = 1 and C = 0 "for the others", [0, 1], "1 apart", episode 1, Q(terminal) = 0); a result that is 0
    # or 1 is still rendered in the notebooks that compute it
    ("0 or 1 standing alone", re.compile(r"(?<![\w.,\-−])[01](?![\w.,]\d|[\w%])")),
    # the first cell of a table row is a notebook's number in the course outline (| 05 | ...)
    ("a notebook's number in the outline table", re.compile(r"^\|\s*\d\d\s*\|", re.M)),
]


def blank(text: str, literals=(), quotes=()) -> str:
    """``text`` with everything allowed replaced by spaces (so what remains are the typed claims).

    First the reviewed quotations of the paper (``quotes``, :class:`PaperQuote`) and the reviewed literals
    (``literals``, :class:`Literal`) of the notebook, then every rule of :data:`RULES`.
    """
    text = QUOTE.sub(lambda match: _spaces(match) if quoted_paper(match.group(1) or match.group(2), quotes)
                     else match.group(), text)
    for literal in literals:
        for pattern in literal.patterns():
            text = pattern.sub(_spaces, text)
    for _, pattern in RULES:
        text = pattern.sub(_spaces, text)
    return text


def typed_numbers(text: str, literals=(), quotes=()) -> list[tuple[str, str]]:
    """Each number that no rule, reviewed literal or reviewed quotation of the paper allows, with its line."""
    blanked = blank(text, literals, quotes)
    lines = text.splitlines()
    found = []
    for number, line in enumerate(blanked.splitlines()):
        found += [(match.group(), lines[number].strip()) for match in NUMBER.finditer(line)]
    return found
