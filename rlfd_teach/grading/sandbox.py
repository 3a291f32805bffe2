"""Start an IPython kernel inside limits: ``python -m rlfd_teach.grading.sandbox CONFIG -f CONNECTION``.

The grader starts every submission's kernel through this module, inside
bubblewrap (:mod:`rlfd_teach.grading.bwrap`).  Before the kernel runs a line of
student code, the process

1. reads its connection file (readable by the grader's user only) and, when the
   grader is root, gives up root for the unprivileged uid and gid of its slot
   (``setgroups([])``, ``setgid``, ``setuid``: every capability goes with it);
2. makes its home and temporary folders in the sandbox's size-limited tmpfs and
   keeps its own copy of the connection file there (and of the grader's
   Matplotlib font list, :mod:`rlfd_teach.grading.font_list`);
3. caps its resources with ``setrlimit``: address space (memory), CPU seconds (a
   backstop), the size of any file it writes, and the number of processes
   (and threads) its uid may have; and checks that bubblewrap loaded the seccomp
   filter (:mod:`rlfd_teach.grading.seccomp`) the grader asked for, or refuses to
   go on;
4. confines itself with Landlock (:mod:`rlfd_teach.grading.landlock`), a second
   wall where the Linux kernel offers it: files readable only in the folders of
   the view, writable only in the tmpfs, only sockets may be made in the channel
   folder, no TCP at all, no signal to a process outside;
5. starts the grader's agent (:mod:`rlfd_teach.grading.agent`): the thread,
   with its own socket in the channel folder, through which the grader asks
   for the outcomes of the student's functions, out of reach of any cell;
6. then becomes an ordinary ``ipykernel`` (without its debugger: ``debugpy``
   cannot be imported), talking to the grader over Unix-domain sockets in the
   channel folder.

Without bubblewrap (``--unsafe-no-sandbox``) only steps 3, 5 and 6 apply, the
process loads the seccomp filter itself, and a thread ends the kernel as soon as
the grader is gone.  CONFIG is a JSON file written by
:func:`write_config`.
"""

from __future__ import annotations

import json
import os
import resource
import signal
import sys
import threading
import time
from pathlib import Path

from . import agent, landlock, seccomp


def write_config(path: Path, *, memory_mb: int, cpu_seconds: int, file_mb: int, processes: int,
                 home: str, tmp: str, uid: int | None, readable: list[str], writable: list[str],
                 sockets: list[str], confine: bool, seccomp_filter: bool = False,
                 font_list: tuple[str, str] | None = None) -> Path:
    """Write the sandbox's settings to ``path`` (JSON) and return it.

    ``uid`` is the unprivileged uid (and gid) to become when started as root;
    ``confine=False`` (no bubblewrap) applies the resource limits only;
    ``seccomp_filter`` says the kernel must run under the seccomp filter (loaded
    by bubblewrap, or by the process itself when ``confine=False``);
    ``font_list`` is ``(the grader's copy, where the kernel's goes)`` of
    Matplotlib's font list (:mod:`rlfd_teach.grading.font_list`).
    """
    path.write_text(json.dumps({"memory_mb": memory_mb, "cpu_seconds": cpu_seconds, "file_mb": file_mb,
                                "processes": processes, "home": home, "tmp": tmp, "uid": uid,
                                "readable": readable, "writable": writable, "sockets": sockets,
                                "confine": confine, "grader_pid": os.getpid(),
                                "seccomp": seccomp.filter_count() if seccomp_filter else None,
                                "font_list": font_list}))
    return path


def _limit(kind: int, value: int) -> None:
    _, hard = resource.getrlimit(kind)
    value = value if hard == resource.RLIM_INFINITY else min(value, hard)
    resource.setrlimit(kind, (value, value))


def become(uid: int | None) -> None:
    """Give up root for ``uid`` (and the gid of the same number), for good; nothing when not root."""
    if uid is None or os.getuid() != 0:
        return
    os.setgroups([])
    os.setresgid(uid, uid, uid)
    os.setresuid(uid, uid, uid)
    if os.getuid() != uid or os.geteuid() != uid:
        raise OSError(f"could not become uid {uid}")


def limit_resources(config: dict) -> None:
    """Memory, CPU time, file size and process count of this process and all it starts."""
    _limit(resource.RLIMIT_AS, config["memory_mb"] << 20)
    _limit(resource.RLIMIT_CPU, config["cpu_seconds"])
    _limit(resource.RLIMIT_FSIZE, config["file_mb"] << 20)
    _limit(resource.RLIMIT_NPROC, config["processes"])
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # an oversized write fails with EFBIG instead of killing us


def exit_with_the_grader(grader_pid: int, interval: float = 1.0) -> None:
    """Exit this process (the kernel) once its parent is no longer the grader, checking every ``interval`` s."""
    def watch():
        while os.getppid() == grader_pid:
            time.sleep(interval)
        os._exit(1)

    threading.Thread(target=watch, name="rlfd-teach-grader-watch", daemon=True).start()


def enter(config: dict, kernel_args: list[str]) -> dict:
    """Steps 1-4 of the module docstring; returns what Landlock applied and rewrites ``-f`` in ``kernel_args``."""
    position = kernel_args.index("-f") + 1
    connection = Path(kernel_args[position]).read_text()
    become(config["uid"])
    home, tmp = Path(config["home"]), Path(config["tmp"])
    home.mkdir(parents=True, exist_ok=True)
    tmp.mkdir(parents=True, exist_ok=True)
    own_copy = tmp / "kernel.json"
    own_copy.write_text(connection)
    if config.get("font_list"):
        given, own = map(Path, config["font_list"])
        own.parent.mkdir(parents=True, exist_ok=True)
        own.write_bytes(given.read_bytes())
    kernel_args[position] = str(own_copy)
    os.chdir(home)
    limit_resources(config)
    if config["seccomp"] is not None and not config["confine"]:
        seccomp.install()
    elif config["seccomp"] is not None and seccomp.filter_count() <= config["seccomp"]:  # the grader's own count
        raise OSError("bubblewrap did not load the seccomp filter")
    if not config["confine"]:
        exit_with_the_grader(config["grader_pid"])
        return {"abi": 0, "filesystem": False, "network": False, "signals": False}
    # In its own PID namespace the kernel's parent is bubblewrap, never the grader's pid: ipykernel's own
    # parent check would end it at once.  It needs none: the namespace dies with the grader (--die-with-parent).
    os.environ.pop("JPY_PARENT_PID", None)
    if landlock.abi_version() == 0:
        return {"abi": 0, "filesystem": False, "network": False, "signals": False}
    return landlock.restrict_self(config["readable"], config["writable"], config["sockets"])


def main(argv: list[str]) -> None:
    """``CONFIG -f CONNECTION ...``: apply the limits, start the agent, then run the IPython kernel."""
    config_path, kernel_args = argv[0], list(argv[1:])
    try:
        config = json.loads(Path(config_path).read_text())
        applied = enter(config, kernel_args)
        agent.start(config["sockets"][0])
    except (OSError, ValueError) as error:  # never run student code with less isolation than promised
        print(f"rlfd-teach sandbox: could not apply the limits: {error}", file=sys.stderr)
        sys.exit(3)
    report = {**applied, "seccomp": config["seccomp"] is not None, "uid": os.getuid()}
    print(f"rlfd-teach sandbox: {json.dumps(report)}", file=sys.stderr, flush=True)
    # A grading kernel is never debugged: without debugpy, ipykernel skips its debugger (importing it cost a
    # quarter of a CPU second per kernel, and a student's cell gets no debugger to reach for either)
    sys.modules["debugpy"] = None
    from ipykernel.kernelapp import launch_new_instance

    launch_new_instance(argv=kernel_args)


if __name__ == "__main__":
    main(sys.argv[1:])
