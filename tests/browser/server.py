"""A JupyterLab server for the browser tests, started the way ``make lab`` starts it.

The course's options come from the Makefile itself (``LAB_OPTIONS``: the repository as the root,
the welcome notebook first, ``jupyter/overrides.json``), read with ``make`` in a throwaway copy of
the repository, so the tests see what a student sees.  Added for the tests only: loopback, a free
port, no token, no browser, the application exposed to the page for reading state.

Everything else the server reads or writes besides the notebooks lives in one throwaway folder
(``JUPYTER_CONFIG_DIR``, ``JUPYTERLAB_SETTINGS_DIR``, ``JUPYTERLAB_WORKSPACES_DIR``,
``JUPYTER_RUNTIME_DIR``, ``IPYTHONDIR``), so a student's own settings neither leak in nor get
changed.  The server runs in its own process group; :meth:`JupyterLab.stop` shuts the
kernels down and kills that group, then each kernel left (kernels start their own session;
they are found by their connection files, which lie in our runtime folder).
"""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

#: Lab settings for the tests only: every cell attached to the DOM (no windowing), no autosave racing
#: the tests.  (No news prompt and no update check is the course's own setting, from ``make lab``.)
LAB_SETTINGS = {
    "@jupyterlab/notebook-extension/tracker": {"windowingMode": "none"},
    "@jupyterlab/docmanager-extension/plugin": {"autosave": False},
}
#: The debugger extension logs a console error on every kernel restart ("Could not restore the
#: debugger state"); it is not part of the course, so it is switched off rather than excused.
PAGE_CONFIG = {"disabledExtensions": {"@jupyterlab/debugger-extension": True}}
START_TIMEOUT = 180.0  # a loaded 2-core machine took over 60 s (nbgrader's extension alone 10 s to import)


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def write_json(path: Path, content: dict) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(content, indent=1))


def lab_environment(home: Path) -> dict[str, str]:
    """The server's environment: ours, with every Jupyter and IPython folder inside ``home``."""
    folders = {"JUPYTER_CONFIG_DIR": "config", "JUPYTERLAB_SETTINGS_DIR": "settings",
               "JUPYTERLAB_WORKSPACES_DIR": "workspaces", "JUPYTER_RUNTIME_DIR": "runtime", "IPYTHONDIR": "ipython"}
    for name, settings in LAB_SETTINGS.items():
        write_json(home / "settings" / f"{name}.jupyterlab-settings", settings)
    write_json(home / "config" / "labconfig" / "page_config.json", PAGE_CONFIG)
    return {**os.environ, **{variable: str(home / folder) for variable, folder in folders.items()}}


def course_lab_options(repository: Path) -> list[str]:
    """The options ``make lab`` passes to ``jupyter lab`` in ``repository`` (its Makefile's ``LAB_OPTIONS``)."""
    show = "rlfd-show-lab-options: ; @printf '%s\\n' $(LAB_OPTIONS)"
    output = subprocess.run(["make", "-s", "--no-print-directory", "-C", str(repository), f"--eval={show}",
                             "rlfd-show-lab-options"], capture_output=True, text=True, check=True).stdout
    return output.splitlines()


def pids_running(text: str) -> list[int]:
    """Processes whose command line contains ``text`` (from /proc; empty where there is none)."""
    found = []
    for cmdline in Path("/proc").glob("[0-9]*/cmdline"):
        try:
            if text in cmdline.read_bytes().decode(errors="replace"):
                found.append(int(cmdline.parent.name))
        except OSError:
            continue
    return found


def kill_group(pgid: int, sig: int) -> None:
    try:
        os.killpg(pgid, sig)
    except (ProcessLookupError, PermissionError):
        pass


class JupyterLab:
    """``jupyter lab`` as ``make lab`` runs it in ``repository``, at ``http://127.0.0.1:<free port>/``, until :meth:`stop`.

    Parameters
    ----------
    repository : Path
        A throwaway copy of the repository: its Makefile, ``jupyter/`` and folders of notebooks.
    home : Path
        A throwaway folder for the server's config, settings, workspaces and runtime files.
    log : Path
        Where the server's output goes (read it when a test fails).
    """

    def __init__(self, repository: Path, home: Path, log: Path):
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        command = [sys.executable, "-m", "jupyterlab", *course_lab_options(repository), "--no-browser",
                   "--ServerApp.ip=127.0.0.1", f"--ServerApp.port={self.port}", "--ServerApp.port_retries=0",
                   "--ServerApp.token=", "--LabApp.expose_app_in_browser=True"]
        if os.geteuid() == 0:
            command.append("--allow-root")
        self.log = log
        self.runtime_dir = home / "runtime"
        with open(log, "wb") as output:
            self.process = subprocess.Popen(command, env=lab_environment(home), stdin=subprocess.DEVNULL,
                                            stdout=output, stderr=subprocess.STDOUT, start_new_session=True)
        try:
            self.wait_until_up()
        except BaseException:
            self.stop()
            raise

    def api(self, path: str, method: str = "GET", timeout: float = 5.0, prefix: str = "api"):
        """The server's REST API (``prefix="lab/api"`` for JupyterLab's own, e.g. its settings)."""
        request = urllib.request.Request(f"{self.url}/{prefix}/{path}", method=method)
        with urllib.request.urlopen(request, timeout=timeout) as response:
            body = response.read()
        return json.loads(body) if body else None

    def wait_until_up(self) -> None:
        deadline = time.monotonic() + START_TIMEOUT
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise RuntimeError(f"jupyter lab exited with {self.process.returncode}:\n{self.log.read_text()}")
            try:
                self.api("status", timeout=1.0)
                return
            except OSError:
                time.sleep(0.25)
        raise RuntimeError(f"jupyter lab did not answer within {START_TIMEOUT:.0f} s:\n{self.log.read_text()}")

    def shut_down_kernels(self) -> None:
        """Shut down every kernel (and session) of the server, best effort."""
        try:
            for session in self.api("sessions"):
                self.api(f"sessions/{session['id']}", method="DELETE", timeout=10.0)
            for kernel in self.api("kernels"):
                self.api(f"kernels/{kernel['id']}", method="DELETE", timeout=10.0)
        except OSError:
            pass

    def stop(self) -> None:
        """Stop the server and everything it started, also if it hangs."""
        if self.process.poll() is None:
            self.shut_down_kernels()
        kernels = pids_running(str(self.runtime_dir))  # `-f <runtime>/kernel-<id>.json`; each leads its group
        kill_group(self.process.pid, signal.SIGTERM)
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            kill_group(self.process.pid, signal.SIGKILL)
            self.process.wait(timeout=10)
        for pid in kernels:
            kill_group(pid, signal.SIGKILL)
