"""Set-up: the lock, pyproject's ranges and environment.yml agree; the two commands; the CI entry point."""

import json
import re
import subprocess
from pathlib import Path

import pytest
import tomllib
import yaml
from packaging.markers import Marker
from packaging.specifiers import SpecifierSet

ROOT = Path(__file__).resolve().parents[1]
LOCK = ROOT / "requirements" / "lock.txt"
#: The Pythons the README promises and the lock covers (CI tests the lowest and the highest).
SUPPORTED_PYTHONS = ("3.11", "3.12", "3.13")


def normalised(name: str) -> str:
    """PEP 503's name: ``Jupyter_Client`` -> ``jupyter-client``."""
    return re.sub(r"[-_.]+", "-", name).lower()


def parse_requirement(text: str) -> tuple[str, str]:
    """('numpy', '<3,>=1.24') from 'numpy>=1.24,<3' or 'numpy >=1.24,<3' (markers dropped)."""
    text = text.split(";")[0].strip()
    match = re.fullmatch(r"([A-Za-z0-9_.\-]+)\s*(.*)", text)
    name, bounds = normalised(match.group(1)), match.group(2).replace(" ", "")
    return name, ",".join(sorted(filter(None, bounds.split(","))))


def pyproject() -> dict:
    return tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]


def pyproject_requirements() -> dict[str, str]:
    """Every dependency and extra as {name: bounds}, without the extras' references to the package itself."""
    project = pyproject()
    requirements = list(project["dependencies"])
    for extra in project["optional-dependencies"].values():
        requirements += extra
    parsed = dict(parse_requirement(r) for r in requirements)
    parsed.pop(project["name"], None)
    return parsed


def conda_requirements() -> dict[str, str]:
    environment = yaml.safe_load((ROOT / "environment.yml").read_text())
    assert environment["channels"] == ["conda-forge"]
    entries = [d for d in environment["dependencies"] if isinstance(d, str)]
    return dict(parse_requirement(d) for d in entries if not d.startswith(("python", "pip")))


def lock_pins(text: str, python: str) -> dict[str, str]:
    """{name: version} of every ``name==version [; marker]`` line of a lock that applies to Linux on ``python``."""
    environment = {"python_version": python, "python_full_version": f"{python}.0", "sys_platform": "linux",
                   "platform_system": "Linux", "os_name": "posix", "implementation_name": "cpython",
                   "platform_machine": "x86_64", "platform_python_implementation": "CPython"}
    pins = {}
    for line in text.splitlines():
        match = re.match(r"([A-Za-z0-9_.\-]+)==([^\s;\\]+)\s*(?:;\s*([^\\]+))?", line)
        if match and (match.group(3) is None or Marker(match.group(3).strip()).evaluate(environment)):
            name = normalised(match.group(1))
            assert name not in pins, f"{name} is pinned twice for Python {python}: {pins[name]}, {match.group(2)}"
            pins[name] = match.group(2)
    return pins


def test_environment_yml_lists_the_same_names_as_pyproject():
    ours, conda = pyproject_requirements(), conda_requirements()
    assert sorted(set(ours) - set(conda)) == [], "in pyproject.toml but not in environment.yml"
    assert sorted(set(conda) - set(ours)) == [], "in environment.yml but not in pyproject.toml"


@pytest.mark.parametrize("python", SUPPORTED_PYTHONS)
def test_the_lock_pins_every_dependency_within_pyprojects_range(python):
    pins = lock_pins(LOCK.read_text(), python)
    for name, bounds in pyproject_requirements().items():
        assert name in pins, f"{name} (pyproject.toml) is not in {LOCK.name} for Python {python}: run `make lock`"
        assert pins[name] in SpecifierSet(bounds), (
            f"{LOCK.name} pins {name}=={pins[name]}, outside pyproject's {bounds!r}: run `make lock`")


@pytest.mark.parametrize("python", SUPPORTED_PYTHONS)
def test_environment_yml_pins_the_versions_of_the_lock(python):
    pins, conda = lock_pins(LOCK.read_text(), python), conda_requirements()
    differing = {name: (pins.get(name), bounds) for name, bounds in conda.items() if bounds != f"=={pins.get(name)}"}
    assert differing == {}, (f"environment.yml differs from {LOCK.name} (lock, environment.yml): "
                             "copy the lock's versions")


def test_every_pin_of_the_lock_has_hashes():
    blocks = re.split(r"\n(?=[A-Za-z0-9])", LOCK.read_text().split("\n", 2)[2])
    assert len(blocks) > 100
    unhashed = [block.split()[0] for block in blocks if "--hash=sha256:" not in block]
    assert unhashed == []


def test_the_lock_says_how_to_refresh_it_and_covers_the_supported_pythons():
    header = LOCK.read_text().splitlines()[:2]
    assert header[1].strip() == "#    make lock"
    lock_rule = re.search(r"^lock:\n((?:\t.*\n)+)", (ROOT / "Makefile").read_text(), re.M).group(1)
    assert "--universal" in lock_rule and "--generate-hashes" in lock_rule
    assert f"--python-version {SUPPORTED_PYTHONS[0]}" in lock_rule
    assert pyproject()["requires-python"] == f">={SUPPORTED_PYTHONS[0]}"
    classifiers = {c.rsplit(" ", 1)[-1] for c in pyproject()["classifiers"] if re.search(r":: 3\.\d+$", c)}
    assert classifiers == set(SUPPORTED_PYTHONS)
    readme = (ROOT / "README.md").read_text()
    assert f"Python {SUPPORTED_PYTHONS[0]} to {SUPPORTED_PYTHONS[-1]}" in readme and "make lock" in readme


def test_setup_installs_exactly_the_lock_then_the_package_without_dependencies():
    makefile = (ROOT / "Makefile").read_text()
    stamp = re.search(r"^\$\(STAMP\): (.*)\n((?:\t.*\n)+)", makefile, re.M)
    assert set(stamp.group(1).split()) == {"$(LOCK)", "pyproject.toml"}
    installs = [line for line in stamp.group(2).splitlines() if "pip install" in line]
    assert len(installs) == 2
    assert "--require-hashes" in installs[0] and "-r $(LOCK)" in installs[0]
    assert "--no-deps" in installs[1] and "-e ." in installs[1]
    assert "LOCK   := requirements/lock.txt" in makefile


def test_the_comparison_catches_a_drift():
    assert parse_requirement("numpy>=1.24,<3") == parse_requirement("numpy >=1.24,<3")
    assert parse_requirement("numpy>=1.24") != parse_requirement("numpy >=1.25")
    assert parse_requirement("scikit_learn>=1.3")[0] == "scikit-learn"
    lock = ("numpy==2.4.6 ; python_full_version < '3.12' \\\n    --hash=sha256:00\n"
            "numpy==2.5.5 ; python_full_version >= '3.12' \\\n    --hash=sha256:11\n"
            "appnope==1.0 ; sys_platform == 'darwin' \\\n    --hash=sha256:22\n"
            "jupyter_client==8.10.0 \\\n    --hash=sha256:33\n")
    assert lock_pins(lock, "3.11") == {"numpy": "2.4.6", "jupyter-client": "8.10.0"}
    assert lock_pins(lock, "3.13") == {"numpy": "2.5.5", "jupyter-client": "8.10.0"}
    with pytest.raises(AssertionError, match="pinned twice"):
        lock_pins("numpy==1 \\\nnumpy==2 \\\n", "3.11")


def test_runtime_dependencies_named_by_the_design():
    names = set(pyproject_requirements())
    for needed in ["numpy", "gymnasium", "matplotlib", "ipywidgets", "jupyterlab", "ipykernel",
                   "scikit-learn", "numba", "joblib", "tqdm", "pytest", "nbval", "pytest-xdist", "pyyaml"]:
        assert needed in names


def test_two_commands_and_ci_entry_point():
    makefile = (ROOT / "Makefile").read_text()
    assert re.search(r"^lab: setup$", makefile, re.M) and re.search(r"^test: setup$", makefile, re.M)
    assert re.search(r"^\t\$\(BIN\)/jupyter lab \$\(LAB_OPTIONS\)", makefile, re.M)
    # conda's route: the same options, the environment's own jupyter, no .venv set-up
    assert re.search(r"^lab-here:$\n\tjupyter lab \$\(LAB_OPTIONS\) \$\(ALLOW_ROOT\)$", makefile, re.M)
    assert "make test" in (ROOT / ".ci" / "run").read_text()
    readme = (ROOT / "README.md").read_text()
    assert "make lab" in readme and "make test" in readme


def test_console_script_is_declared_and_runs(capsys):
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert project["scripts"]["rlfd-teach"] == "rlfd_teach.cli:main"
    from rlfd_teach.cli import main

    with pytest.raises(SystemExit) as exit_info:
        main(["--help"])
    assert exit_info.value.code == 0
    assert "bench" in capsys.readouterr().out


def test_make_lab_serves_the_repository_from_the_welcome_notebook_without_the_news_prompt():
    options = subprocess.run(["make", "-s", "--no-print-directory", "-C", str(ROOT),
                              "--eval=show: ; @printf '%s\\n' $(LAB_OPTIONS)", "show"],
                             capture_output=True, text=True, check=True).stdout.splitlines()
    assert f"--ServerApp.root_dir={ROOT}" in options
    assert "--LabApp.default_url=/lab/tree/notebooks/00_welcome.ipynb" in options
    assert (ROOT / "notebooks" / "00_welcome.ipynb").is_file()
    settings_dir = next(o.split("=", 1)[1] for o in options if o.startswith("--LabApp.app_settings_dir="))
    overrides = json.loads((Path(settings_dir) / "overrides.json").read_text())
    assert overrides["@jupyterlab/apputils-extension:notification"] == {"fetchNews": "false", "checkForUpdates": False}


@pytest.mark.parametrize("folder", ["notebooks", "exercises", "solutions", "tests"])
def test_course_folders_exist(folder):
    assert (ROOT / folder).is_dir()
