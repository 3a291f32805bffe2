"""A grading kernel imports the checks package (its agent uses ``checks.wire``) but never runs a check: that import
must not load the task modules, which cost seconds of SciPy, matplotlib and the reproductions per kernel."""

import subprocess
import sys

PROBE = """
import sys
from rlfd_teach import checks as check
import rlfd_teach.checks.wire
HEAVY = ("rlfd_teach.checks.tasks", "rlfd_teach.checks.registry", "rlfd_teach.reproduce", "scipy.stats",
         "matplotlib.pyplot")
loaded = sorted(name for name in sys.modules if name.startswith(HEAVY))
print(loaded)
assert callable(check.progress) and check.demo_potential.name == "demo_potential"  # a task still loads on first use
assert "rlfd_teach.checks.registry" in sys.modules
"""


def test_importing_the_checks_loads_no_task_module_until_a_task_is_asked_for():
    done = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "[]", f"importing rlfd_teach.checks loaded: {done.stdout}"
