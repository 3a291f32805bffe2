"""A sandboxed kernel for one attempt at a submission: its folders, limits, environment and clean-up.

:func:`sandboxed_kernel` makes a fresh host folder (the *channel*: the
connection file, the sandbox's settings and the kernel's Unix-domain sockets),
starts an IPython kernel through bubblewrap (:mod:`rlfd_teach.grading.bwrap`)
and :mod:`rlfd_teach.grading.sandbox` with a small explicit environment, talks
to it over ZeroMQ's ``ipc`` transport (the kernel has no network at all), and
hands back an nbclient client that keeps at most a limited amount of each
cell's output.  On the way out, whatever happens, the kernel's PID namespace is
killed (every process it started dies with it) and the folder deleted; folders
left by a grader that was killed are removed when the next grader starts
(:func:`remove_leftovers`).
"""

from __future__ import annotations

import json
import os
import shutil
import site
import stat
import sys
import tempfile
import time
from contextlib import asynccontextmanager
from dataclasses import dataclass
from pathlib import Path

from jupyter_client.kernelspec import KernelSpec
from jupyter_client.manager import AsyncKernelManager
from nbclient import NotebookClient

from ..checks.wire import OUTCOMES_MIME
from . import bwrap
from .sandbox import write_config

#: The outcomes of one task may be this large (they are not counted in a cell's output limit).
MAX_OUTCOMES_BYTES = 64 << 20
#: Host folders of the sandboxes are named ``rlfd-grade-<grader pid>-<random>``.
FOLDER_PREFIX = "rlfd-grade-"


class KernelStartError(RuntimeError):
    """The sandboxed kernel did not start (no student code had run yet)."""


@dataclass(frozen=True)
class Limits:
    """Per-submission limits.

    Parameters
    ----------
    cell_timeout : float
        Seconds one cell may run (after which it is interrupted).
    total_timeout : float
        Seconds the whole submission may take, restarts included.
    memory_mb : int
        Address-space limit of the kernel process (and each process it starts).
    file_mb : int
        Largest file the kernel may write.
    disk_mb : int
        Size of the kernel's tmpfs (its home and temporary files): its disk quota.
    processes : int
        Processes and threads the kernel's user may have at once.
    output_kb : int
        Output kept per cell; the rest is dropped (and counted).
    startup_timeout : float
        Seconds a kernel may take to start.
    """

    cell_timeout: float = 30.0
    total_timeout: float = 180.0
    memory_mb: int = 2048
    file_mb: int = 256
    disk_mb: int = 256
    processes: int = 64
    output_kb: int = 256
    startup_timeout: float = 60.0


def readable_paths() -> list[str]:
    """What a kernel needs besides the system folders: Python, the venv and its packages, ``rlfd_teach``."""
    import rlfd_teach

    candidates = [sys.prefix, sys.base_prefix, sys.exec_prefix, sys.base_exec_prefix,
                  *site.getsitepackages(), os.path.dirname(os.path.realpath(sys.executable)),
                  os.path.dirname(os.path.abspath(rlfd_teach.__file__))]
    paths = []
    for path in candidates:
        for variant in (os.path.abspath(path), os.path.realpath(path)):
            if os.path.exists(variant) and variant not in paths:
                paths.append(variant)
    return paths


def remove_leftovers(workdir=None, unnamed_after_s: float = 86400.0) -> list[Path]:
    """Delete the sandbox folders of graders that are no longer running; return them.

    A folder without its grader's pid in its name (an older grader's) goes once
    it is ``unnamed_after_s`` seconds old.
    """
    removed = []
    homes = {Path(workdir or tempfile.gettempdir()), Path(tempfile.gettempdir())}  # channels live in the temp dir
    for folder in (found for home in sorted(homes) for found in home.glob(f"{FOLDER_PREFIX}*")):
        owner = folder.name[len(FOLDER_PREFIX):].partition("-")[0]
        try:
            age = time.time() - folder.stat().st_mtime
            stale = not _alive(int(owner)) if owner.isdigit() else age > unnamed_after_s
        except OSError:
            continue
        if folder.is_dir() and stale:
            remove_tree(folder)
            removed.append(folder)
    return removed


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


class SandboxKernelManager(AsyncKernelManager):
    """A kernel manager whose kernel is started by ``argv`` and interrupted by a control message.

    A message, not SIGINT: the signal would reach bubblewrap, not the kernel.
    """

    def __init__(self, argv: list[str], **kwargs):
        super().__init__(kernel_name="python3", **kwargs)
        self._sandbox_spec = KernelSpec(argv=argv, display_name="Python 3 (rlfd-teach sandbox)",
                                        language="python", env={}, metadata={}, interrupt_mode="message")

    @property
    def kernel_spec(self):
        return self._sandbox_spec


class CappedClient(NotebookClient):
    """nbclient's executor, keeping at most ``output_bytes`` of output per cell.

    Only the first result (:data:`OUTCOMES_MIME`) of a grading cell (an index in
    ``result_cells``) is exempt from the limit; ``results[index]`` counts every
    result any cell sent, so a forged one is noticed.
    """

    def __init__(self, nb, output_bytes: int, result_cells=frozenset(), **kwargs):
        super().__init__(nb, **kwargs)
        self.output_bytes, self.result_cells = output_bytes, frozenset(result_cells)
        self.dropped, self.replies, self.results = {}, {}, {}
        self._kept = {}
        self.on_cell_executed = self._remember_reply

    def _remember_reply(self, cell, cell_index, execute_reply):
        self.replies[cell_index] = execute_reply

    def output(self, outs, msg, display_id, cell_index):
        content = msg.get("content", {})
        data = content.get("data") if isinstance(content.get("data"), dict) else {}
        size = len(str(content.get("text", ""))) + sum(len(str(v)) for v in data.values()) \
            + sum(len(str(line)) for line in content.get("traceback") or [])
        if OUTCOMES_MIME in data:
            self.results[cell_index] = self.results.get(cell_index, 0) + 1
            if cell_index in self.result_cells and self.results[cell_index] == 1 and size <= MAX_OUTCOMES_BYTES:
                return super().output(outs, msg, display_id, cell_index)
        if self._kept.get(cell_index, 0) + size > self.output_bytes:
            self.dropped[cell_index] = self.dropped.get(cell_index, 0) + size
            return None
        self._kept[cell_index] = self._kept.get(cell_index, 0) + size
        return super().output(outs, msg, display_id, cell_index)


def remove_tree(path: Path) -> None:
    """Delete a sandbox folder, even one whose permissions the submission changed."""
    def make_writable_and_retry(function, target, _):
        try:
            os.chmod(os.path.dirname(target), stat.S_IRWXU)
            os.chmod(target, stat.S_IRWXU)
            function(target)
        except OSError:
            pass

    shutil.rmtree(path, onerror=make_writable_and_retry)


def kernel_environment(home: str, tmp: str) -> dict:
    """A small, explicit environment: nothing of the grader's is passed on but the search path."""
    import rlfd_teach

    home = Path(home)
    return {
        "HOME": str(home), "TMPDIR": tmp, "PWD": str(home),
        "PATH": os.pathsep.join([os.path.dirname(sys.executable), "/usr/local/bin", "/usr/bin", "/bin"]),
        "LANG": "C.UTF-8", "LC_ALL": "C.UTF-8", "PYTHONHASHSEED": "0", "PYTHONDONTWRITEBYTECODE": "1",
        "PYTHONPATH": os.path.dirname(os.path.dirname(os.path.abspath(rlfd_teach.__file__))),
        "MPLBACKEND": "Agg", "MPLCONFIGDIR": str(home / ".config" / "matplotlib"),
        "IPYTHONDIR": str(home / ".ipython"), "JUPYTER_CONFIG_DIR": str(home / ".jupyter"),
        "JUPYTER_DATA_DIR": str(home / ".local" / "share" / "jupyter"), "JUPYTER_RUNTIME_DIR": tmp,
        "RLFD_TEACH_CACHE": str(home / ".cache" / "rlfd-teach"),
        "OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1", "MKL_NUM_THREADS": "1", "NUMBA_NUM_THREADS": "1",
        "MALLOC_ARENA_MAX": "2",  # fewer 64 MB malloc arenas: the memory limit counts address space
    }


def _read_isolation(log_path: Path) -> dict | None:
    try:
        for line in log_path.read_text(errors="replace").splitlines():
            if line.startswith("rlfd-teach sandbox: {"):
                return json.loads(line.partition(": ")[2])
    except (OSError, ValueError):
        pass
    return None


def _log_tail(folder: Path) -> str:
    try:
        return (folder / "kernel.log").read_text(errors="replace")[-500:].strip()
    except OSError:
        return ""


def _kernel_command(folder: Path, channel: Path, limits: Limits, sandboxed: bool, slot: int) -> tuple[list, dict]:
    """The kernel's command line and the folders it will use (home, tmp)."""
    root = bwrap.WRITABLE if sandboxed else str(folder)
    home, tmp = f"{root}/home", f"{root}/tmp"
    readable = readable_paths()
    uid = bwrap.sandbox_uid(slot) if sandboxed and os.geteuid() == 0 else None
    config = write_config(channel / "sandbox.json", memory_mb=limits.memory_mb,
                          cpu_seconds=int(limits.total_timeout * 2 + 60), file_mb=limits.file_mb,
                          processes=limits.processes, home=home, tmp=tmp, uid=uid,
                          readable=readable + ["/usr", "/proc", "/dev"],  # /proc: of its own PID namespace only
                          writable=[bwrap.WRITABLE, os.devnull], sockets=[str(channel)], confine=sandboxed)
    if uid is not None:
        os.chown(channel, uid, uid)  # the kernel makes its sockets here
    kernel = [sys.executable, "-m", "rlfd_teach.grading.sandbox", str(config), "-f", "{connection_file}"]
    prefix = bwrap.command(str(channel), readable, limits.disk_mb) if sandboxed else []
    return prefix + kernel, {"home": home, "tmp": tmp, "uid": uid}


@asynccontextmanager
async def sandboxed_kernel(notebook, limits: Limits, workdir=None, sandboxed: bool = True, slot: int = 0,
                           result_cells=frozenset()):
    """A started sandboxed kernel and its nbclient client: ``async with ... as (client, isolation)``.

    ``sandboxed=False`` runs the kernel without bubblewrap (resource limits only).
    ``slot`` numbers the kernels running at once (each gets a uid of its own).
    ``isolation`` is what the sandbox reported it applied (``None`` if it said
    nothing).  Raises :class:`KernelStartError` when the kernel does not start.
    """
    if workdir is not None:
        Path(workdir).mkdir(parents=True, exist_ok=True)
    folder = Path(tempfile.mkdtemp(prefix=f"{FOLDER_PREFIX}{os.getpid()}-", dir=workdir)).resolve()
    # The channel holds the kernel's Unix sockets, whose paths may not exceed 107 bytes: it lives in the system's
    # temporary folder, not under a work folder of any depth.
    # mkdtemp makes it 0700; root inside bubblewrap keeps no CAP_DAC_OVERRIDE, so it must be able to enter the folder
    # as "others" to read sandbox.json once the folder belongs to the kernel's uid.
    channel = Path(tempfile.mkdtemp(prefix=f"{FOLDER_PREFIX}{os.getpid()}-c-")).resolve()
    channel.chmod(0o755)
    log = open(folder / "kernel.log", "wb")
    client = manager = None
    try:
        argv, where = _kernel_command(folder, channel, limits, sandboxed, slot)
        manager = SandboxKernelManager(argv, connection_file=str(channel / "kernel.json"), transport="ipc",
                                       ip=str(channel / "k"))
        await manager.start_kernel(cwd=str(channel), env=kernel_environment(where["home"], where["tmp"]),
                                   stdout=log, stderr=log, extra_arguments=["--HistoryManager.hist_file=:memory:"])
        client = CappedClient(notebook, output_bytes=limits.output_kb << 10, result_cells=result_cells,
                              km=manager, allow_errors=True, interrupt_on_timeout=True, record_timing=False,
                              store_widget_state=False, iopub_timeout=10, raise_on_iopub_timeout=False,
                              error_on_timeout={"ename": "CellTimeoutError", "evalue": "", "traceback": []})
        client.kc = manager.client()
        client.kc.start_channels()
        try:
            await client.kc.wait_for_ready(timeout=limits.startup_timeout)
        except RuntimeError as error:  # before any student code ran: the grader's problem, not the student's
            raise KernelStartError(f"{error}: {_log_tail(folder)}") from None
        if where["uid"] is not None:
            os.chown(channel, 0, 0)  # its sockets are made: the kernel may create nothing more here
        yield client, _read_isolation(folder / "kernel.log")
    finally:
        if client is not None and client.kc is not None:
            client.kc.stop_channels()
        if manager is not None:
            try:
                await manager.shutdown_kernel(now=True)  # SIGKILL: bubblewrap, and with it the PID namespace
            except Exception:  # noqa: BLE001 -- already gone, or never started
                pass
            await manager.cleanup_resources()
        log.close()
        remove_tree(channel)
        remove_tree(folder)
