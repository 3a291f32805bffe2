"""The seccomp filter: its program, run by a classic-BPF interpreter on both architectures, and for real.

The interpreter below follows the Linux kernel's for the five instructions the
program uses; every rule is checked on x86-64 and AArch64 (this machine runs
one of them).  Then the filter runs for real in short-lived processes, loaded
the two ways the grader loads it: by bubblewrap (``--seccomp FD``) and by the
process itself (no bubblewrap), against a control without it.
"""

import errno
import json
import os
import re
import struct
import subprocess
import sys
from pathlib import Path

import pytest

from rlfd_teach.grading import bwrap, seccomp
from rlfd_teach.grading.isolation import describe_isolation
from rlfd_teach.grading.kernel import readable_paths

ARCHES = tuple(seccomp.AUDIT_ARCH)
EPERM, ENOSYS = seccomp.RET_ERRNO | errno.EPERM, seccomp.RET_ERRNO | errno.ENOSYS
CLONE_NEWUSER, CLONE_NEWNET, CLONE_NEWTIME, CLONE_FILES = 0x10000000, 0x40000000, 0x80, 0x400
THREAD_FLAGS = 0x3D0F00  # CLONE_VM|FS|FILES|SIGHAND|THREAD|SYSVSEM|SETTLS|PARENT_SETTID|CHILD_CLEARTID: glibc's threads
ORDINARY = {"read": (0, 63), "write": (1, 64), "openat": (257, 56), "mmap": (9, 222), "execve": (59, 221),
            "wait4": (61, 260), "landlock_restrict_self": (446, 446), "memfd_create": (319, 279)}


def run_filter(code: bytes, nr: int, arch: int, *args: int) -> int:
    """What the Linux kernel's classic-BPF interpreter returns for ``struct seccomp_data`` (nr, arch, args)."""
    data = struct.pack("=iIQ6Q", nr, arch, 0, *(list(args) + [0] * 6)[:6])
    program = [seccomp.INSTRUCTION.unpack_from(code, at) for at in range(0, len(code), seccomp.INSTRUCTION.size)]
    accumulator, pc = 0, 0
    while True:
        op, jt, jf, k = program[pc]  # an IndexError here: the program ran off its end
        pc += 1
        if op == 0x20:  # BPF_LD | BPF_W | BPF_ABS
            (accumulator,) = struct.unpack_from("=I", data, k)
        elif op == 0x06:  # BPF_RET | BPF_K
            return k
        else:
            taken = {0x15: accumulator == k, 0x35: accumulator >= k, 0x45: bool(accumulator & k)}[op]
            pc += jt if taken else jf


def verdict(arch: str, name: str, *args: int) -> int:
    number = seccomp.SYSCALLS[name][ARCHES.index(arch)] if name in seccomp.SYSCALLS else \
        ORDINARY[name][ARCHES.index(arch)]
    return run_filter(seccomp.program(), number, seccomp.AUDIT_ARCH[arch], *args)


def test_the_program_is_well_formed_and_checks_the_architecture_first():
    code = seccomp.program()
    program = [seccomp.INSTRUCTION.unpack_from(code, at) for at in range(0, len(code), 8)]
    assert len(code) % 8 == 0 and 20 < len(program) <= 4096  # BPF_MAXINSNS
    assert program[0] == (0x20, 0, 0, 4)  # load seccomp_data.arch before anything else
    assert {op for op, *_ in program} == {0x20, 0x15, 0x35, 0x45, 0x06}
    assert program[-1][0] == 0x06  # it ends with a return: no path runs off the end
    assert all(pc + 1 + max(jt, jf) < len(program) for pc, (op, jt, jf, _) in enumerate(program) if op != 0x06)
    for wrong in ([("back",), ("ret", 0), ("jeq", 1, "back", None)], [("jeq", 1, "nowhere", None)],
                  [("jeq", 1, "far", None), *[("ret", 0)] * 256, ("far",), ("ret", 0)]):
        with pytest.raises(ValueError, match="jumps forward, at most 255"):
            seccomp.assemble(wrong)


@pytest.mark.parametrize("arch", ARCHES)
def test_every_rule_holds_on_both_architectures(arch):
    for name in seccomp.DENIED:
        if seccomp.SYSCALLS[name][ARCHES.index(arch)] is not None:
            assert verdict(arch, name) == EPERM, name
    assert verdict(arch, "clone3") == ENOSYS  # glibc then falls back to clone, whose flags the filter reads
    for flag in (CLONE_NEWUSER, CLONE_NEWNET, 0x00020000):  # user, network, mount namespaces
        assert verdict(arch, "clone", flag | 17) == EPERM and verdict(arch, "unshare", flag) == EPERM
    assert verdict(arch, "unshare", CLONE_NEWTIME) == EPERM
    assert verdict(arch, "clone", THREAD_FLAGS) == seccomp.RET_ALLOW  # threads
    assert verdict(arch, "clone", 17) == seccomp.RET_ALLOW  # fork: SIGCHLD
    assert verdict(arch, "unshare", CLONE_FILES) == seccomp.RET_ALLOW
    assert verdict(arch, "clone", (1 << 32) | 17) == seccomp.RET_ALLOW  # Linux reads the low 32 bits of the flags
    assert [verdict(arch, "personality", value) for value in (0xFFFFFFFF, 0, 0x0040000, 0x0400000)] == \
        [seccomp.RET_ALLOW, seccomp.RET_ALLOW, EPERM, EPERM]  # query, PER_LINUX, ADDR_NO_RANDOMIZE, READ_IMPLIES_EXEC
    assert [verdict(arch, "socket", family) for family in (1, 2, 10, 16, seccomp.AF_VSOCK)] == \
        [seccomp.RET_ALLOW] * 4 + [EPERM]  # unix, inet, inet6, netlink; vsock
    for name in ORDINARY:
        assert verdict(arch, name) == seccomp.RET_ALLOW, name


def test_other_abis_are_killed():
    code = seccomp.program()
    i386, arm = 0x40000003, 0x40000028  # AUDIT_ARCH_I386, AUDIT_ARCH_ARM: their numbers would miss every rule
    assert run_filter(code, 0, i386) == run_filter(code, 0, arm) == seccomp.RET_KILL_PROCESS
    x32_keyctl = seccomp.X32_SYSCALL_BIT | 250
    assert run_filter(code, x32_keyctl, seccomp.AUDIT_ARCH["x86_64"]) == seccomp.RET_KILL_PROCESS
    assert run_filter(code, x32_keyctl, seccomp.AUDIT_ARCH["aarch64"]) == seccomp.RET_ALLOW  # no x32 there


HEADERS = {"x86_64": Path("/usr/include/x86_64-linux-gnu/asm/unistd_64.h"),
           "aarch64": Path("/usr/include/asm-generic/unistd.h")}


@pytest.mark.parametrize("arch", ARCHES)
def test_the_syscall_numbers_are_the_linux_headers(arch):
    if not HEADERS[arch].exists():
        pytest.skip(f"{HEADERS[arch]} is not installed (Debian's linux-libc-dev)")
    defined = {name: int(number) for name, number in
               re.findall(r"#define __NR(?:3264)?_(\w+)\s+(\d+)\b", HEADERS[arch].read_text())}
    ours = {name: pair[ARCHES.index(arch)] for name, pair in seccomp.SYSCALLS.items()}
    assert ours == {name: defined.get(name) for name in ours}


def test_the_docstring_table_names_every_rule():
    table = set(re.findall(r"``(\w+)", seccomp.__doc__))
    assert set(seccomp.SYSCALLS) - {"seccomp"} <= table


PROBE = r"""
import ctypes, json, os, subprocess, threading
libc = ctypes.CDLL(None, use_errno=True)
NR = {"x86_64": (250, 272, 425, 321, 435), "aarch64": (219, 97, 425, 280, 435)}[os.uname().machine]
def call(nr, *args):
    result = libc.syscall(nr, *args)
    return result if result >= 0 else -ctypes.get_errno()
params = ctypes.create_string_buffer(120)
out = {"keyctl": call(NR[0], 0, ctypes.c_long(-3), 0),  # KEYCTL_GET_KEYRING_ID of the session keyring
       "unshare": call(NR[1], 0x10000000), "io_uring_setup": call(NR[2], 4, params), "bpf": call(NR[3], 0, 0, 0),
       "clone3": call(NR[4], 0, 0)}
import numpy
thread = threading.Thread(target=lambda: out.setdefault("thread", True))
thread.start()
thread.join()
out["subprocess"] = subprocess.run(["/bin/echo", "ok"], capture_output=True, text=True).stdout.strip()
pid = os.fork()
if pid == 0:
    os._exit(7)
out["fork"] = os.waitpid(pid, 0)[1] >> 8
out["numpy"] = int(numpy.arange(4).sum())
print(json.dumps(out))
"""
DENIED = {"keyctl": -errno.EPERM, "unshare": -errno.EPERM, "io_uring_setup": -errno.EPERM, "bpf": -errno.EPERM,
          "clone3": -errno.ENOSYS}
WORKS = {"thread": True, "subprocess": "ok", "fork": 7, "numpy": 6}


def probe(prefix: list[str], code: str, **kwargs) -> dict:
    result = subprocess.run([*prefix, sys.executable, "-c", code], capture_output=True, text=True, timeout=60,
                            env={"PATH": "/usr/bin:/bin", "OPENBLAS_NUM_THREADS": "1"}, **kwargs)
    assert result.returncode == 0, result.stderr[-2000:]
    return json.loads(result.stdout)


needs_filter = pytest.mark.skipif(seccomp.unavailable_reason() is not None,
                                  reason=f"no seccomp here: {seccomp.unavailable_reason()}")


@needs_filter
def test_bubblewraps_filter_refuses_what_a_kernel_never_needs_and_ordinary_work_goes_on():
    if bwrap.unavailable_reason() is not None:
        pytest.skip(bwrap.unavailable_reason())
    control = probe(bwrap.command(None, readable_paths(), 8), PROBE)
    assert control["keyctl"] != -errno.EPERM  # the keyring is there without the filter
    fd = seccomp.program_fd()
    try:
        filtered = probe(bwrap.command(None, readable_paths(), 8, fd), PROBE, pass_fds=(fd,))
    finally:
        os.close(fd)
    assert filtered == {**DENIED, **WORKS}
    assert {key: control[key] for key in WORKS} == WORKS


@needs_filter
def test_a_process_without_bubblewrap_loads_the_same_filter_itself():
    code = "from rlfd_teach.grading import seccomp\nbefore = seccomp.filter_count()\nseccomp.install()\n" \
           "assert seccomp.filter_count() == before + 1\n" + PROBE
    assert probe([], code, cwd=Path(seccomp.__file__).parents[2]) == {**DENIED, **WORKS}


def test_where_no_filter_can_be_had_the_grader_says_so(monkeypatch):
    monkeypatch.setattr(seccomp.platform, "machine", lambda: "riscv64")
    seccomp.unavailable_reason.cache_clear()
    try:
        assert "not Linux on riscv64" in seccomp.unavailable_reason()
        assert "NO SECCOMP (" in describe_isolation(True) and "NO SECCOMP (" in describe_isolation(False)
    finally:
        seccomp.unavailable_reason.cache_clear()


def test_a_kernel_promised_the_filter_and_not_under_it_refuses_to_start(tmp_path):
    from rlfd_teach.grading.sandbox import write_config

    (tmp_path / "kernel.json").write_text("{}")
    config = write_config(tmp_path / "sandbox.json", memory_mb=1024, cpu_seconds=60, file_mb=8, processes=64,
                          home=str(tmp_path / "home"), tmp=str(tmp_path / "tmp"), uid=None, readable=[],
                          writable=[], sockets=[str(tmp_path)], confine=True, seccomp_filter=True)
    result = subprocess.run([sys.executable, "-m", "rlfd_teach.grading.sandbox", str(config), "-f",
                             str(tmp_path / "kernel.json")], capture_output=True, text=True, timeout=60,
                            cwd=Path(seccomp.__file__).parents[2])  # started without bubblewrap, so no filter
    assert result.returncode == 3 and "bubblewrap did not load the seccomp filter" in result.stderr, result.stderr
