"""A numeric environment unlike the one the notebooks' outputs were stored in, and a Jupyter kernel that runs in it.

``make test`` runs nbval in the kernel :data:`KERNEL_NAME` (``--nbval-kernel-name rlfd-perturbed``), so every
stored output is compared, once, with an execution under these perturbations:

- ``NPY_DISABLE_CPU_FEATURES``: numpy's highest SIMD targets this CPU has (AVX-512 where there is any, else the
  highest tier, e.g. AVX2, read from numpy's own feature tables), so numpy takes the code paths of an older CPU;
- ``OPENBLAS_CORETYPE``: an older OpenBLAS kernel (Haswell: AVX2, what an AMD Zen machine runs);
- ``NUMBA_CPU_NAME=generic``: numba compiles for a generic x86-64 (no host features).  numba's cache index is
  keyed by CPU name and features (``codegen.magic_tuple()``), so no machine code compiled for this CPU is reused.

The kernel also gets an empty ``RLFD_TEACH_CACHE`` of its own: the trial cache's key does not hold numba's CPU
or OpenBLAS's core, so a result cached by an unperturbed run could otherwise hide a difference.

The root ``conftest.py`` writes the kernel spec once per pytest run (:func:`install`); the kernel is the
current interpreter's ipykernel, exactly what ``--nbval-current-env`` starts, plus the environment above.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

KERNEL_NAME = "rlfd-perturbed"
OPENBLAS_OLDER_CORE = "Haswell"
#: Set to the folder holding the kernel spec by :func:`install` (xdist workers inherit it and install nothing).
FOLDER_VARIABLE = "RLFD_TEACH_PERTURBED_KERNEL"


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
    """:func:`highest_simd_features` of this CPU, from numpy's tables."""
    from numpy._core import _multiarray_umath

    return highest_simd_features(_multiarray_umath.__cpu_features__, list(_multiarray_umath.__cpu_dispatch__))


def perturbations() -> dict[str, dict[str, str]]:
    """Each perturbation of the numeric environment by name, as the variables that make it."""
    return {
        "numpy-simd": {"NPY_DISABLE_CPU_FEATURES": " ".join(numpy_highest_simd_features())},
        "openblas-core": {"OPENBLAS_CORETYPE": OPENBLAS_OLDER_CORE},
        "numba-cpu": {"NUMBA_CPU_NAME": "generic"},
    }


def perturbed_variables(cache: Path) -> dict[str, str]:
    """Every perturbation's variables, and ``cache`` as the kernel's ``RLFD_TEACH_CACHE``."""
    variables = {name: value for perturbation in perturbations().values() for name, value in perturbation.items()}
    return {**variables, "RLFD_TEACH_CACHE": str(cache)}


def write_kernelspec(folder: Path) -> Path:
    """Write the kernel spec :data:`KERNEL_NAME` under ``folder/kernels`` (a ``JUPYTER_PATH`` entry); its file."""
    import ipykernel.kernelspec

    spec = ipykernel.kernelspec.get_kernel_dict()  # this interpreter's ipykernel, as --nbval-current-env starts it
    spec["display_name"] = "Python 3 (perturbed numeric environment)"
    spec["env"] = perturbed_variables(folder / "cache")
    path = folder / "kernels" / KERNEL_NAME / "kernel.json"
    path.parent.mkdir(parents=True)
    path.write_text(json.dumps(spec, indent=1), encoding="utf-8")
    return path


def install(folder: Path) -> None:
    """Write the kernel spec into ``folder`` and put ``folder`` first on ``JUPYTER_PATH`` (for child processes too)."""
    write_kernelspec(folder)
    os.environ[FOLDER_VARIABLE] = str(folder)
    os.environ["JUPYTER_PATH"] = os.pathsep.join(filter(None, [str(folder), os.environ.get("JUPYTER_PATH")]))
