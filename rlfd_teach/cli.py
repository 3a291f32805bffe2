"""The ``rlfd-teach`` command line: one sub-command per instructor or developer task.

Each sub-command lives in the module that owns the idea (``bench`` in
:mod:`rlfd_teach.bench`, ``grade`` in :mod:`rlfd_teach.grading.cli`, ...).  A module
takes part by exposing ``register(subparsers)``, which adds its parser and sets
``func`` to a callable ``func(args) -> int`` (the exit code), and by being listed in
:data:`COMMAND_MODULES` below (imported here, so a reader sees every command's home).
"""

from __future__ import annotations

import argparse
import sys

from . import bench, release, reproduce
from .grading import cli as grading_cli

#: Modules that contribute sub-commands, in the order ``--help`` lists them.
COMMAND_MODULES = (reproduce, release, grading_cli, bench)


def build_parser() -> argparse.ArgumentParser:
    """The ``rlfd-teach`` argument parser, with every command's sub-parser."""
    parser = argparse.ArgumentParser(
        prog="rlfd-teach",
        description="Course tools for 'Reinforcement Learning from Demonstration through Shaping'.",
    )
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND")
    for module in COMMAND_MODULES:
        module.register(subparsers)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run ``rlfd-teach`` with ``argv`` (default: the process's arguments); returns the exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return int(args.func(args) or 0)
    except (ValueError, TypeError, FileNotFoundError) as error:
        print(f"rlfd-teach {args.command}: error: {error}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
