"""Calling the student's function, and the JSON form of its inputs and outputs.

A check runs in two halves.  The first half calls the student's function on the
inputs and records what happened (a returned value or a raised exception); the
second half compares those outcomes with the reference.  In a notebook both
halves run in the student's kernel.  When an instructor grades, the first half
runs in the submission's sandboxed kernel and the outcomes travel back to the
grader *as data* (JSON, never pickle), where the second half runs with the
grader's own NumPy and the library's reference: nothing a submission does to its
own kernel can change the comparison.

Both halves always go through :func:`encode`/:func:`decode`, so a student sees
exactly the inputs, and exactly the diagnosis, that the grader will see.
"""

from __future__ import annotations

import inspect
import json
import math
from typing import NamedTuple

import numpy as np

#: The MIME type of the outcomes a kernel sends back to the grader.
OUTCOMES_MIME = "application/vnd.rlfd-teach.outcomes+json"

MAX_DEPTH = 16
MAX_ELEMENTS = 1_000_000
MAX_TEXT = 2_000
_ARRAY_DTYPES = {"float64": np.float64, "int64": np.int64, "bool": np.bool_}


class WireError(ValueError):
    """Data that is not a valid encoded value (never raised for anything else)."""


def _encode_float(number: float):
    return number if math.isfinite(number) else {"__float__": repr(number)}


def _decode_float(item):
    if isinstance(item, dict) and set(item) == {"__float__"} and item["__float__"] in ("nan", "inf", "-inf"):
        return float(item["__float__"])
    if isinstance(item, (int, float)) and not isinstance(item, bool):
        return float(item)
    raise WireError(f"not an encoded float: {item!r:.60}")


def _message(error: BaseException) -> str:
    try:
        return str(error)[:MAX_TEXT]
    except Exception:  # a student's exception whose __str__ raises
        return "<the message could not be read>"


def _unreadable(value) -> dict:
    try:
        text = repr(value)
    except Exception:  # a student's __repr__ may raise anything
        text = "<repr failed>"
    return {"__object__": type(value).__name__[:100], "repr": text[:200]}


def encode(value, depth: int = 0):
    """``value`` as JSON-compatible data: numbers, strings, lists and NumPy arrays.

    Anything else (a student's object, a dict, a generator) becomes a short
    description of its type and ``repr`` that :func:`decode` turns into
    :class:`Unreadable`.  NaN and ±inf are kept (JSON itself has no NaN).
    """
    if depth > MAX_DEPTH:
        return _unreadable(value)
    if isinstance(value, np.generic) and value.dtype.kind in "biuf":
        value = value.item()
    if value is None or isinstance(value, bool):
        return value
    if isinstance(value, str):
        return value[:MAX_TEXT]
    if isinstance(value, int):
        return value if abs(value) < 2**63 else float(value)
    if isinstance(value, float):
        return _encode_float(value)
    if isinstance(value, np.ndarray) and value.dtype.kind in "biuf" and value.size <= MAX_ELEMENTS:
        dtype = {"b": "bool", "i": "int64", "u": "int64", "f": "float64"}[value.dtype.kind]
        flat = value.astype(_ARRAY_DTYPES[dtype]).ravel().tolist()
        return {"__ndarray__": [_encode_float(x) for x in flat] if dtype == "float64" else flat,
                "dtype": dtype, "shape": list(value.shape)}
    if isinstance(value, list) and len(value) <= MAX_ELEMENTS:
        return [encode(item, depth + 1) for item in value]
    if isinstance(value, tuple) and len(value) <= MAX_ELEMENTS:
        return {"__tuple__": [encode(item, depth + 1) for item in value]}
    return _unreadable(value)


class Unreadable:
    """A returned value that is neither a number, a string nor an array (shown by its repr)."""

    def __init__(self, type_name: str, text: str):
        self.type_name, self.text = type_name, text

    def __repr__(self) -> str:
        return self.text


def decode(data, depth: int = 0):
    """The inverse of :func:`encode`; raises :class:`WireError` on anything malformed."""
    if depth > MAX_DEPTH + 1:
        raise WireError("nested too deeply")
    if data is None or isinstance(data, (bool, str, int)):
        return data
    if isinstance(data, float):
        return data
    if isinstance(data, list):
        return [decode(x, depth + 1) for x in data]
    if not isinstance(data, dict):
        raise WireError(f"unexpected {type(data).__name__}")
    if "__float__" in data:
        return _decode_float(data)
    if "__tuple__" in data and isinstance(data["__tuple__"], list):
        return tuple(decode(x, depth + 1) for x in data["__tuple__"])
    if "__object__" in data:
        return Unreadable(str(data.get("__object__"))[:100], str(data.get("repr"))[:200])
    if "__ndarray__" in data:
        return _decode_array(data)
    raise WireError(f"unexpected keys {sorted(map(str, data))[:5]}")


def _decode_array(data: dict) -> np.ndarray:
    dtype, shape, flat = data.get("dtype"), data.get("shape"), data.get("__ndarray__")
    if dtype not in _ARRAY_DTYPES or not isinstance(flat, list) or not isinstance(shape, list):
        raise WireError("malformed array")
    if not all(isinstance(n, int) and not isinstance(n, bool) and 0 <= n <= MAX_ELEMENTS for n in shape):
        raise WireError(f"malformed array shape {shape!r:.60}")
    if math.prod(shape) != len(flat):
        raise WireError("array shape does not match its data")
    if dtype == "float64":
        flat = [_decode_float(x) for x in flat]
    elif not all(isinstance(x, (bool, int)) for x in flat):
        raise WireError(f"malformed {dtype} array")
    try:
        return np.array(flat, dtype=_ARRAY_DTYPES[dtype]).reshape(shape)
    except (OverflowError, ValueError) as error:
        raise WireError(f"malformed array ({error})") from None


class Raised(NamedTuple):
    """The outcome of a call that raised instead of returning."""

    kind: str  # the exception's type name, e.g. "NotImplementedError"
    message: str
    bad_signature: bool  # the call failed because the function takes other parameters


class ChangedInputs(NamedTuple):
    """The outcome of a call that returned ``returned`` but wrote into some of its arguments."""

    returned: object
    arguments: tuple[int, ...]  # positions of the arguments whose contents changed


def read_outcomes(response: dict, n_cases: int) -> list:
    """The decoded outcomes of :func:`call_cases`: each a returned value or a :class:`Raised`.

    Raises :class:`WireError` when ``response`` is not what :func:`call_cases` makes.
    """
    try:
        if not (response["defined"] and response["callable"]):
            return []
        outcomes = response["outcomes"]
        if not isinstance(outcomes, list) or len(outcomes) != n_cases:
            raise WireError(f"expected {n_cases} outcomes")
        decoded = []
        for outcome in outcomes:
            if "raised" in outcome:
                kind, message = (str(part)[:MAX_TEXT] for part in outcome["raised"][:2])
                decoded.append(Raised(kind, message, bool(outcome.get("bad_signature"))))
            elif "changed" in outcome:
                changed = outcome["changed"]
                if not (isinstance(changed, list) and changed and all(
                        isinstance(i, int) and not isinstance(i, bool) and 0 <= i <= MAX_DEPTH for i in changed)):
                    raise WireError(f"malformed list of changed arguments {changed!r:.60}")
                decoded.append(ChangedInputs(decode(outcome["returned"]), tuple(changed)))
            else:
                decoded.append(decode(outcome["returned"]))
        return decoded
    except (TypeError, KeyError, IndexError, ValueError) as error:
        raise WireError(f"malformed outcomes ({type(error).__name__}: {error})") from None


def signature_text(function) -> str:
    """``name(params)`` of a callable, or its type when it has no signature."""
    name = getattr(function, "__name__", type(function).__name__)
    try:
        return f"{name}{inspect.signature(function)}"
    except (TypeError, ValueError):
        return name


def _accepts(function, n_args: int) -> bool:
    try:
        inspect.signature(function).bind(*range(n_args))
    except TypeError:
        return False
    except ValueError:  # no signature (some builtins): let the call decide
        return True
    return True


def _changed_arguments(encoded, args: tuple) -> list[int]:
    """Positions of the arguments whose contents differ, after the call, from what was passed."""
    before = encoded.get("__tuple__") if isinstance(encoded, dict) else None
    if not isinstance(before, list):
        return []
    try:
        after = [encode(arg) for arg in args]
    except Exception:  # an argument the function replaced by an object whose methods raise
        return list(range(len(before)))
    return [i for i, (old, new) in enumerate(zip(before, after)) if old != new]


def call_cases(function, encoded_cases: list) -> dict:
    """Call ``function(*args)`` on every case; return the outcomes as JSON-compatible data.

    Parameters
    ----------
    function : callable or None
        The student's function (``None`` when the notebook does not define it).
    encoded_cases : list
        One :func:`encode`-d tuple of positional arguments per case.  Each call
        gets freshly decoded arrays, so a function that modifies its inputs in
        place cannot affect the next case; the arguments are compared with what
        was passed after each call, to tell which ones the function wrote into.

    Returns
    -------
    dict
        ``{"defined": bool, "callable": bool, "signature": str, "outcomes": [...]}``
        where each outcome is ``{"returned": encoded value}`` (with ``"changed": [positions]`` when the
        function wrote into some of its arguments) or
        ``{"raised": [exception type, message], "bad_signature": bool}``.
    """
    if function is None or not callable(function):
        return {"defined": function is not None, "callable": False, "signature": "", "outcomes": []}
    outcomes = []
    for encoded in encoded_cases:
        args = decode(encoded)
        try:
            value = function(*args)
        except (Exception, SystemExit) as error:  # KeyboardInterrupt stops the check, as the student expects
            outcomes.append({"raised": [type(error).__name__, _message(error)],
                             "bad_signature": isinstance(error, TypeError) and not _accepts(function, len(args))})
        else:
            try:
                outcome = {"returned": encode(value)}
            except Exception:  # a returned object whose methods raise
                outcome = {"returned": _unreadable(value)}
            changed = _changed_arguments(encoded, args)
            if changed:
                outcome["changed"] = changed
            outcomes.append(outcome)
    return {"defined": True, "callable": True, "signature": signature_text(function), "outcomes": outcomes}


def answer_grader(function_name: str, request: str) -> None:
    """Call the student's function on the encoded cases and display the outcomes (the public channel, not the grader's).

    ``request`` is the JSON text of the encoded cases; the outcomes are displayed as
    :data:`OUTCOMES_MIME` output.  The grader no longer calls this: its agent
    (:mod:`rlfd_teach.grading.agent`) answers over a socket of its own, signed.  It stays, public, as a
    tripwire: a submission that rebinds it (to forge the replies of a grader that once read them) is
    caught by the agent and graded ``forged-result``; an honest one never touches it.
    """
    from IPython import get_ipython
    from IPython.display import display

    outcomes = call_cases(get_ipython().user_ns.get(function_name), json.loads(request))
    display({OUTCOMES_MIME: outcomes}, raw=True)
