"""What the sandbox enforces on this machine, in words for the gradebook's summary and the workers' check."""

from __future__ import annotations

import os

from . import cgroup, landlock, seccomp
from .runner import Limits


def describe_isolation(sandboxed: bool = True, limits: Limits = Limits()) -> str:
    """What the sandbox enforces on this machine, in a few words."""
    groups = f"{cgroup.controllers().describe()}; {seccomp.describe()}"
    if not sandboxed:
        return ("NO SANDBOX (--unsafe-no-sandbox): resource limits only; submissions can read and write "
                f"whatever your user can, and reach the network; {groups}")
    abi = landlock.abi_version()
    user = "a fresh uid of its own" if os.geteuid() == 0 else "uid 65534 in a user namespace"
    wall = f"; Landlock ABI {abi} as a second wall" if abi else "; no Landlock here (one wall)"
    return (f"bubblewrap: {user}, no network, own PID namespace (≤ {limits.processes} processes), a view of "
            f"only Python, the venv and rlfd_teach, {limits.disk_mb} MB tmpfs{wall}; {groups}")
