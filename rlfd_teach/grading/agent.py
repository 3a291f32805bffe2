"""The grader's channel into a kernel: an agent started before any student code, and its client.

A submission's cells run in its kernel, and so can rebind anything a later cell
would look up: ``rlfd_teach.checks.wire.answer_grader``, ``display``, ``json``,
the shell's ``run_cell``.  So the grader asks for its outcomes through nothing
a cell can rebind: before the kernel runs a line of student code,
:func:`start` (called by :mod:`rlfd_teach.grading.sandbox`) binds a Unix socket
in the channel folder and starts a thread, the *agent*, holding its own
references: a private copy of :mod:`rlfd_teach.checks.wire` (loaded again from
its file, never entered in ``sys.modules``), ``_hashlib.hmac_digest``, the
socket.  The grader (:class:`AgentClient`) connects as soon as the kernel is
ready, still before any student cell, and sends a fresh random key; the agent
accepts no other connection.  For each task it sends the function's name, the
encoded inputs and a nonce; the agent calls the function found in the shell's
namespace on them with its own ``call_cases`` and answers with the outcomes,
the nonce, and an HMAC-SHA256 of the answer under the key.

What the grader refuses, as ``forged-result``: an answer that is not signed with
the key, answers another nonce, is malformed, or is longer than
:data:`MAX_REPLY_BYTES` (read from its length before a byte of it is decoded);
and an agent that finds the public channel rebound (the module, ``answer_grader``,
``call_cases``, ``encode``, ``decode``: only a submission reaching for the grader
rebinds them).  What it cannot stop: code that digs the key out of the
interpreter's memory (``gc``, the agent thread's frames, ``ctypes``) and signs
its own answers; the copying check (:mod:`rlfd_teach.grading.copying`) flags
the usual ways in, and the README's threat model says so.
"""

from __future__ import annotations

import asyncio
import hmac
import importlib.util
import json
import os
import secrets
import socket
import struct
import sys
import threading

#: The longest answer the agent sends, and the grader reads, in bytes (the outcomes of one task).
MAX_REPLY_BYTES = 8 << 20
#: The agent's socket in the channel folder.
SOCKET_NAME = "agent.sock"
_HEADER = struct.Struct(">I")
_PUBLIC = ("answer_grader", "call_cases", "encode", "decode", "read_outcomes")


class ChannelError(RuntimeError):
    """The agent's answer is not the agent's: unsigned, for another request, malformed or too long."""


class _Sink:
    """Where a graded function's prints go while the agent calls it (they are not the grader's to read)."""

    def write(self, text) -> int:
        return len(text)

    def flush(self) -> None:
        """Nothing is kept."""


def _private_wire():
    """:mod:`rlfd_teach.checks.wire` loaded once more, as a module no name in ``sys.modules`` leads to."""
    from ..checks import wire

    spec = importlib.util.spec_from_file_location("_rlfd_teach_agent_wire", wire.__file__)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def start(folder: str) -> None:
    """Bind the agent's socket in ``folder`` and serve the grader from a thread (in the kernel, before student code)."""
    import _hashlib

    from ..checks import wire

    originals = {name: getattr(wire, name) for name in _PUBLIC}
    listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    listener.bind(os.path.join(folder, SOCKET_NAME))
    listener.listen(1)
    tools = {"wire": _private_wire(), "sign": _hashlib.hmac_digest, "dumps": json.dumps, "loads": json.loads,
             "public": (wire, originals, sys.modules), "sink": _Sink()}
    threading.Thread(target=_serve, args=(listener, tools), name="rlfd-teach-grading-agent", daemon=True).start()


def _receive(connection, limit: int) -> bytes:
    header = _exactly(connection, _HEADER.size)
    (size,) = _HEADER.unpack(header)
    if size > limit:
        raise ChannelError(f"a message of {size} bytes")
    return _exactly(connection, size)


def _exactly(connection, size: int) -> bytes:
    data = b""
    while len(data) < size:
        chunk = connection.recv(min(size - len(data), 1 << 20))
        if not chunk:
            raise EOFError("the connection closed")
        data += chunk
    return data


def _serve(listener, tools) -> None:
    """The agent's thread: one connection (the grader's), a key, then one answer per request."""
    connection, _ = listener.accept()
    listener.close()  # no second client
    from IPython import get_ipython

    namespace = get_ipython().user_ns  # the grader connects once the kernel is ready, before any student cell
    key = _receive(connection, 1 << 10)
    connection.sendall(_HEADER.pack(0))
    while True:
        try:
            request = tools["loads"](_receive(connection, 64 << 20))
        except (EOFError, OSError):
            return
        payload = _answer(request, namespace, tools)
        signature = tools["sign"](key, payload, "sha256")
        connection.sendall(_HEADER.pack(len(signature) + len(payload)) + signature + payload)


def _answer(request: dict, namespace: dict, tools) -> bytes:
    """The JSON answer to ``request``: its function's outcomes, one case at a time, within :data:`MAX_REPLY_BYTES`.

    Each outcome is encoded as soon as it is returned, so a function returning
    huge values is stopped at the limit (``too_large``) instead of filling the
    kernel's memory; a rebound public channel is reported (``tampered``).
    """
    wire, originals, modules = tools["public"]
    dumps = tools["dumps"]
    tampered = [name for name, original in originals.items() if getattr(wire, name, None) is not original]
    if modules.get(wire.__name__) is not wire:
        tampered.append(f"sys.modules[{wire.__name__!r}]")
    envelope = {"nonce": request["nonce"], "task": request["task"], "tampered": tampered}
    function, outcomes, size = namespace.get(request["function"]), [], 0
    out, err = sys.stdout, sys.stderr
    sys.stdout = sys.stderr = tools["sink"]
    try:
        response = tools["wire"].call_cases(function, [])
        for case in request["cases"] if response["callable"] else ():
            outcome = dumps(tools["wire"].call_cases(function, [case])["outcomes"][0], allow_nan=False)
            size += len(outcome)
            if size > MAX_REPLY_BYTES:
                return dumps({**envelope, "too_large": size}).encode()
            outcomes.append(outcome)
    except BaseException as error:  # noqa: BLE001 -- MemoryError, KeyboardInterrupt: the task is not evaluated
        return dumps({**envelope, "response": {"failed": type(error).__name__}}).encode()
    finally:
        sys.stdout, sys.stderr = out, err
    head = dumps({**envelope, "response": {**response, "outcomes": "@"}})
    return head.replace('"outcomes": "@"', '"outcomes": [' + ", ".join(outcomes) + "]", 1).encode()


class AgentClient:
    """The grader's end of the agent's channel (asyncio)."""

    def __init__(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter, key: bytes):
        self._reader, self._writer, self._key = reader, writer, key

    @classmethod
    async def connect(cls, folder: str, timeout: float) -> AgentClient:
        """Connect to the agent in ``folder`` and give it a fresh key (before any student code runs)."""
        reader, writer = await asyncio.wait_for(asyncio.open_unix_connection(os.path.join(folder, SOCKET_NAME)),
                                                timeout)
        key = secrets.token_bytes(32)
        writer.write(_HEADER.pack(len(key)) + key)
        await writer.drain()
        await asyncio.wait_for(reader.readexactly(_HEADER.size), timeout)
        return cls(reader, writer, key)

    async def call(self, task: str, function: str, encoded_cases: list, timeout: float) -> dict:
        """The agent's verified answer for one task: ``{"tampered": [...], "response": ...}`` or ``too_large``.

        Raises :class:`ChannelError` for an answer that is not the agent's,
        :class:`asyncio.TimeoutError` after ``timeout`` seconds, and
        :class:`asyncio.IncompleteReadError` when the kernel is gone.
        """
        nonce = secrets.token_hex(16)
        request = json.dumps({"task": task, "function": function, "cases": encoded_cases, "nonce": nonce}).encode()
        self._writer.write(_HEADER.pack(len(request)) + request)
        await self._writer.drain()
        (size,) = _HEADER.unpack(await asyncio.wait_for(self._reader.readexactly(_HEADER.size), timeout))
        if size > MAX_REPLY_BYTES + 32 + 1024:
            raise ChannelError(f"an answer of {size} bytes, longer than the agent ever sends")
        message = await asyncio.wait_for(self._reader.readexactly(size), timeout)
        signature, payload = message[:32], message[32:]
        if not hmac.compare_digest(signature, hmac.digest(self._key, payload, "sha256")):
            raise ChannelError("an answer not signed with the grader's key")
        try:
            answer = json.loads(payload)
        except ValueError:
            raise ChannelError("a signed answer that is not JSON") from None
        if not isinstance(answer, dict) or answer.get("nonce") != nonce or answer.get("task") != task:
            raise ChannelError("an answer to another request")
        return answer

    async def close(self) -> None:
        """Close the connection."""
        self._writer.close()
        try:
            await self._writer.wait_closed()
        except OSError:
            pass
