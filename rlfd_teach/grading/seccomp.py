"""Seccomp: the system calls a grading kernel never needs, refused by the Linux kernel itself.

A classic-BPF program (``struct sock_filter``, run by the Linux kernel on every
system call of the sandboxed kernel and all it starts) written here, with no
seccomp library: :func:`program` assembles it, bubblewrap loads it (``bwrap
--seccomp FD``, :func:`program_fd`) just before it starts the kernel, and
:func:`install` loads it in the calling process (``prctl(PR_SET_NO_NEW_PRIVS)``
then ``seccomp(SECCOMP_SET_MODE_FILTER)``) where there is no bubblewrap
(``--unsafe-no-sandbox``).  A filter cannot be removed, and every process the
kernel starts inherits it.

The program first checks the architecture of the call: x86-64 and AArch64 each
have their own syscall numbers (:data:`SYSCALLS`); a call of any other ABI (a
32-bit ``int 0x80`` on x86-64, AArch32 on AArch64) or of x32 (numbers with bit
30 set) kills the process, since its numbers would miss every rule.  Then it
refuses, with ``EPERM`` (so Python raises a clear ``PermissionError``, and the
cell, not the kernel, fails):

==============================  ===================================================================================
system calls                    why a grading kernel is better without them
==============================  ===================================================================================
``keyctl``, ``add_key``,        the kernel keyrings are not namespaced: keys outlive the process (a fresh uid per
``request_key``                 kernel is the other half), and the keyring code is a frequent source of kernel bugs
``unshare``, ``clone`` with a   a new user namespace hands an unprivileged process every capability inside it,
namespace flag, ``setns``       which opens mount, netfilter and other kernel code to it; ``CLONE_NEW*`` flags
                                are checked in the flags register (``clone3`` passes them in memory the filter
                                cannot read, so it is refused with ``ENOSYS`` and glibc falls back to ``clone``)
``io_uring_setup``,             io_uring performs file and socket operations without a system call a filter sees,
``io_uring_enter``,             and has been a leading source of kernel privilege escalations
``io_uring_register``
``bpf``, ``perf_event_open``,   tracing and kernel programs: large attack surface, kernel addresses, other
``userfaultfd``                 processes' timings; ``userfaultfd`` is a classic aid to kernel race exploits
``ptrace``,                     reading or changing another process's memory (the grader's agent thread lives in the
``process_vm_readv``,           kernel, but a child must not take over its parent), or taking its file descriptors
``process_vm_writev``,
``pidfd_getfd``
``mount``, ``umount2``,         the file-system view is bubblewrap's, fixed before student code runs; the new mount
``pivot_root``, ``chroot``,     API counts as ``mount``
``open_tree``, ``move_mount``,
``fsopen``, ``fsconfig``,
``fsmount``, ``fspick``,
``mount_setattr``
``open_by_handle_at``           opens any file of a mounted file system by its handle, around the view (the "shocker"
                                container escape)
``kexec_load``,                 the machine's kernel and its modules; ``swapon``, ``swapoff``, ``reboot``, ``acct``,
``kexec_file_load``,            ``quotactl``, ``quotactl_fd``, ``syslog`` (the kernel log: addresses), ``vhangup`` and
``init_module``,                the clock (``settimeofday``, ``clock_settime``, ``clock_adjtime``, ``adjtimex``) act
``finit_module``,               on the whole machine, not a namespace; they need capabilities the kernel has not,
``delete_module``, ``swapon``,  and are refused even if it gained one
``swapoff``, ``reboot``,
``acct``, ``quotactl``,
``quotactl_fd``, ``syslog``,
``vhangup``,
``settimeofday``,
``clock_settime``,
``clock_adjtime``, ``adjtimex``
``modify_ldt``, ``iopl``,       x86-64 only: segment descriptors and I/O ports, for DOS emulators and device drivers
``ioperm``
``personality`` with any flag   ``ADDR_NO_RANDOMIZE`` switches address-space randomisation off for what is started
                                next, ``READ_IMPLIES_EXEC`` and ``MMAP_PAGE_ZERO`` help exploits; only
                                ``PER_LINUX``, ``PER_LINUX32`` and the query ``0xffffffff`` pass
``socket(AF_VSOCK, ...)``       virtual-machine sockets are not in the network namespace: on a VM they reach the
                                host, the one way out of "no network"
==============================  ===================================================================================

Everything else is allowed: this is a deny list of what no notebook needs, not
an allow list of what Python happens to call today (which would break student
code on the next NumPy).  What it cannot stop: a bug in an allowed system call,
and everything the other walls are for (files, network, memory, processes).
"""

from __future__ import annotations

import ctypes
import errno
import functools
import os
import platform
import struct

#: ``AUDIT_ARCH_*`` of each architecture the filter knows, as in ``seccomp_data.arch``.
AUDIT_ARCH = {"x86_64": 0xC000003E, "aarch64": 0xC00000B7}
#: x32 system calls arrive on x86-64 with this bit set in their number.
X32_SYSCALL_BIT = 0x40000000

#: Syscall numbers, ``name: (x86-64, AArch64)`` (``None``: the architecture has no such call).
SYSCALLS = {
    "keyctl": (250, 219), "add_key": (248, 217), "request_key": (249, 218),
    "unshare": (272, 97), "clone": (56, 220), "clone3": (435, 435), "setns": (308, 268),
    "io_uring_setup": (425, 425), "io_uring_enter": (426, 426), "io_uring_register": (427, 427),
    "bpf": (321, 280), "perf_event_open": (298, 241), "userfaultfd": (323, 282),
    "ptrace": (101, 117), "process_vm_readv": (310, 270), "process_vm_writev": (311, 271),
    "pidfd_getfd": (438, 438),
    "mount": (165, 40), "umount2": (166, 39), "pivot_root": (155, 41), "chroot": (161, 51),
    "open_tree": (428, 428), "move_mount": (429, 429), "fsopen": (430, 430), "fsconfig": (431, 431),
    "fsmount": (432, 432), "fspick": (433, 433), "mount_setattr": (442, 442),
    "open_by_handle_at": (304, 265),
    "kexec_load": (246, 104), "kexec_file_load": (320, 294),
    "init_module": (175, 105), "finit_module": (313, 273), "delete_module": (176, 106),
    "swapon": (167, 224), "swapoff": (168, 225), "reboot": (169, 142), "acct": (163, 89),
    "quotactl": (179, 60), "quotactl_fd": (443, 443), "syslog": (103, 116), "vhangup": (153, 58),
    "settimeofday": (164, 170), "clock_settime": (227, 112), "clock_adjtime": (305, 266),
    "adjtimex": (159, 171),
    "modify_ldt": (154, None), "iopl": (172, None), "ioperm": (173, None),
    "personality": (135, 92), "socket": (41, 198), "seccomp": (317, 277),
}
#: Refused whatever their arguments.
DENIED = tuple(name for name in SYSCALLS if name not in ("clone", "clone3", "unshare", "personality", "socket",
                                                         "seccomp"))
#: The ``CLONE_NEW*`` flags (mount, cgroup, UTS, IPC, user, PID, network); ``unshare`` also takes time's.
CLONE_NAMESPACES = 0x00020000 | 0x02000000 | 0x04000000 | 0x08000000 | 0x10000000 | 0x20000000 | 0x40000000
UNSHARE_NAMESPACES = CLONE_NAMESPACES | 0x00000080
#: ``personality`` values that pass: ``PER_LINUX``, ``PER_LINUX32`` and the query.
PERSONALITIES = (0x0, 0x8, 0xFFFFFFFF)
AF_VSOCK = 40

# Classic BPF (linux/filter.h) and seccomp (linux/seccomp.h).
_LD_W_ABS, _JEQ, _JGE, _JSET, _RET = 0x20, 0x15, 0x35, 0x45, 0x06
_NR, _ARCH, _ARG0 = 0, 4, 16  # offsets in struct seccomp_data: nr, arch, the low half of args[0] (little endian)
RET_KILL_PROCESS, RET_ERRNO, RET_ALLOW = 0x80000000, 0x00050000, 0x7FFF0000
_SET_MODE_FILTER, _GET_ACTION_AVAIL, _FILTER_FLAG_TSYNC = 1, 2, 1
_PR_SET_NO_NEW_PRIVS = 38
#: One instruction, ``struct sock_filter``: code, jump if true, jump if false, constant.
INSTRUCTION = struct.Struct("=HBBI")


class SeccompError(OSError):
    """The Linux kernel refused the filter, or has no seccomp."""


def _arch_block(arch: str) -> list[tuple]:
    """The rules of one architecture, as ``(op, k, jump-if-true label, jump-if-false label)``."""
    index = tuple(AUDIT_ARCH).index(arch)
    number = {name: pair[index] for name, pair in SYSCALLS.items() if pair[index] is not None}
    block = [(arch,), ("ld", _NR)]
    if arch == "x86_64":
        block.append(("jge", X32_SYSCALL_BIT, "kill", None))
    block += [("jeq", number[name], "eperm", None) for name in DENIED if name in number]
    block += [("jeq", number["clone3"], "enosys", None), ("jeq", number["clone"], "clone", None),
              ("jeq", number["unshare"], "unshare", None), ("jeq", number["personality"], "personality", None),
              ("jeq", number["socket"], "socket", None), ("ret", RET_ALLOW)]
    return block


def _source() -> list[tuple]:
    """The whole program, with labels (a 1-tuple) where jumps land."""
    check_arch = [("ld", _ARCH), ("jeq", AUDIT_ARCH["x86_64"], "x86_64", None),
                  ("jeq", AUDIT_ARCH["aarch64"], "aarch64", "kill")]
    arguments = [("clone",), ("ld", _ARG0), ("jset", CLONE_NAMESPACES, "eperm", "allow"),
                 ("unshare",), ("ld", _ARG0), ("jset", UNSHARE_NAMESPACES, "eperm", "allow"),
                 ("personality",), ("ld", _ARG0),
                 *[("jeq", value, "allow", None) for value in PERSONALITIES], ("ret", RET_ERRNO | errno.EPERM),
                 ("socket",), ("ld", _ARG0), ("jeq", AF_VSOCK, "eperm", "allow")]
    returns = [("allow",), ("ret", RET_ALLOW), ("eperm",), ("ret", RET_ERRNO | errno.EPERM),
               ("enosys",), ("ret", RET_ERRNO | errno.ENOSYS), ("kill",), ("ret", RET_KILL_PROCESS)]
    return [*check_arch, *_arch_block("x86_64"), *_arch_block("aarch64"), *arguments, *returns]


def assemble(source: list[tuple]) -> list[tuple[int, int, int, int]]:
    """``(code, jt, jf, k)`` of each instruction of ``source``, its labels resolved to forward jumps.

    Raises
    ------
    ValueError
        A jump backwards, to an unknown label, or farther than classic BPF's 255 instructions.
    """
    where, count = {}, 0
    for line in source:
        if len(line) == 1:
            where[line[0]] = count
        else:
            count += 1
    codes = {"ld": _LD_W_ABS, "jeq": _JEQ, "jge": _JGE, "jset": _JSET, "ret": _RET}
    out = []
    for line in source:
        if len(line) == 1:
            continue
        op, k, *targets = line
        jumps = []
        for target in targets:
            offset = 0 if target is None else where.get(target, -1) - len(out) - 1
            if not 0 <= offset <= 255:
                raise ValueError(f"seccomp program: a jump to {target!r} of {offset} instructions from instruction "
                                 f"{len(out)}; classic BPF jumps forward, at most 255")
            jumps.append(offset)
        out.append((codes[op], *(jumps or [0, 0]), k))
    return out


@functools.cache
def program() -> bytes:
    """The compiled filter: an array of ``struct sock_filter``, as ``bwrap --seccomp`` reads it."""
    return b"".join(INSTRUCTION.pack(*line) for line in assemble(_source()))


def program_fd() -> int:
    """A pipe's read end holding :func:`program` (the write end closed): pass it to bubblewrap and close it after."""
    read, write = os.pipe()
    try:
        os.write(write, program())  # a few KB: less than a pipe holds
    finally:
        os.close(write)
    return read


class _SockFprog(ctypes.Structure):
    _fields_ = [("len", ctypes.c_ushort), ("filter", ctypes.c_void_p)]


def _seccomp(operation: int, flags: int, argument) -> int:
    libc = ctypes.CDLL(None, use_errno=True)
    number = SYSCALLS["seccomp"][tuple(AUDIT_ARCH).index(platform.machine())]
    result = libc.syscall(number, ctypes.c_uint(operation), ctypes.c_uint(flags), argument)
    if result != 0:
        error = ctypes.get_errno() or errno.EINVAL
        raise SeccompError(error, f"seccomp: {os.strerror(error)}")
    return result


@functools.cache
def unavailable_reason() -> str | None:
    """Why no filter can be installed on this machine (``None`` when it can)."""
    machine = platform.machine()
    if platform.system() != "Linux" or machine not in AUDIT_ARCH:
        return f"the filter knows the system calls of Linux on x86_64 and aarch64 only, not {platform.system()} " \
               f"on {machine}"
    try:
        for action in (RET_ERRNO, RET_KILL_PROCESS):
            _seccomp(_GET_ACTION_AVAIL, 0, ctypes.byref(ctypes.c_uint32(action)))
    except (SeccompError, AttributeError) as error:
        return f"this Linux kernel offers no seccomp filter with the actions it needs ({error}; Linux ≥ 4.14)"
    return None


def install() -> None:
    """Apply the filter to every thread of this process and all it starts, for good (no bubblewrap to do it).

    Raises
    ------
    SeccompError
        When the Linux kernel refuses it (see :func:`unavailable_reason`).
    """
    libc = ctypes.CDLL(None, use_errno=True)
    if libc.prctl(_PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0:
        raise SeccompError(ctypes.get_errno(), "prctl(PR_SET_NO_NEW_PRIVS) failed")
    code = ctypes.create_string_buffer(program(), len(program()))
    fprog = _SockFprog(len(program()) // INSTRUCTION.size, ctypes.addressof(code))
    _seccomp(_SET_MODE_FILTER, _FILTER_FLAG_TSYNC, ctypes.byref(fprog))


def filter_count() -> int:
    """How many seccomp filters this process runs under (``/proc/self/status``).

    ``Seccomp_filters`` (Linux ≥ 5.9), else 1 for any filter (``Seccomp: 2``).
    A grader in a container may run under the container's own filter already:
    the kernel compares its count with the grader's.
    """
    try:
        with open("/proc/self/status") as status:
            fields = dict(line.split(":", 1) for line in status if line.startswith("Seccomp"))
    except OSError:
        return 0
    if "Seccomp_filters" in fields:
        return int(fields["Seccomp_filters"])
    return int(fields.get("Seccomp", "0").strip() == "2")


def describe() -> str:
    """A few words for the isolation line."""
    reason = unavailable_reason()
    if reason is None:
        return "a seccomp filter (no keyrings, new namespaces, io_uring, bpf, ptrace, mounts, vsock)"
    return (f"NO SECCOMP ({reason}): keyrings, new user namespaces, io_uring, bpf and ptrace are not filtered, "
            "only bounded by the walls above")
