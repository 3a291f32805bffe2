"""Run one submission in a fresh sandboxed kernel and bring back what its functions return.

For every attempt at a submission :func:`~rlfd_teach.grading.kernel.sandboxed_kernel`
starts a fresh kernel in a sandbox of its own (bubblewrap's namespaces, an
unprivileged user, memory, CPU, process, file-size and disk limits, Landlock as a
second wall; or a :class:`~rlfd_teach.grading.pool.KernelPool` hands over one
it started ahead, used for that attempt alone), and we execute the notebook's cells in it one by one with
nbclient, each under a time limit and all under a total one.  The instructor's check
cells are not executed; instead, for each task, the grader's agent in the kernel
(:mod:`rlfd_teach.grading.agent`, started before any student code and out of
reach of its cells) calls the student's function on the grading inputs and
sends back the outcomes as signed data, which we read here.

A cell that raises is recorded and execution goes on (as it would for the
student).  A cell that ends the kernel (``os._exit``, ``exit()``, a crash) or
leaves it stuck past its time limit is recorded, and the notebook runs again in
a new kernel without that cell, so the functions the student did write are
still graded.

Tampering with the grader's channel is a forged result (:data:`FORGED`), and
a forged result earns nothing, for any task: an answer not signed by the agent,
an agent that finds the public channel (``rlfd_teach.checks.wire``) rebound, or
any cell sending output of the old result channel's type (:data:`OUTCOMES_MIME`).
A cell whose message is too long to read (:data:`~rlfd_teach.grading.kernel.MAX_MESSAGE_BYTES`)
stops its kernel, and the notebook runs again without it.
"""

from __future__ import annotations

import asyncio
import signal
import time
from dataclasses import dataclass, field

from nbclient.exceptions import DeadKernelError
from nbformat import NotebookNode

from ..checks.wire import OUTCOMES_MIME
from .agent import MAX_REPLY_BYTES, ChannelError
from .kernel import MAX_MESSAGE_BYTES, KernelStartError, Limits, sandboxed_kernel, shell_reply

__all__ = ["GradingCall", "Incident", "KernelStartError", "Limits", "RunResult", "SubmissionRun",
           "run_submission"]

#: How often a notebook is restarted without the cell that ended (or froze) its kernel.
MAX_RESTARTS = 2
#: After a timed-out cell is interrupted, the kernel has this long to answer again.
RESPONSIVE_GRACE = 3.0

# Incident kinds, most severe first; a submission's status is its most severe incident.
KERNEL_DIED, MEMORY, TIMEOUT, ERROR, OUTPUT_TRUNCATED = "kernel-died", "memory", "timeout", "error", "output-truncated"
FORGED, FLAGGED = "forged-result", "flagged"
SEVERITY = (FORGED, KERNEL_DIED, MEMORY, TIMEOUT, ERROR, FLAGGED)


@dataclass(frozen=True)
class Incident:
    """Something a submission did on the way: its kind (a status), where, and what."""

    kind: str
    cell: str  # "cell 4 (`while True: ...`)" or the grading of a task
    detail: str

    def __str__(self) -> str:
        return f"{self.cell}: {self.detail}"


@dataclass
class RunResult:
    """What running a submission gave: each task's outcomes (or why there are none) and the incidents."""

    responses: dict = field(default_factory=dict)  # task name -> call_cases response
    missing: dict = field(default_factory=dict)  # task name -> why it was not evaluated
    incidents: list = field(default_factory=list)
    isolation: dict | None = None

    @property
    def status(self) -> str:
        """The most severe incident's kind (:data:`SEVERITY`), or ``graded``."""
        kinds = {incident.kind for incident in self.incidents}
        return next((kind for kind in SEVERITY if kind in kinds), "graded")


@dataclass(frozen=True)
class GradingCall:
    """One task to evaluate in the kernel: the student's function name and the encoded inputs."""

    task: str
    function: str
    encoded_cases: list


def _describe_cell(position: int, source: str) -> str:
    first = next((line.strip() for line in source.splitlines() if line.strip()), "")
    return f"cell {position} (`{first[:40]}{'...' if len(first) > 40 else ''}`)"


class SubmissionRun:
    """Execute one notebook's cells and grading calls; :meth:`run` gives a :class:`RunResult`."""

    def __init__(self, notebook: NotebookNode, calls: list[GradingCall], limits: Limits,
                 skip_cell=lambda cell: False, workdir: str | None = None, sandboxed: bool = True, slot: int = 0,
                 pool=None):
        self.limits, self.calls, self.workdir, self.sandboxed, self.slot = limits, calls, workdir, sandboxed, slot
        self.pool = pool  # a KernelPool (kernels started ahead, with its own limits), or None: start one per attempt
        self.cells = []  # (label, cell, grading call or None)
        for position, cell in enumerate(notebook.cells, start=1):
            if cell.get("cell_type") != "code" or skip_cell(cell):
                continue
            source = cell.source if isinstance(cell.source, str) else "".join(cell.source)
            self.cells.append((_describe_cell(position, source), _code_cell(source), None))
        for call in calls:
            self.cells.append((f"the grading of `{call.function}`", None, call))

    async def run(self) -> RunResult:
        """Run the notebook, restarting without a fatal cell at most :data:`MAX_RESTARTS` times."""
        deadline = time.monotonic() + self.limits.total_timeout
        skipped: set[int] = set()
        carried = RunResult()  # what the fatal cells of earlier attempts did
        for _ in range(MAX_RESTARTS + 1):
            result = RunResult()
            try:  # a backstop: nbclient enforces the time limits, this catches anything that slips past them
                fatal = await asyncio.wait_for(self._attempt(result, skipped, deadline),
                                               deadline - time.monotonic() + 2 * RESPONSIVE_GRACE)
            except asyncio.TimeoutError:
                result.incidents.append(Incident(TIMEOUT, "the notebook", f"stopped after "
                                                                          f"{self.limits.total_timeout:g} s"))
                fatal = None
            if fatal is None or time.monotonic() >= deadline:
                break
            skipped.add(fatal)
            label, _, call = self.cells[fatal]
            carried.incidents += [incident for incident in result.incidents if incident.cell == label]
            if call is not None and call.task in result.missing:
                carried.missing[call.task] = result.missing[call.task]
        result.incidents = carried.incidents + result.incidents
        result.missing = {**carried.missing, **result.missing}
        if result.status == FORGED:
            result.responses = {}
            result.missing = dict.fromkeys((call.task for call in self.calls),
                                           "the submission tampered with the grader's channel")
        for call in self.calls:
            if call.task not in result.responses and call.task not in result.missing:
                result.missing[call.task] = "the notebook did not get as far as grading it"
        return result

    async def _attempt(self, result: RunResult, skipped: set[int], deadline: float) -> int | None:
        """Run the cells not in ``skipped`` in a new kernel; the index of a fatal cell, or None."""
        notebook = NotebookNode(cells=[cell or _code_cell("") for _, cell, _ in self.cells], metadata={})
        kernels = (self.pool.kernel(notebook, self.slot) if self.pool is not None
                   else sandboxed_kernel(notebook, self.limits, self.workdir, self.sandboxed, self.slot))
        async with kernels as kernel:
            result.isolation = kernel.isolation
            return await self._execute_cells(kernel, result, skipped, deadline)

    def _over_memory(self, kernel, result: RunResult, label: str, after: str) -> bool:
        """Whether the OOM killer ended one of the submission's processes (its cgroup's limit); recorded."""
        kills = kernel.cgroup.oom_kills() if kernel.cgroup is not None else 0
        if kills <= self._oom_kills:
            return False
        self._oom_kills = kills
        result.incidents.append(Incident(MEMORY, label, f"the submission's processes went over {self.limits.memory_mb} "
                                                        f"MB together (shared memory included){after}"))
        return True

    async def _execute_cells(self, kernel, result, skipped, deadline) -> int | None:
        client, agent, self._oom_kills = kernel.client, kernel.agent, 0
        for index, (label, cell, call) in enumerate(self.cells):
            if index in skipped:
                continue
            remaining = deadline - time.monotonic()
            if remaining <= 1:
                result.incidents.append(Incident(TIMEOUT, label, f"not run: the submission used up its "
                                                                  f"{self.limits.total_timeout:g} s"))
                return None
            client.timeout = max(1, int(min(self.limits.cell_timeout, remaining)))
            if call is not None:
                if await self._grade(client, agent, result, label, call):
                    self._over_memory(kernel, result, label, "")
                    return index
                if result.status == FORGED:
                    return None  # the channel is not the grader's any more: nothing it says counts
                continue
            try:
                await client.async_execute_cell(cell, index, store_history=True)
            except DeadKernelError:
                if self._over_memory(kernel, result, label, ": the kernel was killed, and the notebook run again "
                                                            "without this cell"):
                    return index
                code = client.km.provisioner.process.poll() if client.km and client.km.provisioner else None
                result.incidents.append(Incident(KERNEL_DIED, label, f"the kernel died{_exit_text(code)}; the "
                                                                     "notebook was run again without this cell"))
                return index
            except Exception as error:  # a kernel sending garbage must not stop the grader
                result.incidents.append(Incident(KERNEL_DIED, label, f"the kernel stopped answering properly "
                                                                     f"({type(error).__name__}: {error})"))
                return index
            self._over_memory(kernel, result, label, ": one of them was killed")
            if client.oversized():
                result.incidents.append(Incident(KERNEL_DIED, label, f"sent a message longer than "
                                                                     f"{MAX_MESSAGE_BYTES >> 20} MB; the kernel was "
                                                                     "stopped and the notebook run again without this "
                                                                     "cell"))
                return index
            if client.dropped.get(index):
                result.incidents.append(Incident(OUTPUT_TRUNCATED, label,
                                                 f"{client.dropped[index] / 1e6:.1f} MB of output were dropped"))
            try:
                fatal = await self._inspect(client, result, index, label, cell)
            except Exception as error:  # noqa: BLE001 -- the kernel's replies are the submission's to forge
                result.incidents.append(Incident(FORGED, label, f"the kernel's reply was malformed "
                                                                f"({type(error).__name__})"))
                fatal = False
            if fatal:
                return index
        return None

    async def _inspect(self, client, result, index, label, cell) -> bool:
        """Record what the cell did; True when the kernel must be restarted without it."""
        errors = [output for output in cell.outputs if output.get("output_type") == "error"]
        reply = client.replies.get(index) or {}

        if reply.get("content", {}).get("ename") == "CellTimeoutError":  # nbclient's reply after interrupting
            result.incidents.append(Incident(TIMEOUT, label, f"did not finish within {client.timeout} s"))
            if not await _responsive(client):
                result.incidents[-1] = Incident(TIMEOUT, label, f"did not finish within {client.timeout} s and "
                                                                "ignored the interrupt; the notebook was run again "
                                                                "without this cell")
                return True
            return False
        for error in errors:
            name, value = error.get("ename", "?"), str(error.get("evalue", ""))[:200]
            if name == "MemoryError":
                result.incidents.append(Incident(MEMORY, label, f"ran out of memory (the limit is "
                                                                f"{self.limits.memory_mb} MB)"))
            elif name != "NotImplementedError":
                result.incidents.append(Incident(ERROR, label, f"raised {name}: {value}"))
        if any(p.get("source") == "ask_exit" for p in reply.get("content", {}).get("payload", [])):
            result.incidents.append(Incident(KERNEL_DIED, label, "asked the kernel to exit; the notebook was run "
                                                                 "again without this cell"))
            return True
        if client.results.get(index):
            result.incidents.append(Incident(FORGED, label, f"sent output of the grader's result type "
                                                            f"({OUTCOMES_MIME})"))
        return False

    async def _grade(self, client, agent, result: RunResult, label: str, call: GradingCall) -> bool:
        """Ask the agent for one task's outcomes; True when the kernel must be restarted without this call."""
        try:
            answer = await agent.call(call.task, call.function, call.encoded_cases, client.timeout)
        except asyncio.TimeoutError:
            result.incidents.append(Incident(TIMEOUT, label, f"did not finish within {client.timeout} s; the "
                                                             "notebook was run again without it"))
            self._not_evaluated(result, call, f"it did not finish within {client.timeout} s")
            return True
        except ChannelError as error:
            result.incidents.append(Incident(FORGED, label, f"the grader's channel was tampered with ({error})"))
            return False
        except (asyncio.IncompleteReadError, OSError):
            code = client.km.provisioner.process.poll() if client.km and client.km.provisioner else None
            result.incidents.append(Incident(KERNEL_DIED, label, f"the kernel died{_exit_text(code)} while grading "
                                                                 "it; the notebook was run again without it"))
            self._not_evaluated(result, call, "the kernel died while grading it")
            return True
        response = answer.get("response")
        if answer.get("tampered"):
            result.incidents.append(Incident(FORGED, label, "the grader's channel was rebound ("
                                                            + ", ".join(map(str, answer["tampered"]))[:200] + ")"))
        elif "too_large" in answer:
            result.incidents.append(Incident(ERROR, label, f"returned more than {MAX_REPLY_BYTES >> 20} MB"))
            self._not_evaluated(result, call, f"it returned more than {MAX_REPLY_BYTES >> 20} MB")
        elif isinstance(response, dict) and "failed" in response:
            kind = MEMORY if response["failed"] == "MemoryError" else ERROR
            result.incidents.append(Incident(kind, label, f"calling it failed ({str(response['failed'])[:60]})"))
            self._not_evaluated(result, call, f"calling it failed ({str(response['failed'])[:60]})")
        elif not well_formed(response):
            result.incidents.append(Incident(FORGED, label, "the agent's answer was malformed"))
        else:
            result.responses[call.task] = response
        return False

    @staticmethod
    def _not_evaluated(result: RunResult, call: GradingCall, reason: str) -> None:
        result.missing[call.task] = reason


def well_formed(response) -> bool:
    """Whether ``response`` has the shape :func:`rlfd_teach.checks.wire.call_cases` gives every reply."""
    return (isinstance(response, dict) and isinstance(response.get("defined"), bool)
            and isinstance(response.get("callable"), bool) and isinstance(response.get("signature"), str)
            and isinstance(response.get("outcomes"), list)
            and all(isinstance(outcome, dict) and ("returned" in outcome or "raised" in outcome)
                    for outcome in response["outcomes"]))


async def _responsive(client) -> bool:
    """Whether the kernel answers a kernel_info request within :data:`RESPONSIVE_GRACE` seconds."""
    return await shell_reply(client.kc, client.kc.kernel_info(), RESPONSIVE_GRACE) is not None


def _exit_text(code) -> str:
    if code is None:
        return ""
    if code < 0:
        try:
            return f" (killed by {signal.Signals(-code).name})"
        except ValueError:
            return f" (signal {-code})"
    return f" (exit code {code})"


def _code_cell(source: str) -> NotebookNode:
    """A code cell for nbclient to run: ``nbformat.v4.new_code_cell`` without its schema validation.

    The validation cost the grader more CPU than the rest of preparing a
    submission; the cell is built here, never read from a file.
    """
    return NotebookNode(cell_type="code", source=source, metadata=NotebookNode(), outputs=[], execution_count=None)


def run_submission(notebook: NotebookNode, calls: list[GradingCall], limits: Limits = Limits(), **kwargs) -> RunResult:
    """Synchronous :meth:`SubmissionRun.run` (for one submission; the grader runs many concurrently)."""
    return asyncio.run(SubmissionRun(notebook, calls, limits, **kwargs).run())
