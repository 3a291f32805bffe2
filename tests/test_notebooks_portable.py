"""The stored notebook outputs hold on other CPUs and BLAS builds, proved on this one machine.

Every notebook of ``notebooks/`` and ``solutions/`` is executed again, in a child pytest with nbval
(the same rules and sanitiser as ``make test``, two workers), under a numeric environment that
differs from the one the outputs were stored in:

- ``NPY_DISABLE_CPU_FEATURES``: numpy's highest SIMD targets this CPU has (AVX-512 here, read from
  numpy's own feature tables), so numpy takes the code paths of an older CPU;
- ``OPENBLAS_CORETYPE``: an older OpenBLAS kernel (Haswell: AVX2, what an AMD Zen machine runs);
- ``NUMBA_CPU_NAME=generic``: numba compiles for a generic x86-64 (no host features).  numba's cache
  index is keyed by CPU name and features (``codegen.magic_tuple()``), so no machine code compiled
  for this CPU is reused; the child gets an empty ``RLFD_TEACH_CACHE`` all the same, so no trial
  result cached by an unperturbed run hides a difference either.

It takes minutes (a fresh numba cache; in ``make test`` it is usually the last test to finish, so its child
uses two workers of its own); ``pytest -m portability`` runs it alone.
"""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOK_FOLDERS = ("notebooks", "solutions")
OPENBLAS_OLDER_CORE = "Haswell"
CHILD_TIMEOUT_S = 1800

pytestmark = pytest.mark.portability


def highest_simd_features(features: dict[str, bool], dispatch: list[str]) -> list[str]:
    """The highest tier of numpy's dispatched SIMD targets that the CPU has.

    ``features`` is numpy's ``__cpu_features__`` (name -> the CPU has it) and ``dispatch`` its
    ``__cpu_dispatch__`` (the targets numpy chooses among at run time, lowest first).  The AVX-512
    family (``AVX512_SKX``, ``X86_V4``, ...) when the CPU has any of it, else the highest target found
    (``AVX2`` on an AVX2 machine, ``ASIMDHP`` on an arm64 one); empty when numpy dispatches nothing.
    """
    found = [name for name in dispatch if features.get(name)]
    avx512 = [name for name in found if "512" in name or name == "X86_V4"]
    return avx512 or found[-1:]


def numpy_highest_simd_features() -> list[str]:
    from numpy._core import _multiarray_umath

    return highest_simd_features(_multiarray_umath.__cpu_features__, list(_multiarray_umath.__cpu_dispatch__))


def perturbations() -> dict[str, dict[str, str]]:
    """Each perturbation of the numeric environment by name, as the variables that make it."""
    return {
        "numpy-simd": {"NPY_DISABLE_CPU_FEATURES": " ".join(numpy_highest_simd_features())},
        "openblas-core": {"OPENBLAS_CORETYPE": OPENBLAS_OLDER_CORE},
        "numba-cpu": {"NUMBA_CPU_NAME": "generic"},
    }


def perturbed_environment(names: list[str], cache: Path) -> dict[str, str]:
    """Our environment with the perturbations ``names`` applied and an empty cache folder."""
    environment = {**os.environ, "RLFD_TEACH_CACHE": str(cache)}
    for name in names:
        environment.update(perturbations()[name])
    return environment


#: What the child reports of its numeric environment: numpy's SIMD targets in use, numba's CPU, BLAS's core.
_REPORT = """
import json, numba, threadpoolctl
from numpy._core import _multiarray_umath as umath
blas = [lib.get("architecture") for lib in threadpoolctl.threadpool_info() if lib.get("internal_api") == "openblas"]
print(json.dumps({"simd": [n for n in umath.__cpu_dispatch__ if umath.__cpu_features__.get(n)],
                  "numba_cpu": numba.config.CPU_NAME, "numba_features": numba.config.CPU_FEATURES, "blas": blas}))
"""


def failed_cells(pytest_output: str) -> list[str]:
    """``notebooks/03_reward_shaping.ipynb::Cell 5`` for every cell nbval reports as FAILED."""
    return re.findall(r"^FAILED (\S+::Cell \d+)", pytest_output, re.M)


def run_notebooks(environment: dict[str, str]) -> tuple[int, str]:
    """nbval over every notebook, the way ``make test`` runs it (two workers, one per notebook): (exit code, output).

    The child runs in its own process group, killed whole if it outlives :data:`CHILD_TIMEOUT_S`; the
    test then fails with what it had reported so far.
    """
    command = [sys.executable, "-m", "pytest", "-n", "2", "--dist", "loadscope", "-q", "-rf", "-p", "no:cacheprovider",
               "--nbval", "--nbval-current-env", "--nbval-sanitize-with", "tests/nbval_sanitize.cfg", *NOTEBOOK_FOLDERS]
    with subprocess.Popen(command, cwd=ROOT, env=environment, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True, start_new_session=True) as child:
        try:
            output, _ = child.communicate(timeout=CHILD_TIMEOUT_S)
        except subprocess.TimeoutExpired:
            os.killpg(child.pid, signal.SIGKILL)
            output, _ = child.communicate()
            pytest.fail(f"nbval did not finish within {CHILD_TIMEOUT_S} s; so far:\n{output[-4000:]}")
    return child.returncode, output


def test_the_highest_simd_tier_is_chosen():
    skylake = {"AVX2": True, "FMA3": True, "AVX512F": True, "AVX512_SKX": True, "AVX512_ICL": False}
    assert highest_simd_features(skylake, ["AVX2", "FMA3", "AVX512F", "AVX512_SKX", "AVX512_ICL"]) == [
        "AVX512F", "AVX512_SKX"]
    assert highest_simd_features({"X86_V3": True, "X86_V4": True}, ["X86_V3", "X86_V4", "AVX512_ICL"]) == ["X86_V4"]
    assert highest_simd_features({"X86_V3": True, "X86_V4": False}, ["X86_V3", "X86_V4"]) == ["X86_V3"]
    assert highest_simd_features({"ASIMDHP": True, "ASIMDFHM": False}, ["ASIMDHP", "ASIMDFHM"]) == ["ASIMDHP"]
    assert highest_simd_features({}, []) == []


def test_failed_cells_are_read_from_pytests_summary():
    output = ("FAILED notebooks/03_reward_shaping.ipynb::Cell 5\nFAILED solutions/09_mario.ipynb::Cell 8\n"
              "12 passed, 2 failed")
    assert failed_cells(output) == ["notebooks/03_reward_shaping.ipynb::Cell 5", "solutions/09_mario.ipynb::Cell 8"]


def test_the_perturbed_environment_takes_effect(tmp_path):
    """The child really runs another numeric environment (else the test below could not fail)."""
    unperturbed = subprocess.run([sys.executable, "-c", _REPORT], capture_output=True, text=True, check=True,
                                 env=perturbed_environment([], tmp_path))
    perturbed = subprocess.run([sys.executable, "-c", _REPORT], capture_output=True, text=True, check=True,
                               env=perturbed_environment(list(perturbations()), tmp_path))
    before, after = json.loads(unperturbed.stdout), json.loads(perturbed.stdout)
    disabled = numpy_highest_simd_features()
    assert disabled, "numpy dispatches no SIMD target on this CPU: nothing to switch off"
    assert set(disabled) <= set(before["simd"]) and not set(disabled) & set(after["simd"])
    assert (after["numba_cpu"], after["numba_features"]) == ("generic", "")
    assert after["blas"] and all(core.lower() == OPENBLAS_OLDER_CORE.lower() for core in after["blas"]), after


def test_stored_outputs_hold_under_a_perturbed_numeric_environment(tmp_path):
    names = list(perturbations())
    returncode, output = run_notebooks(perturbed_environment(names, tmp_path / "cache"))
    summary = "\n".join(output.strip().splitlines()[-40:])
    assert returncode == 0, (
        f"with {', '.join(f'{k}={v}' for name in names for k, v in perturbations()[name].items())} "
        f"these stored outputs changed: {failed_cells(output)}\n{summary}")
    assert re.search(r"\d+ passed", summary), summary
