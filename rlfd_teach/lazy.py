"""Names a package exports but loads only on first use (PEP 562's module ``__getattr__``).

``import rlfd_teach`` stays quick (every joblib worker does it) while ``from rlfd_teach import run_trials``,
``from rlfd_teach.c45 import gain`` or ``from rlfd_teach.reproduce import shipped`` still work: the package
keeps a table name -> home module, and this builds the ``__getattr__`` that reads it.
"""

from __future__ import annotations

import importlib


def lazy_getattr(namespace: dict, names: dict[str, str], modules: dict[str, str] | None = None, hint: str = ""):
    """A module ``__getattr__`` for the package whose ``globals()`` is ``namespace``.

    ``names`` maps an exported name to the module it lives in; ``modules`` maps an exported name to a module
    that *is* the value.  A loaded value is kept in ``namespace``, so each is looked up once.  Any other name
    raises ``AttributeError`` (with ``hint`` appended), as a missing attribute must.
    """
    modules = modules or {}

    def __getattr__(name: str):
        if name in modules:
            value = importlib.import_module(modules[name])
        elif name in names:
            value = getattr(importlib.import_module(names[name]), name)
        else:
            raise AttributeError(f"module {namespace['__name__']!r} has no attribute {name!r}{hint}")
        namespace[name] = value
        return value

    return __getattr__
