"""Bubblewrap: the namespaces, file-system view and disk quota of one submission's kernel.

Debian's ``bubblewrap`` (``/usr/bin/bwrap``, version ≥ 0.8 for ``--size``) puts
the kernel in

* its own **network** namespace: no interface but its own loopback, so no TCP,
  UDP or raw packet reaches this machine or any other; the grader talks to the
  kernel over Unix-domain sockets in the *channel* folder, the one host folder
  bound writable into the view;
* its own **PID** namespace, with ``--die-with-parent``: every process the
  kernel starts (``setsid``, double forks included) dies with it, and it sees
  no process outside;
* its own mount, IPC, UTS and cgroup namespaces and a **file-system view** that
  holds only the Linux system folders (``/usr`` and its ``/lib*``, ``/bin``
  links), the Python installation, the venv, the ``rlfd_teach`` package (all
  read-only), ``/proc`` of its own PID namespace, a minimal ``/dev``, the channel
  folder, and a size-limited tmpfs at :data:`WRITABLE` (the **disk quota**) for
  its home and temporary files.  No ``/etc`` (so no ``/etc/shadow``), no other
  student's file, no gradebook, no feedback, no solution.

Its **user**: when the grader runs as root, bubblewrap keeps only the
``CAP_SETUID``/``CAP_SETGID`` capabilities, with which
:mod:`rlfd_teach.grading.sandbox` becomes an unprivileged uid of its own
(:func:`sandbox_uid`) before any student code runs; otherwise bubblewrap maps
the grader's user to uid 65534 in a user namespace of its own.

Its **system calls**: with ``--seccomp FD`` bubblewrap reads the grader's
seccomp filter (:mod:`rlfd_teach.grading.seccomp`) from a pipe and loads it
just before it starts the kernel, which inherits it with everything it starts.
"""

from __future__ import annotations

import functools
import os
import re
import secrets
import shutil
import subprocess
from pathlib import Path

MIN_VERSION = (0, 8)
#: The kernel's writable tmpfs inside the view (home and temporary files).
WRITABLE = "/sandbox"
#: When the grader is root, a kernel of slot ``n`` runs as a uid (and gid) of ``UID_BASE + n * UIDS_PER_SLOT + k``
#: for a random ``k`` (no such user exists).
UID_BASE, UIDS_PER_SLOT = 1_999_000, 1_000_000
#: The uid a non-root grader's user is mapped to inside the sandbox.
NOBODY = 65534
_SYSTEM_FOLDERS = ("/usr", "/lib", "/lib32", "/lib64", "/libx32", "/bin", "/sbin")


class SandboxUnavailable(RuntimeError):
    """Bubblewrap is missing, too old, or cannot create namespaces on this machine."""


def sandbox_uid(slot: int) -> int:
    """A fresh uid (and gid) for a kernel of slot ``slot`` when the grader is root.

    A uid of its own per slot keeps the process-count limit (RLIMIT_NPROC counts
    a uid's processes) of one submission from starving the one running beside
    it; a fresh one for every kernel leaves nothing the Linux kernel keeps per
    uid (its user keyring, ``add_key``) to the next submission run in that slot.
    """
    return UID_BASE + int(slot) % 4000 * UIDS_PER_SLOT + secrets.randbelow(UIDS_PER_SLOT)  # < 2**32 - 1


def executable() -> str | None:
    """The path of ``bwrap`` on the search path, or ``None``."""
    return shutil.which("bwrap")


def version(path: str) -> tuple[int, ...]:
    """The version of the bubblewrap at ``path``, e.g. ``(0, 8, 0)`` (empty when it says none)."""
    output = subprocess.run([path, "--version"], capture_output=True, text=True, timeout=10, check=False).stdout
    match = re.search(r"(\d+)\.(\d+)(?:\.(\d+))?", output)
    return tuple(int(part) for part in match.groups() if part is not None) if match else ()


@functools.cache
def unavailable_reason() -> str | None:
    """Why the sandbox cannot be had here (``None`` when bubblewrap works)."""
    path = executable()
    if path is None:
        return "bubblewrap (bwrap) is not installed: `apt-get install bubblewrap` (Debian, Ubuntu)"
    try:
        found = version(path)
    except (OSError, subprocess.SubprocessError) as error:
        return f"{path} --version failed ({error})"
    if found < MIN_VERSION:
        return (f"{path} is version {'.'.join(map(str, found)) or '?'}; the sandbox needs bubblewrap "
                f"≥ {'.'.join(map(str, MIN_VERSION))} (for its size-limited tmpfs)")
    probe = [*command(channel=None, readable=[], disk_mb=1), "/bin/true"]
    try:
        result = subprocess.run(probe, capture_output=True, text=True, timeout=30, check=False)
    except (OSError, subprocess.SubprocessError) as error:
        return f"bubblewrap could not start ({error})"
    if result.returncode != 0:
        return (f"bubblewrap cannot create the sandbox's namespaces here ({result.stderr.strip()[:200]}); "
                "unprivileged user namespaces may be disabled (sysctl kernel.unprivileged_userns_clone=1)")
    return None


def _bind_with_parents(destination: str, made: set[str]) -> list[str]:
    """``--dir`` for each missing parent of ``destination``, world-listable (bwrap would make them 0700)."""
    arguments = []
    for parent in reversed(Path(destination).parents):
        folder = str(parent)
        if folder != "/" and folder not in made:
            made.add(folder)
            arguments += ["--perms", "0755", "--dir", folder]
    return arguments


def view_arguments(readable: list[str], channel: str | None, disk_mb: int) -> list[str]:
    """The file-system view: system folders and ``readable`` read-only, ``channel`` writable, a tmpfs quota."""
    arguments, made, bound = [], set(), set(_SYSTEM_FOLDERS)
    for folder in _SYSTEM_FOLDERS:
        if os.path.islink(folder):
            arguments += ["--symlink", os.readlink(folder), folder]
        elif os.path.isdir(folder):
            arguments += ["--ro-bind", folder, folder]
    for path in readable:
        if os.path.exists(path) and not any(path == done or path.startswith(done + "/") for done in bound):
            arguments += _bind_with_parents(path, made) + ["--ro-bind", path, path]
            bound.add(path)
    if channel is not None:
        arguments += _bind_with_parents(channel, made) + ["--bind", channel, channel]
    arguments += ["--proc", "/proc", "--dev", "/dev",
                  "--perms", "1777", "--size", str(int(disk_mb) << 20), "--tmpfs", WRITABLE]
    return arguments


def command(channel: str | None, readable: list[str], disk_mb: int, seccomp_fd: int | None = None) -> list[str]:
    """The ``bwrap ...`` prefix of the kernel's command line (the kernel's own command follows it).

    ``seccomp_fd`` is a descriptor the kernel's process inherits, from which
    bubblewrap reads the seccomp filter (``None``: no filter).
    """
    path = executable() or "bwrap"
    namespaces = ["--unshare-ipc", "--unshare-pid", "--unshare-net", "--unshare-uts", "--unshare-cgroup-try",
                  "--die-with-parent", "--new-session", "--hostname", "sandbox", "--cap-drop", "ALL"]
    if os.geteuid() == 0:  # keep only what sandbox.py needs to become its own unprivileged user
        user = ["--cap-add", "CAP_SETUID", "--cap-add", "CAP_SETGID"]
    else:
        user = ["--unshare-user", "--uid", str(NOBODY), "--gid", str(NOBODY)]
    calls = [] if seccomp_fd is None else ["--seccomp", str(seccomp_fd)]
    return [path, *namespaces, *user, *calls, *view_arguments(readable, channel, disk_mb), "--"]
