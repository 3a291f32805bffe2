"""Warm sandboxed kernels: the next kernel of a slot starts while the current one runs, each used once.

Starting a sandboxed kernel (:func:`~rlfd_teach.grading.kernel.sandboxed_kernel`:
its folders, cgroup, bubblewrap, Python, ipykernel, the grader's agent and the
``rlfd_teach`` imports) costs seconds, and on the local path it was paid while
the slot waited.  A :class:`KernelPool` keeps, for each slot that has asked for
a kernel, one *spare* being started in the background: when a slot takes its
kernel, the pool at once starts that slot's next one, so the start-up of
submission *n + 1* overlaps the run of submission *n*.

A spare is a complete sandboxed kernel: its own cgroup, fresh uid, namespaces,
Landlock domain, message caps and agent (key given) are all in place before it
waits, and no student code has reached it.  While it waits it runs, silently
and in a namespace of its own (not the shell's), the import statements of the
released exercise (:func:`warm_imports`: what every submission of the
assignment imports first), so the submission's own imports find their modules
loaded.  Each kernel serves exactly one attempt at one submission and is then
destroyed, as before: nothing a submission leaves (files, module state, its
uid's keyring) reaches the next one, whose kernel was started apart.

What the overlap cannot do is make start-up cheaper: on a machine whose cores
are all busy the spares compete with the running kernels for CPU (the bench,
:mod:`rlfd_teach.grading.bench`, reports CPU-seconds per submission as well as
wall time).  Spares cost memory too: up to twice as many kernels exist as
slots run (``warm=False`` starts each kernel when it is needed).

:meth:`KernelPool.close` (the end of ``async with KernelPool(...)``, also on an
error, a cancellation or Ctrl-C) stops every spare, started or half-started,
so no kernel, cgroup or folder outlives the run.
"""

from __future__ import annotations

import ast
import asyncio
import contextlib
import json

from .kernel import KernelStartError, Limits, sandboxed_kernel, shell_reply


def warm_imports(sources) -> tuple[str, ...]:
    """The top-level ``import`` statements of the cells ``sources``, each once, in order (as Python source).

    ``sources`` are the released exercise's cells (the instructor's, never a
    student's); a cell that is not plain Python (a ``%magic``) gives none.
    """
    statements = []
    for source in sources:
        try:
            tree = ast.parse(source)
        except (SyntaxError, ValueError):
            continue
        for node in tree.body:
            statement = ast.unparse(node) if isinstance(node, (ast.Import, ast.ImportFrom)) else None
            if statement is not None and statement not in statements and not statement.startswith("from __future__"):
                statements.append(statement)
    return tuple(statements)


def _preload_code(statements) -> str:
    """Code running ``statements`` in a namespace of its own: the shell's namespace gets no name from it."""
    body = ("for _statement in " + json.dumps(list(statements)) + ":\n"
            "    try:\n        exec(_statement, {})\n    except Exception:\n        pass\n")
    return f"exec({body!r}, {{}})"


class _Spare:
    """One kernel being started (and warmed) in the background; :meth:`take` waits for it."""

    def __init__(self, pool: KernelPool, slot: int):
        self._stack = contextlib.AsyncExitStack()
        self._kernel = None
        self._task = asyncio.ensure_future(self._start(pool, slot))

    async def _start(self, pool: KernelPool, slot: int):
        kernel = await self._stack.enter_async_context(
            sandboxed_kernel(None, pool.limits, pool.workdir, pool.sandboxed, slot))
        self._kernel = kernel
        if pool.imports:
            kc = kernel.client.kc
            reply = await shell_reply(kc, kc.execute(_preload_code(pool.imports), silent=True),
                                      pool.limits.startup_timeout)
            if reply is None:
                raise KernelStartError(f"the warm-up imports did not finish within {pool.limits.startup_timeout:g} "
                                       "s")
        return kernel

    async def take(self):
        """The started kernel (:class:`~rlfd_teach.grading.kernel.Kernel`); raises what starting it raised."""
        return await self._task

    async def close(self) -> float | None:
        """Stop the kernel, started or not; the CPU seconds it used (0 if it never started, None if not counted)."""
        if not self._task.done():
            self._task.cancel()
        with contextlib.suppress(asyncio.CancelledError, Exception):  # a failure to start was the taker's to see
            await self._task
        await self._stack.aclose()
        return 0.0 if self._kernel is None else self._kernel.cpu_s


class KernelPool:
    """Sandboxed kernels started one ahead per slot: ``async with KernelPool(...) as pool``.

    Parameters
    ----------
    limits : Limits
        The limits every kernel is started with.
    workdir : path, optional
        Where the kernels' host folders go.
    sandboxed : bool
        Start the kernels in bubblewrap.
    imports : sequence of str
        Import statements every kernel runs while it waits (:func:`warm_imports`).
    warm : bool
        Start each slot's next kernel ahead; ``False``: only when it is asked for.
    needed : int, optional
        Kernels that will surely be asked for (one per submission): none is started ahead beyond that many,
        so the last submissions leave no unused spare (a restart's kernel may then be started when asked for).

    Attributes
    ----------
    started : int
        Kernels started so far (spares included).
    cpu_s : float or None
        CPU seconds of the kernels stopped so far, spares included (None where no cgroup lets them be counted;
        a kernel stopped before it was ready counts 0).
    """

    def __init__(self, limits: Limits = Limits(), workdir=None, sandboxed: bool = True, imports=(),
                 warm: bool = True, needed: int | None = None):
        self.limits, self.workdir, self.sandboxed = limits, workdir, sandboxed
        self.imports, self.warm, self.needed = tuple(imports), warm, needed
        self.started, self.cpu_s = 0, 0.0
        self._spares: dict[int, _Spare] = {}
        self._closed = False

    async def __aenter__(self) -> KernelPool:
        return self

    async def __aexit__(self, *exc_info) -> None:
        await self.close()

    def _spare(self, slot: int) -> _Spare:
        self.started += 1
        return _Spare(self, slot)

    @contextlib.asynccontextmanager
    async def kernel(self, notebook, slot: int):
        """Slot ``slot``'s kernel for one attempt at ``notebook``: ``async with pool.kernel(nb, slot) as kernel``.

        The slot's spare if it has one (else a kernel started now); the slot's
        next kernel starts at once.  On the way out the kernel is destroyed.
        Raises :class:`~rlfd_teach.grading.kernel.KernelStartError` when the
        kernel did not start, and :class:`RuntimeError` once the pool is closed.
        """
        if self._closed:
            raise RuntimeError("the kernel pool is closed")
        current = self._spares.pop(slot, None) or self._spare(slot)
        if self.warm and (self.needed is None or self.started < self.needed):
            self._spares[slot] = self._spare(slot)
        try:
            kernel = await current.take()
            kernel.client.nb = notebook
            yield kernel
        finally:
            self._count(await current.close())

    def _count(self, cpu_s: float | None) -> None:
        self.cpu_s = None if cpu_s is None or self.cpu_s is None else self.cpu_s + cpu_s

    async def close(self) -> None:
        """Stop every spare, started or half-started; later :meth:`kernel` calls raise."""
        self._closed = True
        spares, self._spares = list(self._spares.values()), {}
        for cpu_s in await asyncio.gather(*(spare.close() for spare in spares)):
            self._count(cpu_s)
