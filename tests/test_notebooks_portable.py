"""The stored notebook outputs hold on other CPUs and BLAS builds, proved on this one machine.

``make test`` runs nbval -- the one execution of every notebook -- in the kernel ``rlfd-perturbed``
(:mod:`numeric_perturbation`): numpy without its highest SIMD targets, an older OpenBLAS core, numba
compiling for a generic CPU, an empty trial cache.  A stored output that holds only on this CPU's
code paths fails there.  These tests prove that the gate is real: the perturbation takes effect in a
child process, the kernel nbval starts by that name runs in it, and ``make test`` asks for that kernel.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
from jupyter_client.kernelspec import KernelSpecManager
from jupyter_client.manager import start_new_kernel
from numeric_perturbation import (
    FOLDER_VARIABLE,
    KERNEL_NAME,
    OPENBLAS_OLDER_CORE,
    highest_simd_features,
    numpy_highest_simd_features,
    perturbed_variables,
    write_kernelspec,
)

ROOT = Path(__file__).resolve().parents[1]
KERNEL_TIMEOUT_S = 120

pytestmark = pytest.mark.portability

#: What a process reports of its numeric environment: numpy's SIMD targets in use, numba's CPU, BLAS's core.
_REPORT = """
import json, os, numba, threadpoolctl
from numpy._core import _multiarray_umath as umath
blas = [lib.get("architecture") for lib in threadpoolctl.threadpool_info() if lib.get("internal_api") == "openblas"]
print(json.dumps({"simd": [n for n in umath.__cpu_dispatch__ if umath.__cpu_features__.get(n)],
                  "numba_cpu": numba.config.CPU_NAME, "numba_features": numba.config.CPU_FEATURES, "blas": blas,
                  "cache": os.environ.get("RLFD_TEACH_CACHE")}))
"""


def report(environment: dict[str, str]) -> dict:
    """:data:`_REPORT` of a child Python started with ``environment``."""
    child = subprocess.run([sys.executable, "-c", _REPORT], capture_output=True, text=True, check=True, env=environment)
    return json.loads(child.stdout)


def assert_perturbed(before: dict, after: dict) -> None:
    """``after`` (a report) runs with every perturbation applied to ``before`` (an unperturbed one)."""
    disabled = numpy_highest_simd_features()
    assert disabled, "numpy dispatches no SIMD target on this CPU: nothing to switch off"
    assert set(disabled) <= set(before["simd"]) and not set(disabled) & set(after["simd"]), (before, after)
    assert (after["numba_cpu"], after["numba_features"]) == ("generic", "")
    assert after["blas"] and all(core.lower() == OPENBLAS_OLDER_CORE.lower() for core in after["blas"]), after


def test_the_highest_simd_tier_is_chosen():
    skylake = {"AVX2": True, "FMA3": True, "AVX512F": True, "AVX512_SKX": True, "AVX512_ICL": False}
    assert highest_simd_features(skylake, ["AVX2", "FMA3", "AVX512F", "AVX512_SKX", "AVX512_ICL"]) == [
        "AVX512F", "AVX512_SKX"]
    assert highest_simd_features({"X86_V3": True, "X86_V4": True}, ["X86_V3", "X86_V4", "AVX512_ICL"]) == ["X86_V4"]
    assert highest_simd_features({"X86_V3": True, "X86_V4": False}, ["X86_V3", "X86_V4"]) == ["X86_V3"]
    assert highest_simd_features({"ASIMDHP": True, "ASIMDFHM": False}, ["ASIMDHP", "ASIMDFHM"]) == ["ASIMDHP"]
    assert highest_simd_features({}, []) == []


def test_the_perturbed_environment_takes_effect(tmp_path):
    """A child process with the kernel's variables really runs another numeric environment."""
    unperturbed = {name: value for name, value in os.environ.items() if name not in perturbed_variables(tmp_path)}
    assert_perturbed(report(unperturbed), report({**unperturbed, **perturbed_variables(tmp_path / "cache")}))


def test_the_kernel_spec_is_this_interpreter_with_the_perturbation(tmp_path):
    written = write_kernelspec(tmp_path)
    spec = KernelSpecManager(kernel_dirs=[str(tmp_path / "kernels")]).get_kernel_spec(KERNEL_NAME)
    assert written.parent == Path(spec.resource_dir)
    assert spec.argv[:3] == [sys.executable, "-m", "ipykernel_launcher"]
    assert spec.env == perturbed_variables(tmp_path / "cache")


def test_the_kernel_nbval_starts_by_name_runs_perturbed_with_an_empty_cache_of_its_own():
    """The spec the root conftest.py installed, started the way nbval starts a kernel (jupyter_client, by name)."""
    manager, client = start_new_kernel(kernel_name=KERNEL_NAME, startup_timeout=KERNEL_TIMEOUT_S)
    printed = []

    def keep_printed(message):
        if message["msg_type"] == "stream":
            printed.append(message["content"]["text"])

    try:
        reply = client.execute_interactive(_REPORT, timeout=KERNEL_TIMEOUT_S, output_hook=keep_printed)
    finally:
        client.stop_channels()
        manager.shutdown_kernel(now=True)
    assert reply["content"]["status"] == "ok", reply["content"]
    in_kernel = json.loads("".join(printed))
    assert_perturbed(report(dict(os.environ)), in_kernel)
    written_this_run = Path(os.environ[FOLDER_VARIABLE]) / "cache"  # a fresh temporary folder of this run
    assert in_kernel["cache"] == str(written_this_run) != os.environ.get("RLFD_TEACH_CACHE")


def test_make_test_runs_nbval_in_the_perturbed_kernel():
    makefile = (ROOT / "Makefile").read_text()
    nbval = re.search(r"^NBVAL\s*:=(.*)$", makefile, re.M).group(1).split()
    assert nbval[:1] == ["--nbval"] and "--nbval-current-env" not in nbval
    assert nbval[nbval.index("--nbval-kernel-name") + 1] == KERNEL_NAME
    assert "$(NBVAL)" in re.search(r"^EVERY_TEST\s*:=(.*)$", makefile, re.M).group(1)
