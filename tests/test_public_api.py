"""The curated top-level API: ``from rlfd_teach import ...`` gives each name from its one home, loaded on demand."""

import importlib
import inspect
import subprocess
import sys

import pytest

import rlfd_teach


@pytest.mark.parametrize("name", sorted(rlfd_teach.PUBLIC_API))
def test_every_public_name_is_the_object_of_its_home_module(name):
    home = importlib.import_module(rlfd_teach.PUBLIC_API[name])
    assert getattr(rlfd_teach, name) is getattr(home, name)
    value = getattr(rlfd_teach, name)
    if inspect.isfunction(value) or inspect.isclass(value):
        assert value.__doc__, f"{name} has no docstring"


def test_public_modules_and_the_notebooks_check_import():
    from rlfd_teach import checks as check
    from rlfd_teach import shipped, widgets

    assert check is importlib.import_module("rlfd_teach.checks") and hasattr(check, "shaping_reward")
    assert shipped.__name__ == "rlfd_teach.reproduce.shipped" and widgets.__name__ == "rlfd_teach.widgets"
    assert set(rlfd_teach.__all__) == set(rlfd_teach.PUBLIC_API) | set(rlfd_teach.PUBLIC_MODULES)


def test_an_unknown_name_is_a_clear_error():
    with pytest.raises(AttributeError, match="has no attribute 'sigma'; the public API is rlfd_teach.__all__"):
        getattr(rlfd_teach, "sigma")


def test_importing_the_package_loads_no_heavy_module():
    """``import rlfd_teach`` (every joblib worker does it) loads neither widgets, figures nor scikit-learn."""
    code = ("import sys, rlfd_teach; heavy = [m for m in ('rlfd_teach.widgets', 'rlfd_teach.reproduce', 'matplotlib', "
            "'sklearn', 'ipywidgets') if m in sys.modules]; print(heavy)")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "[]"
