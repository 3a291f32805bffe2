"""Landlock: an unprivileged process restricting what it (and its children) may touch.

Linux's Landlock LSM (kernel ≥ 5.13) lets any process give up rights for good:
after :func:`restrict_self`, the process may read only the listed trees, write
only the listed trees, make only Unix-domain sockets in the listed socket
folders, neither bind nor connect any TCP port, and send no signal to (nor
ptrace) a process outside its own sandbox.  The grader uses it as a second wall
inside bubblewrap (:mod:`rlfd_teach.grading.bwrap`).  Rights a
kernel's Landlock version does not know are left alone; :func:`abi_version`
tells which version is there (0: none).

Bindings through :mod:`ctypes`, following ``include/uapi/linux/landlock.h``.
"""

from __future__ import annotations

import ctypes
import os
import platform

_SYSCALLS = {"create_ruleset": 444, "add_rule": 445, "restrict_self": 446}  # the same on every architecture
_CREATE_RULESET_VERSION = 1
_RULE_PATH_BENEATH = 1
_PR_SET_NO_NEW_PRIVS = 38

# Filesystem rights, by the ABI version that introduced them.
EXECUTE, WRITE_FILE, READ_FILE, READ_DIR = 1 << 0, 1 << 1, 1 << 2, 1 << 3
REMOVE_DIR, REMOVE_FILE, MAKE_CHAR, MAKE_DIR = 1 << 4, 1 << 5, 1 << 6, 1 << 7
MAKE_REG, MAKE_SOCK, MAKE_FIFO, MAKE_BLOCK, MAKE_SYM = 1 << 8, 1 << 9, 1 << 10, 1 << 11, 1 << 12
REFER, TRUNCATE, IOCTL_DEV = 1 << 13, 1 << 14, 1 << 15  # ABI 2, 3, 5
_FS_RIGHTS_BY_ABI = {1: (1 << 13) - 1, 2: (1 << 14) - 1, 3: (1 << 15) - 1, 4: (1 << 15) - 1}
READ = EXECUTE | READ_FILE | READ_DIR
WRITE = (WRITE_FILE | REMOVE_DIR | REMOVE_FILE | MAKE_CHAR | MAKE_DIR | MAKE_REG | MAKE_SOCK | MAKE_FIFO
         | MAKE_BLOCK | MAKE_SYM | REFER | TRUNCATE | IOCTL_DEV)
# Network rights (ABI 4) and scopes (ABI 6).
BIND_TCP, CONNECT_TCP = 1 << 0, 1 << 1
SCOPE_ABSTRACT_UNIX_SOCKET, SCOPE_SIGNAL = 1 << 0, 1 << 1


class _RulesetAttr(ctypes.Structure):
    _fields_ = [("handled_access_fs", ctypes.c_uint64), ("handled_access_net", ctypes.c_uint64),
                ("scoped", ctypes.c_uint64)]


class _PathBeneathAttr(ctypes.Structure):
    _pack_ = 1
    _fields_ = [("allowed_access", ctypes.c_uint64), ("parent_fd", ctypes.c_int32)]



class LandlockError(OSError):
    """Landlock is missing or refused the ruleset."""


def _libc():
    return ctypes.CDLL(None, use_errno=True)


def _syscall(name: str, *args) -> int:
    result = _libc().syscall(_SYSCALLS[name], *args)
    if result < 0:
        error = ctypes.get_errno()
        raise LandlockError(error, f"landlock_{name}: {os.strerror(error)}")
    return result


def abi_version() -> int:
    """The Landlock ABI version of the running kernel, or 0 when Landlock is unavailable."""
    if platform.system() != "Linux":
        return 0
    try:
        return _syscall("create_ruleset", None, ctypes.c_size_t(0), ctypes.c_uint32(_CREATE_RULESET_VERSION))
    except (LandlockError, AttributeError, OSError):
        return 0


def restrict_self(readable, writable, sockets=()) -> dict:
    """Confine this thread and every process it starts from now on; return what was applied.

    Parameters
    ----------
    readable : iterable of path
        Trees whose files may be read and executed, and whose folders listed
        (missing paths are skipped).
    writable : iterable of path
        Trees that may also be written, created in and deleted from.
    sockets : iterable of path
        Folders that may be read and in which Unix-domain sockets (only) may be
        made: a kernel's channel to the grader.

    Every TCP bind and connect is refused (Landlock ABI ≥ 4).

    Returns
    -------
    dict
        ``{"abi": int, "filesystem": bool, "network": bool, "signals": bool}``.

    Raises
    ------
    LandlockError
        When the kernel has no Landlock (``abi_version() == 0``) or refuses a rule.

    Notes
    -----
    Call it before starting threads: Landlock confines the calling thread and
    the threads and processes it creates afterwards.
    """
    abi = abi_version()
    if abi == 0:
        raise LandlockError(0, "Landlock is not available in this kernel")
    fs_rights = _FS_RIGHTS_BY_ABI.get(abi, (1 << 16) - 1)
    attr = _RulesetAttr(handled_access_fs=fs_rights,
                        handled_access_net=(BIND_TCP | CONNECT_TCP) if abi >= 4 else 0,
                        scoped=(SCOPE_ABSTRACT_UNIX_SOCKET | SCOPE_SIGNAL) if abi >= 6 else 0)
    size = ctypes.sizeof(_RulesetAttr) if abi >= 6 else (16 if abi >= 4 else 8)
    ruleset = _syscall("create_ruleset", ctypes.byref(attr), ctypes.c_size_t(size), ctypes.c_uint32(0))
    try:
        for rights, paths in ((READ & fs_rights, readable), ((READ | MAKE_SOCK) & fs_rights, sockets),
                              ((READ | WRITE) & fs_rights, writable)):
            for path in paths:
                _allow_path(ruleset, str(path), rights)
        if _libc().prctl(_PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0:
            raise LandlockError(ctypes.get_errno(), "prctl(PR_SET_NO_NEW_PRIVS) failed")
        _syscall("restrict_self", ruleset, ctypes.c_uint32(0))
    finally:
        os.close(ruleset)
    return {"abi": abi, "filesystem": True, "network": abi >= 4, "signals": abi >= 6}


def _allow_path(ruleset: int, path: str, rights: int) -> None:
    try:
        fd = os.open(path, os.O_PATH | os.O_CLOEXEC)
    except OSError:
        return  # a path that does not exist needs no rule
    try:
        if not os.path.isdir(path):
            rights &= EXECUTE | WRITE_FILE | READ_FILE | TRUNCATE | IOCTL_DEV  # rights that apply to files
        rule = _PathBeneathAttr(allowed_access=rights, parent_fd=fd)
        _syscall("add_rule", ruleset, _RULE_PATH_BENEATH, ctypes.byref(rule), ctypes.c_uint32(0))
    finally:
        os.close(fd)
