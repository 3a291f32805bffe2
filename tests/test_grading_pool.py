"""The pool of warm sandboxed kernels: one kernel per submission, nothing shared in a slot, nothing left behind."""

import asyncio
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import nbformat
import psutil
import pytest
from test_grading_reliability import LIMITS

from rlfd_teach.grading import cgroup
from rlfd_teach.grading.kernel import FOLDER_PREFIX
from rlfd_teach.grading.pool import KernelPool, warm_imports
from rlfd_teach.grading.runner import SubmissionRun

pytestmark = pytest.mark.xdist_group("grading-kernels")

IMPORTS = ("import matplotlib.pyplot as plt", "from rlfd_teach import checks as check")

LEAVE = '''import builtins, os, sys, tempfile
import numpy
open(os.path.expanduser("~/note"), "w").write("from the one before")
open(os.path.join(tempfile.gettempdir(), "note"), "w").write("from the one before")
numpy.rlfd_note = builtins.rlfd_note = sys.rlfd_note = "from the one before"
os.environ["RLFD_NOTE"] = "from the one before"
raise RuntimeError(f"uid {os.getuid()}")'''
FIND = '''import builtins, os, sys, tempfile
import numpy
found = [where for where, there in (
    ("home", os.path.exists(os.path.expanduser("~/note"))),
    ("tmp", os.path.exists(os.path.join(tempfile.gettempdir(), "note"))),
    ("a module global", hasattr(numpy, "rlfd_note") or hasattr(sys, "rlfd_note")),
    ("builtins", hasattr(builtins, "rlfd_note")), ("environment", "RLFD_NOTE" in os.environ),
    ("the warm-up's names", "plt" in globals() or "check" in globals()),
    ("no warm-up", "matplotlib.pyplot" not in sys.modules)) if there]
raise RuntimeError(f"LEAK {found}" if found else f"uid {os.getuid()}")'''


def _uid(result) -> str:
    (incident,) = result.incidents
    assert "uid" in incident.detail and "LEAK" not in incident.detail, incident.detail
    return incident.detail.rpartition("uid ")[2]


def leftovers(pid: int) -> list:
    """Kernel processes, sandbox folders and cgroups of the grader ``pid``."""
    mark = f"{FOLDER_PREFIX}{pid}-"
    found = [p.pid for p in psutil.process_iter(["cmdline"])
             if any(mark in part for part in p.info["cmdline"] or [])]
    found += list(Path(tempfile.gettempdir()).glob(f"{mark}*"))
    found += [folder for _, base in cgroup.controllers().folders for folder in Path(base).glob(f"{mark}*")]
    return found


def test_warm_imports_are_the_exercise_s_top_level_imports_once_in_order():
    cells = ["import numpy as np\nx = 1\ndef f():\n    import os", "%matplotlib inline\nimport sys",
             "from rlfd_teach import checks as check\nimport numpy as np", "from __future__ import annotations"]
    assert warm_imports(cells) == ("import numpy as np", "from rlfd_teach import checks as check")


def test_each_submission_gets_a_kernel_of_its_own_and_the_pool_leaves_nothing_behind():
    """Issue 25: nothing survives from one submission to the next in a slot, though the next kernel is warm."""
    notebooks = [nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(code)]) for code in (LEAVE, FIND)]

    async def run() -> tuple:
        async with KernelPool(LIMITS, imports=IMPORTS) as pool:
            results = [await SubmissionRun(notebook, [], LIMITS, pool=pool, slot=0).run() for notebook in notebooks]
            started = pool.started  # the two used and the spare
            with pytest.raises(ZeroDivisionError):
                async with pool.kernel(notebooks[0], 0):
                    raise ZeroDivisionError  # an error while a kernel is out: it is destroyed all the same
        return results, started, pool

    results, started, pool = asyncio.run(run())
    uids = [_uid(result) for result in results]
    assert uids[0] != uids[1] and started == 3 and pool.started == 4
    assert pool.cpu_s is None or pool.cpu_s > 0
    time.sleep(0.5)
    assert leftovers(os.getpid()) == []


STOPPED = """
import asyncio, faulthandler, signal, sys
from rlfd_teach.grading.grader import grade

def show_tasks(*_):  # SIGUSR1: where the grader is waiting, should it not stop (the test prints it)
    faulthandler.dump_traceback(all_threads=True)
    loop = asyncio.events._get_running_loop()
    for task in asyncio.all_tasks(loop) if loop else ():
        task.print_stack(limit=8, file=sys.stderr)

signal.signal(signal.SIGUSR1, show_tasks)
from rlfd_teach.grading.runner import Limits
grade([sys.argv[1]], sys.argv[2], out=sys.argv[3], feedback=None, jobs=2, progress=False,
      limits=Limits(cell_timeout=900, total_timeout=1800, memory_mb=1024))
"""


def test_ctrl_c_stops_the_running_and_the_warm_kernels_with_their_folders_and_cgroups(tmp_path):
    from test_grading_reliability import SOLUTION

    # the submissions sleep far longer than any start-up under load, so the grader is still grading when Ctrl-C comes
    # (with 60 s, a loaded machine let it finish first, and the test saw no KeyboardInterrupt)
    sleeper = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("import time\ntime.sleep(900)")])
    for name in ("a", "b", "c", "d"):
        nbformat.write(sleeper, tmp_path / f"{name}.ipynb")
    grader = subprocess.Popen([sys.executable, "-c", STOPPED, tmp_path, SOLUTION, tmp_path / "gradebook.csv"],
                              stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and len([p for p in leftovers(grader.pid) if isinstance(p, int)]) < 3:
            time.sleep(0.2)  # two kernels running, spares starting
        assert len(leftovers(grader.pid)) >= 3
        grader.send_signal(signal.SIGINT)
        try:
            _, stderr = grader.communicate(timeout=240)
        except subprocess.TimeoutExpired:
            grader.send_signal(signal.SIGUSR1)
            time.sleep(2)
            grader.kill()
            pytest.fail("the grader did not stop within 240 s of Ctrl-C; it was waiting here:\n"
                        + grader.communicate()[1].decode(errors="replace")[-6000:])
    finally:
        grader.kill()
    assert b"KeyboardInterrupt" in stderr
    assert leftovers(grader.pid) == []


def test_removing_a_kernel_s_cgroup_waits_for_it_to_empty_without_stopping_the_other_kernels():
    """The clean-up after Ctrl-C: every kernel's cgroup is removed while the others' clean-up goes on (a blocking
    wait of up to 5 s per cgroup once stalled a loaded grader); on cgroup v2 what is left is killed at once."""
    if not cgroup.controllers().available:
        pytest.skip(f"no kernel cgroups on this machine: {cgroup.controllers().describe()}")
    group = cgroup.KernelCgroup(cgroup.controllers(), 256 << 20, 16)
    lingering = subprocess.Popen(group.command(["sleep", "1"]))  # born inside, as a kernel is
    time.sleep(0.2)
    ticks = []

    async def tick_until(done: asyncio.Task) -> None:
        while not done.done():
            ticks.append(time.monotonic())
            await asyncio.sleep(0.01)

    async def remove_beside_a_ticker() -> float:
        started = time.monotonic()
        removal = asyncio.ensure_future(group.remove(wait_s=5.0))
        await asyncio.gather(removal, tick_until(removal))
        return time.monotonic() - started

    took = asyncio.run(remove_beside_a_ticker())
    lingering.wait(timeout=5)
    assert not any(folder.exists() for folder in group.folders.values())
    assert len(ticks) >= 10 * took  # the loop kept turning: at least one tick per 0.1 s of waiting
    if group.mode == "cgroup v2":
        assert took < 0.5 and lingering.returncode == -signal.SIGKILL
    else:  # v1 has no cgroup.kill: the wait lasts until the process is gone
        assert 0.5 < took < 2


FONTS = '''import glob, json, os, sys
given = glob.glob(os.path.join(os.environ["MPLCONFIGDIR"], "fontlist-v*.json"))
import matplotlib.font_manager as fm
same = bool(given) and [os.path.basename(font["fname"]) for font in json.load(open(given[0]))["ttflist"]] == [
    os.path.basename(font.fname) for font in fm.fontManager.ttflist]
try:
    import debugpy
    debugger = "debugpy-importable"
except ImportError:
    debugger = "no-debugger"
raise RuntimeError(f"uid {len(given)} {len(fm.fontManager.ttflist)} {same} {debugger} {'pydevd' in sys.modules}")'''


def test_every_kernel_skips_the_debugger_and_finds_the_grader_s_font_list():
    """A quarter of a CPU second per kernel each: ipykernel imported debugpy for a debugger grading never uses, and
    Matplotlib scanned the system's fonts in each kernel's empty home."""
    from rlfd_teach.grading import font_list
    from rlfd_teach.grading.runner import run_submission

    notebook = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(FONTS)])
    given, fonts, same, debugger, pydevd = _uid(run_submission(notebook, [], LIMITS)).split()
    assert font_list.font_list() is not None and given == "1" and int(fonts) > 0 and same == "True"
    assert (debugger, pydevd) == ("no-debugger", "False")
