"""CI runs the browser tests for real, on the lock, for the lowest and the highest supported Python.

Weekly jobs add the full Run-All pass of the course notebooks in the browser, on the lock and on the newest versions.
"""

import re
import tomllib

import yaml

from .notebooks import ROOT, RUN_ALL_VARIABLE

#: The Pythons pyproject.toml's classifiers name (tests/test_packaging.py checks them against the README and the lock).
SUPPORTED_PYTHONS = sorted((c.rsplit(" ", 1)[-1] for c in tomllib.loads((ROOT / "pyproject.toml").read_text())
                            ["project"]["classifiers"] if re.search(r":: 3\.\d+$", c)), key=lambda v: int(v.split(".")[1]))
DEBIAN_PACKAGES = ("chromium", "bubblewrap")  # the browser tests; the grader's sandbox (/usr/bin/bwrap)
CI_MINUTES = 30
WEEKLY_MINUTES = 45


def workflow() -> dict:
    return yaml.safe_load((ROOT / ".github" / "workflows" / "ci.yml").read_text())


def test_ci_entry_point_installs_chromium_and_bubblewrap_and_requires_the_browser_tests():
    script = (ROOT / ".ci" / "run").read_text()
    for package, program in zip(DEBIAN_PACKAGES, ("/usr/bin/chromium", "/usr/bin/bwrap")):
        assert f"[ -x {program} ] || missing+=({package})" in script
    install, require, test = (script.index(text) for text in
                              ('apt-get install -y -qq "${missing[@]}"', "export RLFD_REQUIRE_BROWSER=1", "\nmake test"))
    assert install < require < test


def steps_of(job: dict) -> tuple[list[dict], list[str]]:
    return job["steps"], [step.get("run", "") for step in job["steps"]]


def test_the_main_job_runs_make_test_on_the_lowest_and_highest_python_and_uploads_the_screenshots():
    job = workflow()["jobs"]["test"]
    assert job["strategy"]["matrix"]["python"] == [SUPPORTED_PYTHONS[0], SUPPORTED_PYTHONS[-1]]
    assert job["container"] == "python:${{ matrix.python }}-bookworm"
    assert job["timeout-minutes"] <= CI_MINUTES
    steps, runs = steps_of(job)
    install = next(i for i, run in enumerate(runs) if "apt-get install" in run)
    assert all(package in runs[install].split() for package in DEBIAN_PACKAGES)
    test = next(i for i, run in enumerate(runs) if run.strip() == "make test")
    assert install < test and steps[test]["env"]["RLFD_REQUIRE_BROWSER"] == "1"
    assert RUN_ALL_VARIABLE not in steps[test]["env"]  # the course notebooks run once per push, in nbval
    upload = next(step for step in steps if step.get("uses", "").startswith("actions/upload-artifact"))
    assert upload["if"] == "always()" and upload["with"]["path"].rstrip("/") == "test-artifacts/browser"
    assert "requirements/lock.txt" in next(s for s in steps if "cache" in s.get("uses", ""))["with"]["key"]


def test_a_weekly_job_tries_the_newest_versions_without_gating():
    document = workflow()
    schedule = document[True]["schedule"]  # YAML 1.1 reads the key `on` as True
    assert re.fullmatch(r"\d+ \d+ \* \* \d", schedule[0]["cron"])
    newest, test = document["jobs"]["newest"], document["jobs"]["test"]
    assert newest["continue-on-error"] is True and "schedule" in newest["if"]
    assert test["if"] == "github.event_name != 'schedule'"
    steps, runs = steps_of(newest)
    assert any("make newest" == run.strip() for run in runs)
    assert all(package in next(run for run in runs if "apt-get install" in run).split() for package in DEBIAN_PACKAGES)
    assert newest["timeout-minutes"] <= WEEKLY_MINUTES
    assert next(step for step in steps if step.get("run", "").strip() == "make newest")["env"] == {
        "RLFD_REQUIRE_BROWSER": "1", RUN_ALL_VARIABLE: "1"}
    rule = re.search(r"^newest:\n((?:\t.*\n)+)", (ROOT / "Makefile").read_text(), re.M).group(1)
    assert "-r $(LOCK)" not in rule and "--upgrade" in rule and "$(EVERY_TEST)" in rule


def test_screenshots_are_not_committed():
    assert "test-artifacts/" in (ROOT / ".gitignore").read_text().split()


def test_a_weekly_job_runs_every_course_notebook_with_widgets_in_the_browser_on_the_lock():
    document = workflow()
    job = document["jobs"]["run-all"]
    assert job["if"] == document["jobs"]["newest"]["if"] and "continue-on-error" not in job
    assert job["container"] == f"python:{SUPPORTED_PYTHONS[-1]}-bookworm" and job["timeout-minutes"] <= WEEKLY_MINUTES
    steps, runs = steps_of(job)
    install = next(i for i, run in enumerate(runs) if "apt-get install" in run)
    test = next(i for i, run in enumerate(runs) if run.strip() == "make test")
    assert all(package in runs[install].split() for package in DEBIAN_PACKAGES) and install < test
    assert steps[test]["env"] == {"RLFD_REQUIRE_BROWSER": "1", RUN_ALL_VARIABLE: "1"}
    upload = next(step for step in steps if step.get("uses", "").startswith("actions/upload-artifact"))
    assert upload["if"] == "always()" and upload["with"]["path"].rstrip("/") == "test-artifacts/browser"
