"""A sandboxed kernel for one attempt at a submission: its folders, limits, environment and clean-up.

:func:`sandboxed_kernel` makes a fresh host folder (the *channel*: the
connection file, the sandbox's settings and the kernel's Unix-domain sockets)
and, where the machine allows, a cgroup (:mod:`rlfd_teach.grading.cgroup`);
starts an IPython kernel in that cgroup, through bubblewrap
(:mod:`rlfd_teach.grading.bwrap`) and :mod:`rlfd_teach.grading.sandbox`, with a
small explicit environment; talks to it over ZeroMQ's ``ipc`` transport (the
kernel has no network at all); and hands back a :class:`Kernel`: an nbclient
client that keeps at most a limited amount of each cell's output, and the
client of the grader's agent (:mod:`rlfd_teach.grading.agent`).  No message
from the kernel is decoded whole before it is bounded: ZeroMQ itself refuses
any message longer than :data:`MAX_MESSAGE_BYTES` (it drops the connection,
which :meth:`CappedClient.oversized` notices, and the kernel is then stopped),
and at most :data:`QUEUED_MESSAGES` wait on each channel.  On the way out,
whatever happens, the kernel's PID namespace is killed (every process it
started dies with it), and its cgroup and folders are removed; those left by a
grader that was killed are removed when the next grader starts
(:func:`remove_leftovers`).
"""

from __future__ import annotations

import asyncio
import json
import os
import shutil
import site
import stat
import sys
import tempfile
import time
import warnings
from contextlib import asynccontextmanager
from dataclasses import dataclass
from pathlib import Path

import zmq
from jupyter_client.kernelspec import KernelSpec
from jupyter_client.manager import AsyncKernelManager
from nbclient import NotebookClient
from nbformat import NotebookNode

from ..checks.wire import OUTCOMES_MIME
from . import bwrap, cgroup, font_list, seccomp
from .agent import AgentClient
from .sandbox import write_config

#: The longest message a kernel may send the grader (ZeroMQ refuses longer ones before they are read).
MAX_MESSAGE_BYTES = 32 << 20
#: The most messages waiting to be read on one channel (ZeroMQ drops the rest).
QUEUED_MESSAGES = 4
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

    Only real folders (``lstat``: never a symbolic link) owned by this user (or,
    for a root grader, by a kernel's uid: :func:`_owned`) are touched: the
    temporary folder is everyone's, and a link planted there must not make the
    grader act on what it points to.  A folder without its grader's
    pid in its name (an older grader's) goes once it is ``unnamed_after_s``
    seconds old.
    """
    removed = []
    homes = {Path(workdir or tempfile.gettempdir()), Path(tempfile.gettempdir())}  # channels live in the temp dir
    for folder in (found for home in sorted(homes) for found in home.glob(f"{FOLDER_PREFIX}*")):
        owner = folder.name[len(FOLDER_PREFIX):].partition("-")[0]
        try:
            info = os.lstat(folder)
        except OSError:
            continue
        if not (stat.S_ISDIR(info.st_mode) and _owned(info.st_uid)):
            continue
        stale = not _alive(int(owner)) if owner.isdigit() else time.time() - info.st_mtime > unnamed_after_s
        if stale:
            remove_tree(folder)
            removed.append(folder)
    return removed + cgroup.remove_leftovers(_alive)


def _owned(uid: int) -> bool:
    """Whether a folder of ``uid`` is this grader's: its own user's, or (as root) a kernel's sandbox uid.

    A root grader gives each kernel's channel folder to the kernel's uid until its sockets are made, so a
    grader killed meanwhile leaves one owned by a uid of :func:`~rlfd_teach.grading.bwrap.sandbox_uid`'s range.
    """
    return uid == os.geteuid() or (os.geteuid() == 0 and uid >= bwrap.UID_BASE)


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
        """The sandbox's kernel spec (its command line), not one found on disk."""
        return self._sandbox_spec


class CappedClient(NotebookClient):
    """nbclient's executor, keeping at most ``output_bytes`` of output per cell.

    ``results[index]`` counts the outputs of cell ``index`` on the old result
    channel (:data:`OUTCOMES_MIME`): the grader no longer listens there, so any
    is a forgery.
    """

    def __init__(self, nb, output_bytes: int, **kwargs):
        super().__init__(nb, **kwargs)
        self.output_bytes = output_bytes
        self.dropped, self.replies, self.results = {}, {}, {}
        self._kept = {}
        self._monitors = []
        self.on_cell_executed = self._remember_reply

    def watch_connections(self) -> None:
        """Start noticing ZeroMQ dropping a channel (as it does for a message over :data:`MAX_MESSAGE_BYTES`)."""
        context = zmq.Context.shadow(self.kc.context.underlying)
        for channel in (self.kc.shell_channel, self.kc.iopub_channel, self.kc.stdin_channel,
                        self.kc.control_channel):
            address = f"inproc://rlfd-monitor-{id(self)}-{len(self._monitors)}"
            channel.socket.monitor(address, zmq.EVENT_DISCONNECTED)
            monitor = context.socket(zmq.PAIR)
            monitor.connect(address)
            self._monitors.append(monitor)

    def oversized(self) -> bool:
        """Whether a channel was dropped since the last call: the kernel sent a message too long to read."""
        dropped = False
        for monitor in self._monitors:
            while True:
                try:
                    monitor.recv_multipart(zmq.NOBLOCK)
                except zmq.Again:
                    break
                dropped = True
        return dropped

    def stop_watching(self) -> None:
        """Close the monitors."""
        for monitor in self._monitors:
            monitor.close(linger=0)
        self._monitors = []

    def _remember_reply(self, cell, cell_index, execute_reply):
        self.replies[cell_index] = execute_reply

    def output(self, outs, msg, display_id, cell_index):
        """Keep ``msg``'s output unless the cell's limit is reached (then count it as dropped)."""
        content = msg.get("content", {})
        data = content.get("data") if isinstance(content.get("data"), dict) else {}
        size = len(str(content.get("text", ""))) + sum(len(str(v)) for v in data.values()) \
            + sum(len(str(line)) for line in content.get("traceback") or [])
        if OUTCOMES_MIME in data:
            self.results[cell_index] = self.results.get(cell_index, 0) + 1
        if self._kept.get(cell_index, 0) + size > self.output_bytes:
            self.dropped[cell_index] = self.dropped.get(cell_index, 0) + size
            return None
        self._kept[cell_index] = self._kept.get(cell_index, 0) + size
        return super().output(outs, msg, display_id, cell_index)


def _real_folder_inside(path: str, root: str) -> bool:
    """Whether ``path`` is a folder, not a link to one (``lstat``), and lies in ``root``."""
    try:
        is_folder = stat.S_ISDIR(os.lstat(path).st_mode)
    except OSError:
        return False
    return is_folder and os.path.commonpath([os.path.abspath(path), root]) == root


def remove_tree(path: Path) -> None:
    """Delete a sandbox folder, even one whose permissions the submission changed; never through a link.

    Nothing happens when ``path`` itself is a symbolic link, and only real
    folders inside it are ever made writable again (``chmod`` follows links).
    """
    root = os.path.abspath(path)
    if not _real_folder_inside(root, root):
        return

    def make_writable_and_retry(function, target, _):
        try:
            for folder in (os.path.dirname(target), target):
                if _real_folder_inside(folder, root):
                    os.chmod(folder, stat.S_IRWXU)
            function(target)
        except OSError:
            pass

    shutil.rmtree(root, onerror=make_writable_and_retry)


def matplotlib_folder(home) -> str:
    """The kernel's ``MPLCONFIGDIR``, in its home: where its copy of the grader's font list goes."""
    return str(Path(home) / ".config" / "matplotlib")


def kernel_environment(home: str, tmp: str) -> dict:
    """A small, explicit environment: nothing of the grader's is passed on but the search path."""
    import rlfd_teach

    home = Path(home)
    return {
        "HOME": str(home), "TMPDIR": tmp, "PWD": str(home),
        "PATH": os.pathsep.join([os.path.dirname(sys.executable), "/usr/local/bin", "/usr/bin", "/bin"]),
        "LANG": "C.UTF-8", "LC_ALL": "C.UTF-8", "PYTHONHASHSEED": "0", "PYTHONDONTWRITEBYTECODE": "1",
        "PYTHONPATH": os.path.dirname(os.path.dirname(os.path.abspath(rlfd_teach.__file__))),
        "MPLBACKEND": "Agg", "MPLCONFIGDIR": matplotlib_folder(home),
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


def _kernel_command(folder: Path, channel: Path, limits: Limits, sandboxed: bool, slot: int,
                    seccomp_fd: int | None = None) -> tuple[list, dict]:
    """The kernel's command line and the folders it will use (home, tmp); bubblewrap reads ``seccomp_fd``."""
    root = bwrap.WRITABLE if sandboxed else str(folder)
    home, tmp = f"{root}/home", f"{root}/tmp"
    readable = readable_paths()
    uid = bwrap.sandbox_uid(slot) if sandboxed and os.geteuid() == 0 else None
    fonts = font_list.font_list()
    if fonts is not None:  # read by the kernel before it starts, like sandbox.json
        (channel / fonts[0]).write_bytes(fonts[1])
        fonts = (str(channel / fonts[0]), f"{matplotlib_folder(home)}/{fonts[0]}")
    config = write_config(channel / "sandbox.json", memory_mb=limits.memory_mb,
                          cpu_seconds=int(limits.total_timeout * 2 + 60), file_mb=limits.file_mb,
                          processes=limits.processes, home=home, tmp=tmp, uid=uid,
                          readable=readable + ["/usr", "/proc", "/dev"],  # /proc: of its own PID namespace only
                          writable=[bwrap.WRITABLE, os.devnull], sockets=[str(channel)], confine=sandboxed,
                          seccomp_filter=seccomp_fd is not None if sandboxed else seccomp.unavailable_reason() is None,
                          font_list=fonts)
    if uid is not None:
        os.chown(channel, uid, uid)  # the kernel makes its sockets here
    kernel = [sys.executable, "-m", "rlfd_teach.grading.sandbox", str(config), "-f", "{connection_file}"]
    prefix = bwrap.command(str(channel), readable, limits.disk_mb, seccomp_fd) if sandboxed else []
    return prefix + kernel, {"home": home, "tmp": tmp, "uid": uid}


@dataclass
class Kernel:
    """A started kernel: its nbclient ``client``, its ``agent``, its cgroup (or ``None``) and ``isolation``.

    ``isolation`` is what the sandbox reported it applied (``None`` if it said nothing).
    """

    client: CappedClient
    agent: AgentClient
    cgroup: cgroup.KernelCgroup | None
    isolation: dict | None
    cpu_s: float | None = None  # CPU seconds its processes used, read just before they were killed

    def cpu_seconds(self) -> float | None:
        """CPU seconds the kernel's processes have used so far (their reaped children too); None without a cgroup.

        Read from ``/proc/<pid>/stat`` of every process in the kernel's cgroup: the
        one place that lists them all, since the kernel lives in a PID namespace
        of its own and dies with it, unreaped by the grader.
        """
        if self.cgroup is None:
            return None
        ticks = 0
        try:
            pids = (next(iter(self.cgroup.folders.values())) / "cgroup.procs").read_text().split()
        except OSError:
            return None
        for pid in pids:
            try:
                fields = Path(f"/proc/{pid}/stat").read_text().rpartition(")")[2].split()
            except OSError:
                continue  # gone meanwhile
            ticks += sum(int(value) for value in fields[11:15])  # utime, stime, cutime, cstime
        return ticks / os.sysconf("SC_CLK_TCK")


async def shell_reply(client, msg_id: str, timeout: float) -> dict | None:
    """The kernel's reply on the shell channel to the request ``msg_id`` within ``timeout`` s, or None."""
    deadline = time.monotonic() + timeout
    while (remaining := deadline - time.monotonic()) > 0:
        try:
            reply = await client.get_shell_msg(timeout=remaining)
        except Exception:  # noqa: BLE001 -- queue.Empty on timeout
            return None
        if reply.get("parent_header", {}).get("msg_id") == msg_id:
            return reply
    return None


@asynccontextmanager
async def sandboxed_kernel(notebook, limits: Limits, workdir=None, sandboxed: bool = True, slot: int = 0):
    """A started sandboxed kernel: ``async with sandboxed_kernel(...) as kernel`` (a :class:`Kernel`).

    ``notebook`` may be ``None`` when the kernel is started before its notebook
    is known (:mod:`rlfd_teach.grading.pool`: set ``kernel.client.nb`` then).

    ``sandboxed=False`` runs the kernel without bubblewrap (resource limits only).
    ``slot`` numbers the kernels running at once (each gets a uid of its own,
    and a fresh one each time).  Where the machine allows, the kernel and all it
    starts live in a cgroup of their own (:mod:`rlfd_teach.grading.cgroup`).
    Raises :class:`KernelStartError` when the kernel does not start.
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
    client = manager = agent = group = kernel = calls = None
    try:
        calls = seccomp.program_fd() if sandboxed and seccomp.unavailable_reason() is None else None  # for bwrap
        argv, where = _kernel_command(folder, channel, limits, sandboxed, slot, calls)
        if cgroup.controllers().available:
            group = cgroup.KernelCgroup(cgroup.controllers(), limits.memory_mb << 20, limits.processes)
            argv = group.command(argv)
        else:  # the weaker mode, said out loud (once per process, on stderr)
            warnings.warn(f"rlfd-teach grade: {cgroup.controllers().describe()}", RuntimeWarning, stacklevel=1)
        if seccomp.unavailable_reason() is not None:  # the same
            warnings.warn(f"rlfd-teach grade: {seccomp.describe()}", RuntimeWarning, stacklevel=1)
        manager = SandboxKernelManager(argv, connection_file=str(channel / "kernel.json"), transport="ipc",
                                       ip=str(channel / "k"))
        manager.context.setsockopt(zmq.MAXMSGSIZE, MAX_MESSAGE_BYTES)  # every socket of this kernel's
        manager.context.setsockopt(zmq.RCVHWM, QUEUED_MESSAGES)
        await manager.start_kernel(cwd=str(channel), env=kernel_environment(where["home"], where["tmp"]),
                                   stdout=log, stderr=log, extra_arguments=["--HistoryManager.hist_file=:memory:"],
                                   pass_fds=() if calls is None else (calls,))
        client = CappedClient(notebook or NotebookNode(cells=[], metadata={}), output_bytes=limits.output_kb << 10,
                              km=manager, allow_errors=True,
                              interrupt_on_timeout=True, record_timing=False,
                              store_widget_state=False, iopub_timeout=10, raise_on_iopub_timeout=False,
                              error_on_timeout={"ename": "CellTimeoutError", "evalue": "", "traceback": []})
        client.kc = manager.client(context=manager.context)  # its limits, not a context of its own
        client.kc.start_channels()
        try:  # before any student code ran: the grader's problem, not the student's
            await client.kc.wait_for_ready(timeout=limits.startup_timeout)
            agent = await AgentClient.connect(str(channel), limits.startup_timeout)
        except (RuntimeError, OSError, asyncio.TimeoutError, asyncio.IncompleteReadError) as error:
            raise KernelStartError(f"{type(error).__name__}: {error}: {_log_tail(folder)}") from None
        client.watch_connections()
        if where["uid"] is not None:
            os.chown(channel, 0, 0)  # its sockets are made: the kernel may create nothing more here
        kernel = Kernel(client, agent, group, _read_isolation(folder / "kernel.log"))
        yield kernel
    finally:
        if kernel is not None:
            kernel.cpu_s = kernel.cpu_seconds()
        if agent is not None:
            await agent.close()
        if client is not None:
            client.stop_watching()
        if client is not None and client.kc is not None:
            client.kc.stop_channels()
        if manager is not None:
            try:
                await manager.shutdown_kernel(now=True)  # SIGKILL: bubblewrap, and with it the PID namespace
            except Exception:  # noqa: BLE001 -- already gone, or never started
                pass
            await manager.cleanup_resources()
        log.close()
        if calls is not None:
            os.close(calls)
        if group is not None:
            await group.remove()
        remove_tree(channel)
        remove_tree(folder)
