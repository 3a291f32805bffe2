"""A cgroup per kernel: memory (shared memory included), processes and a fair share of CPU for a whole submission.

``setrlimit`` bounds each process by itself: a submission that starts children,
or keeps its data in ``memfd`` or the sandbox's tmpfs, could use many times
``--memory`` (issue 25 measured 4 GB under ``--memory 768``).  A cgroup bounds
everything the kernel and its descendants hold: their anonymous memory, the
page cache and shared memory they fill (``memfd``, tmpfs, ``/dev/shm``), and the
number of their processes and threads; and each kernel gets the same CPU weight,
so a submission running many threads cannot starve its neighbour.

:func:`controllers` finds what this machine lets the grader use, in this order:

* **cgroup v2**, where the grader's own cgroup delegates the ``memory`` and
  ``pids`` controllers to its children (``cgroup.subtree_control``, as systemd's
  ``Delegate=yes`` does): one child per kernel with ``memory.max``,
  ``memory.swap.max = 0``, ``pids.max`` and ``cpu.weight``;
* **cgroup v1**, where the ``memory`` and ``pids`` hierarchies are mounted and
  writable (usually as root): one child in each, with ``memory.limit_in_bytes``
  (and ``memory.memsw.limit_in_bytes``, no swap), ``pids.max`` and, where the
  ``cpu`` hierarchy is there too, ``cpu.shares``;
* **neither**: the weaker mode.  Each process is still bounded (address space,
  the process count of its own uid), not the submission as a whole; the grader
  says so in its isolation line and warns at start (never silently).

The kernel enters its cgroup before it is started: the grader runs it through
``/bin/sh -c 'echo $$ > .../cgroup.procs; exec bwrap ...'`` (:meth:`KernelCgroup.command`),
so every process of the submission is born inside.  When a process goes over
the memory limit, the Linux OOM killer ends it (or the kernel), and
:meth:`KernelCgroup.oom_kills` tells the runner, which records ``memory``.
"""

from __future__ import annotations

import asyncio
import contextlib
import functools
import os
import shlex
import time
from dataclasses import dataclass
from pathlib import Path

#: Kernel cgroups are named ``rlfd-grade-<grader pid>-<number>``.
PREFIX = "rlfd-grade-"
_V2, _V1 = "cgroup v2", "cgroup v1"
_counter = iter(range(1, 1 << 62))


@dataclass(frozen=True)
class Controllers:
    """Where this grader may make kernel cgroups: ``mode`` and a folder per controller (``reason`` when none)."""

    mode: str = ""
    folders: tuple[tuple[str, str], ...] = ()  # (controller, the grader's own cgroup folder)
    reason: str = ""

    @property
    def available(self) -> bool:
        """Whether kernels get a cgroup here."""
        return bool(self.mode)

    def describe(self) -> str:
        """A few words for the isolation line."""
        if self.available:
            return f"a {self.mode} cgroup per kernel (memory with shared memory, processes, CPU weight)"
        return f"NO CGROUP ({self.reason}): memory and processes are bounded per process, not per submission"


def _mounts() -> list[tuple[str, str, set[str]]]:
    """``(mount point, file system type, super options)`` of every cgroup mount."""
    found = []
    try:
        lines = Path("/proc/self/mountinfo").read_text().splitlines()
    except OSError:
        return found
    for line in lines:
        left, _, right = line.partition(" - ")
        fields, tail = left.split(), right.split()
        if len(fields) >= 5 and len(tail) >= 3 and tail[0] in ("cgroup", "cgroup2"):
            found.append((fields[4], tail[0], set(tail[2].split(","))))
    return found


def _own_cgroups() -> dict[str, str]:
    """The grader's own cgroup path per v1 controller, and ``""`` for v2 (``/proc/self/cgroup``)."""
    own = {}
    try:
        lines = Path("/proc/self/cgroup").read_text().splitlines()
    except OSError:
        return own
    for line in lines:
        _, names, path = line.split(":", 2)
        for name in names.split(",") if names else [""]:
            own[name] = path
    return own


def _writable(folder: Path) -> bool:
    return folder.is_dir() and os.access(folder, os.W_OK)


def _v2(mounts, own) -> Controllers | None:
    for point, kind, _ in mounts:
        if kind == "cgroup2" and "" in own:
            folder = Path(point) / own[""].lstrip("/")
            try:
                delegated = set((folder / "cgroup.subtree_control").read_text().split())
            except OSError:
                continue
            if {"memory", "pids"} <= delegated and _writable(folder):
                return Controllers(_V2, (("unified", str(folder)),))
    return None


def _v1(mounts, own) -> Controllers | None:
    folders = {}
    for point, kind, options in mounts:
        for name in ("memory", "pids", "cpu"):
            if kind == "cgroup" and name in options and name in own:
                folder = Path(point) / own[name].lstrip("/")
                if _writable(folder):
                    folders[name] = str(folder)
    if {"memory", "pids"} <= set(folders):
        return Controllers(_V1, tuple(sorted(folders.items())))
    return None


@functools.cache
def controllers() -> Controllers:
    """What this machine lets the grader use (cached): cgroup v2, v1, or the reason for neither."""
    mounts, own = _mounts(), _own_cgroups()
    found = _v2(mounts, own) or _v1(mounts, own)
    if found is not None:
        return found
    if not mounts:
        return Controllers(reason="no cgroup file system is mounted")
    return Controllers(reason="the grader may not make cgroups with the memory and pids controllers here (run it "
                              "as root, or in a cgroup v2 subtree delegated to it, e.g. systemd-run --scope -p "
                              "Delegate=yes)")


class KernelCgroup:
    """The cgroup(s) of one kernel: made with its limits, entered by its command, removed at the end."""

    def __init__(self, found: Controllers, memory_bytes: int, processes: int):
        self.mode = found.mode
        name = f"{PREFIX}{os.getpid()}-{next(_counter)}"
        self.folders = {controller: Path(base) / name for controller, base in found.folders}
        for folder in self.folders.values():
            folder.mkdir()
        try:
            self._limit(memory_bytes, processes)
        except OSError:
            self._remove_empty()  # nothing has entered it yet
            raise

    def _limit(self, memory_bytes: int, processes: int) -> None:
        if self.mode == _V2:
            folder = self.folders["unified"]
            settings = [("memory.max", memory_bytes), ("memory.swap.max", 0), ("pids.max", processes),
                        ("cpu.weight", 100)]
            for file, value in settings:
                if (folder / file).exists() or file in ("memory.max", "pids.max"):
                    (folder / file).write_text(str(value))
            return
        memory = self.folders["memory"]
        (memory / "memory.limit_in_bytes").write_text(str(memory_bytes))
        if (memory / "memory.memsw.limit_in_bytes").exists():  # swap accounting: no swap either
            (memory / "memory.memsw.limit_in_bytes").write_text(str(memory_bytes))
        (self.folders["pids"] / "pids.max").write_text(str(processes))
        if "cpu" in self.folders:
            (self.folders["cpu"] / "cpu.shares").write_text("1024")

    def command(self, argv: list[str]) -> list[str]:
        """``argv`` run from inside this cgroup: the shell enters it, then becomes ``argv``."""
        enter = " && ".join(f"echo $$ > {shlex.quote(str(folder / 'cgroup.procs'))}"
                            for folder in self.folders.values())
        return ["/bin/sh", "-c", f'{enter} && exec "$@"', "rlfd-cgroup", *argv]

    def oom_kills(self) -> int:
        """How many of the kernel's processes the OOM killer has ended so far."""
        file = (self.folders["unified"] / "memory.events" if self.mode == _V2
                else self.folders["memory"] / "memory.oom_control")
        try:
            for line in file.read_text().splitlines():
                key, _, value = line.partition(" ")
                if key == "oom_kill":
                    return int(value)
            if self.mode == _V1:  # older kernels: no count, but the limit was hit
                return int((self.folders["memory"] / "memory.failcnt").read_text() != "0\n")
        except (OSError, ValueError):
            pass
        return 0

    def _remove_empty(self) -> bool:
        """Try once to remove each folder (only an empty cgroup can be); whether all are gone."""
        for folder in self.folders.values():
            try:
                folder.rmdir()
            except FileNotFoundError:
                pass
            except OSError:
                return False
        return True

    async def remove(self, wait_s: float = 5.0) -> None:
        """End what is left of the kernel, then remove the cgroup(s), waiting up to ``wait_s`` for them to empty.

        On cgroup v2 every process still inside is killed at once (``cgroup.kill``);
        the wait never blocks the event loop, so the other kernels' clean-up
        (after Ctrl-C, say) goes on meanwhile.
        """
        if self.mode == _V2:
            with contextlib.suppress(OSError):  # cgroup.kill exists from Linux 5.14 on
                (self.folders["unified"] / "cgroup.kill").write_text("1")
        deadline = time.monotonic() + wait_s
        while not self._remove_empty() and time.monotonic() < deadline:
            await asyncio.sleep(0.05)


def remove_leftovers(alive) -> list[Path]:
    """Remove the empty kernel cgroups of graders no longer running (``alive(pid)`` says which are); return them."""
    removed = []
    found = controllers()
    for _, base in found.folders:
        for folder in Path(base).glob(f"{PREFIX}*"):
            owner = folder.name[len(PREFIX):].partition("-")[0]
            if owner.isdigit() and not alive(int(owner)):
                try:
                    folder.rmdir()  # only an empty cgroup can be removed: nothing of a live kernel is touched
                    removed.append(folder)
                except OSError:
                    pass
    return removed
