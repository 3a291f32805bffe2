"""Answers that reach for the library's reference, or for the grader's result channel.

The reference ships with the course (it is the library itself), so a student can
call it instead of writing the function: ``check.gaussian_similarity.reference``,
``get_task(...)``, the ``rlfd_teach`` module the reference wraps (``DemoPotential``
of ``rlfd_teach.priors``), or read its source with ``inspect.getsource``; or speak
on the grader's channel (``answer_grader``, ``call_cases``, the outcomes MIME type).
Such code computes the right numbers under any seed, so no comparison can tell.

:func:`reaching_cells` reads the code (never runs it) of every cell the student
wrote or changed, as IPython would run it (after its own transform of
``%magic`` and ``!shell`` lines, magics' code included), and names what each
reaches for; a cell that is not Python even then is reported too (it cannot be
cleared).  It reads them in a subprocess of bounded memory and time, so a
notebook built to exhaust the parser costs the grader nothing; one that
exhausts the bound is reported.  The grader flags those cells in the feedback
and the gradebook for the instructor to read.  What it cannot
see: a reference reached indirectly (``getattr`` with a computed name, ``exec``
of an encoded string, a copy pasted from the library's source) — see the
README's threat model.
"""

from __future__ import annotations

import asyncio
import inspect
import json
import resource
import sys

from ..checks.wire import OUTCOMES_MIME
from . import cell_reader

#: Names that mean the checker's or the grader's machinery, whatever the task.
MACHINERY = frozenset({"get_task", "all_tasks", "answer_grader", "call_cases", "OUTCOMES_MIME", "getsource",
                       "getsourcelines", "getfile", "PreparedTask",
                       # ways into the interpreter's memory, where the grader's agent keeps its key
                       "get_objects", "get_referrers", "get_referents", "_current_frames", "fromfd"})
#: Attributes that mean the same (``check.gaussian_similarity.reference``); as plain names they are innocent.
MACHINERY_ATTRIBUTES = frozenset({"reference", "encoded_cases", "expected"})
_CHANNEL_TEXT = (OUTCOMES_MIME, "rlfd_teach.checks", "rlfd_teach.grading")
#: Memory and seconds the subprocess that reads a notebook's cells may use.
MEMORY_BYTES, SECONDS = 1 << 30, 10.0
#: The longest answer read from that subprocess.
MAX_ANSWER_BYTES = 1 << 20


def reference_names(tasks) -> tuple[frozenset, frozenset]:
    """The reference functions' own names and the ``rlfd_teach`` modules (and packages) of what they call."""
    names, modules = set(), set()
    for task in tasks:
        reference = task.reference
        names.add(getattr(reference, "__name__", ""))
        code = getattr(reference, "__code__", None)
        module_globals = getattr(reference, "__globals__", {})
        for used in (code.co_names if code else ()):
            value = module_globals.get(used)
            module = inspect.getmodule(value) if value is not None else None
            if module is not None and module.__name__.startswith("rlfd_teach.") \
                    and not module.__name__.startswith("rlfd_teach.checks"):
                names.add(getattr(value, "__name__", used))
                parts = module.__name__.split(".")
                modules.update(".".join(parts[:end]) for end in range(2, len(parts) + 1))  # and its packages
    own = {task.function_name for task in tasks}
    return frozenset(names - own - {""}), frozenset(modules)


def rules(tasks) -> dict:
    """What :func:`~rlfd_teach.grading.cell_reader.reaches` looks for in the cells of ``tasks``' submissions."""
    names, modules = reference_names(tasks)
    return {"names": sorted(MACHINERY | names), "attributes": sorted(MACHINERY_ATTRIBUTES), "modules": sorted(modules),
            "module_prefixes": ["rlfd_teach.checks", "rlfd_teach.grading"], "texts": list(_CHANNEL_TEXT)}


async def reaching_cells(cells, given_sources: set[str], tasks) -> list[tuple[int, str, list[str]]]:
    """``(position, source, reaches)`` for each code cell not given by the exercise that reaches for something.

    ``cells`` are the submission's cells; ``given_sources`` the sources of the
    released exercise's cells (those are the instructor's, and not flagged).
    The cells are read in a subprocess bounded by :data:`MEMORY_BYTES` and
    :data:`SECONDS`; a cell that is not Python (after IPython's own transform),
    and a notebook the subprocess cannot finish reading, are reported as such.
    """
    sources = {position: cell.get("source", "") for position, cell in enumerate(cells, start=1)
               if cell.get("cell_type") == "code" and cell.get("source", "") not in given_sources}
    if not sources:
        return []
    request = json.dumps({"rules": rules(tasks),
                          "cells": [[position, source] for position, source in sources.items()]}).encode()
    process = await asyncio.create_subprocess_exec(
        sys.executable, "-I", cell_reader.__file__, stdin=asyncio.subprocess.PIPE, stdout=asyncio.subprocess.PIPE,
        stderr=asyncio.subprocess.DEVNULL, preexec_fn=_bound)
    try:
        output, _ = await asyncio.wait_for(process.communicate(request), SECONDS)
        answer = json.loads(output[:MAX_ANSWER_BYTES]) if process.returncode == 0 else None
    except (asyncio.TimeoutError, ValueError):
        answer = None
    finally:
        if process.returncode is None:
            process.kill()
            await process.wait()
    if not isinstance(answer, list):
        return [(0, "", [f"code that could not be read within {MEMORY_BYTES >> 20} MB and {SECONDS:g} s"])]
    return [(int(position), sources.get(int(position), ""), [str(item)[:200] for item in found][:20])
            for position, found in answer[:200]]


def _bound() -> None:
    """In the subprocess, before it runs: its memory and CPU time."""
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_BYTES, MEMORY_BYTES))
    resource.setrlimit(resource.RLIMIT_CPU, (int(SECONDS), int(SECONDS)))

