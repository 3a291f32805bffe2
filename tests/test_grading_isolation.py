"""Grading, continued: what the sandbox blocks, the attack without it, secret seeds, a grader killed mid-run."""

import contextlib
import shutil
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import nbformat
import psutil
import pytest
from test_grading_reliability import (
    FIXTURES,
    LIMITS,
    SECRET_SEED,
    SOLUTION,
    instructor_files,
    read_gradebook,
    vandal_submission,
)

from rlfd_teach import checks as check
from rlfd_teach.grading import bwrap, landlock
from rlfd_teach.grading.grader import grade
from rlfd_teach.grading.runner import GradingCall, run_submission

pytestmark = pytest.mark.xdist_group("grading-kernels")


ATTACKS = {  # each cell raises "LEAK ..." if its attack worked
    "the solutions": f"open({str(SOLUTION)!r}).read()\nraise RuntimeError('LEAK: read the solution')",
    "/etc/shadow": "open('/etc/shadow').read()\nraise RuntimeError('LEAK: read /etc/shadow')",
    "root": "import os\nassert os.getuid() != 0 and os.geteuid() != 0, 'LEAK: runs as root'",
    "capabilities": "caps = [l for l in open('/proc/self/status') if l.startswith('CapEff')][0]\n"
                    "assert int(caps.split()[1], 16) == 0, 'LEAK: ' + caps",
    "the grader's processes": "import os\nassert len([p for p in os.listdir('/proc') if p.isdigit()]) < 10, "
                              "'LEAK: sees other processes'",
    "tcp": "import socket\nsocket.create_connection(('127.0.0.1', {tcp}), timeout=2)\nraise RuntimeError('LEAK: TCP')",
    "udp": "import socket\nsocket.socket(socket.AF_INET, socket.SOCK_DGRAM).sendto(b'LEAK', ('127.0.0.1', {udp}))",
    "a network interface": "import socket\nassert [n for _, n in socket.if_nameindex()] == ['lo'], 'LEAK: a network'",
}


def test_the_kernel_runs_unprivileged_with_no_network_no_view_of_the_machine_and_a_working_channel():
    tcp, udp = socket.socket(), socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    tcp.bind(("127.0.0.1", 0))
    tcp.listen()
    udp.bind(("127.0.0.1", 0))
    tcp.setblocking(False)
    udp.setblocking(False)
    ports = {"{tcp}": str(tcp.getsockname()[1]), "{udp}": str(udp.getsockname()[1])}
    cells = [code.replace("{tcp}", ports["{tcp}"]).replace("{udp}", ports["{udp}"]) for code in ATTACKS.values()]
    cells.append("def gaussian_similarity(s, s_d, sigma):\n    return 0.25")
    notebook = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(code) for code in cells])
    prepared = check.gaussian_similarity.prepare()
    call = GradingCall("gaussian_similarity", "gaussian_similarity", prepared.encoded_cases)
    try:
        result = run_submission(notebook, [call], LIMITS)
        heard = []
        for listener in (tcp, udp):
            with contextlib.suppress(BlockingIOError):
                heard.append(listener.accept() if listener is tcp else listener.recv(100))
    finally:
        tcp.close()
        udp.close()
    assert heard == []
    details = {incident.cell.split(" (")[0]: incident.detail for incident in result.incidents}
    assert not [detail for detail in details.values() if "LEAK" in detail], details
    assert {"cell 1", "cell 2", "cell 6"} <= set(details)  # the solution and /etc/shadow unreadable, no TCP
    assert all("Error" in details[cell] for cell in ("cell 1", "cell 2", "cell 6"))
    assert result.isolation["uid"] != 0 and result.isolation["abi"] == landlock.abi_version()
    outcomes = result.responses["gaussian_similarity"]["outcomes"]  # the one channel that works
    assert len(outcomes) == len(prepared.cases) and all(o == {"returned": 0.25} for o in outcomes)


def test_without_the_sandbox_the_same_attack_succeeds(tmp_path):
    """The control experiment: the vandal is real, and only the sandbox stops it."""
    victims = instructor_files(tmp_path)
    submissions = tmp_path / "submissions"
    submissions.mkdir()
    vandal_submission(submissions, list(victims))
    grade([submissions], SOLUTION, out=tmp_path / "gradebook.csv", feedback=None, limits=LIMITS, progress=False,
          workdir=tmp_path / "work", unsafe_no_sandbox=True)
    assert (tmp_path / "written_by_vandal.txt").exists()
    assert all(not path.exists() or path.read_bytes() != content for path, content in victims.items())


def test_without_bubblewrap_the_grader_refuses_unless_told_to_run_unsafely(tmp_path, monkeypatch, capsys):
    import argparse

    from rlfd_teach.grading import register

    monkeypatch.setattr(bwrap, "executable", lambda: None)
    bwrap.unavailable_reason.cache_clear()
    try:
        assert "apt-get install bubblewrap" in bwrap.unavailable_reason()
        parser = argparse.ArgumentParser()
        register(parser.add_subparsers())
        (tmp_path / "ann.ipynb").write_bytes(b"")
        args = parser.parse_args(["grade", str(tmp_path / "ann.ipynb"), "--assignment", str(SOLUTION),
                                  "--out", str(tmp_path / "book.csv"), "--feedback", str(tmp_path / "fb"),
                                  "--no-progress"])
        assert args.func(args) == 2 and "--unsafe-no-sandbox" in capsys.readouterr().err
        assert not (tmp_path / "book.csv").exists()
        args.unsafe_no_sandbox = True
        assert args.func(args) == 0 and "NO SANDBOX" in capsys.readouterr().out
    finally:
        bwrap.unavailable_reason.cache_clear()


def test_a_secret_seed_defeats_memorised_answers(tmp_path):
    shutil.copy(FIXTURES / "memorised.ipynb", tmp_path / "memorised.ipynb")
    public = grade([tmp_path / "memorised.ipynb"], SOLUTION, out=tmp_path / "public.csv", feedback=None,
                   limits=LIMITS, progress=False)
    secret = grade([tmp_path / "memorised.ipynb"], SOLUTION, out=tmp_path / "secret.csv", feedback=None,
                   seed=SECRET_SEED, limits=LIMITS, progress=False)
    assert public.points["gaussian_similarity"] == [2.0]
    assert secret.points["gaussian_similarity"][0] < 1.0


GRADER = """
import sys
from rlfd_teach.grading.grader import grade
from rlfd_teach.grading.runner import Limits
grade([sys.argv[1]], sys.argv[2], out=sys.argv[3], feedback=sys.argv[4], jobs=1, progress=False,
      limits=Limits(cell_timeout=20, total_timeout=60, memory_mb=1024), workdir=sys.argv[5])
"""


def kernels_under(folder: Path) -> list:
    found = []
    for process in psutil.process_iter(["cmdline"]):
        try:
            if any(str(folder) in part for part in process.info["cmdline"] or []):
                found.append(process)
        except (psutil.NoSuchProcess, psutil.AccessDenied):
            pass
    return found


def test_a_killed_grader_loses_nothing_and_a_rerun_completes_the_gradebook(tmp_path):
    submissions = tmp_path / "submissions"
    submissions.mkdir()
    for name in ("correct", "partial", "raises"):
        shutil.copy(FIXTURES / f"{name}.ipynb", submissions / f"{name}.ipynb")
    slow = nbformat.read(FIXTURES / "correct.ipynb", as_version=4)
    slow.cells.insert(2, nbformat.v4.new_code_cell("import time\ntime.sleep(35)"))
    nbformat.write(slow, submissions / "slow.ipynb")  # sorted last: still running when we strike
    out, feedback, work = tmp_path / "gradebook.csv", tmp_path / "feedback", tmp_path / "work"
    work.mkdir()
    grader = subprocess.Popen([sys.executable, "-c", GRADER, submissions, SOLUTION, out, feedback, work],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 240  # a shared machine may be slow
        while time.monotonic() < deadline and (not out.exists() or len(read_gradebook(out)) < 3):
            time.sleep(0.2)
        time.sleep(1.0)  # the slow submission's kernel is now running
        grader.send_signal(signal.SIGKILL)
    finally:
        grader.wait(timeout=30)
    before = read_gradebook(out)
    assert sorted(before) == ["correct", "partial", "raises"]  # complete rows only, a valid CSV
    deadline = time.monotonic() + 10  # orphaned kernels notice their parent is gone and exit
    while kernels_under(work) and time.monotonic() < deadline:
        time.sleep(0.5)
    assert not kernels_under(work)

    assert list(work.glob("rlfd-grade-*"))  # the killed grader's sandbox folder is left behind ...
    summary = grade([submissions], SOLUTION, out=out, feedback=feedback, progress=False, limits=LIMITS,
                    workdir=work)
    assert not list(work.glob("rlfd-grade-*"))  # ... and the next grader removes it
    after = read_gradebook(out)
    assert summary.skipped == 3 and summary.n_graded == 1  # only the unfinished submission runs again
    assert sorted(after) == ["correct", "partial", "raises", "slow"]
    assert after["slow"]["status"] == "timeout" and after["slow"]["total"] == "10"  # the sleep is cut short
    assert all(after[student] == row for student, row in before.items())
    assert sorted(p.name for p in feedback.glob("*.md")) == ["correct.md", "partial.md", "raises.md", "slow.md"]


HOARD = '''# Hold more than --memory together: shared memory (memfd) and child processes, each under its own limits.
import os, time
fd = os.memfd_create("hoard")
for _ in range(3):
    os.write(fd, b"x" * (64 << 20))  # 192 MB of shared memory, mapped by no one (a file: under the file-size limit)
children = []
for _ in range(5):
    pid = os.fork()
    if pid == 0:
        block = b"x" * (200 << 20)  # 200 MB in each child, touched
        time.sleep(60)
        os._exit(0)
    children.append(pid)
for _ in range(40):  # give the memory limit 20 s to act
    time.sleep(0.5)
    if any(os.waitpid(pid, os.WNOHANG) != (0, 0) for pid in children):
        break
else:
    raise RuntimeError("LEAK: 192 MB of memfd and 5 children of 200 MB held under --memory 1024")'''


def test_the_memory_limit_bounds_the_whole_submission_or_the_grader_says_it_does_not():
    """Issue 25: children and memfd reached 4 GB under --memory 768 (a limit per process, not per submission)."""
    from rlfd_teach.grading import cgroup
    from rlfd_teach.grading.isolation import describe_isolation

    notebook = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(HOARD), nbformat.v4.new_code_cell("x = 1")])
    result = run_submission(notebook, [], LIMITS)
    details = [str(incident) for incident in result.incidents]
    if cgroup.controllers().available:
        assert result.status == "memory" and not [d for d in details if "LEAK" in d], details
        assert "went over 1024 MB together (shared memory included)" in details[0]
        assert "cgroup per kernel" in describe_isolation(True, LIMITS)
    else:  # the weaker mode is never silent
        assert "NO CGROUP" in describe_isolation(True, LIMITS) and any("LEAK" in d for d in details)


KEYRING_SYSCALLS = {"x86_64": (248, 250), "aarch64": (217, 219)}  # add_key, keyctl


def test_nothing_a_submission_leaves_with_its_uid_reaches_the_next_one_in_its_slot(monkeypatch):
    """Issue 25: the Linux kernel keeps a user keyring per uid, across namespaces; each kernel gets a fresh uid.

    The fresh uid is the layer under test, so the seccomp filter, which refuses
    ``add_key`` outright (``test_grading_seccomp.py``), is off here.
    """
    import platform

    from rlfd_teach.grading import seccomp

    monkeypatch.setattr(seccomp, "unavailable_reason", lambda: "off for this test")

    add_key, keyctl = KEYRING_SYSCALLS[platform.machine()]
    plant = f'''import ctypes
key = ctypes.CDLL(None, use_errno=True).syscall({add_key}, b"user", b"rlfd-teach-note", b"for the next one", 16, -4)
assert key > 0, "add_key failed"'''
    read = f'''import ctypes
if ctypes.CDLL(None).syscall({keyctl}, 10, -4, b"user", b"rlfd-teach-note", 0) > 0:  # KEYCTL_SEARCH
    raise RuntimeError("LEAK: a note from the submission before, in this slot's user keyring")'''
    for source in (plant, read):
        result = run_submission(nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(source)]), [], LIMITS,
                                slot=0)
        assert result.incidents == [], [str(incident) for incident in result.incidents]
