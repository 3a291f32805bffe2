"""Instructor grading: ``rlfd-teach grade SUBMISSIONS... --assignment NAME``.

One command, no database, no Docker.  Each submission runs in its own sandboxed
kernel (:mod:`~rlfd_teach.grading.runner`; bubblewrap's namespaces and an
unprivileged user, :mod:`~rlfd_teach.grading.bwrap`; limits and Landlock,
:mod:`~rlfd_teach.grading.sandbox`);
what its functions return on the grading inputs comes back as data and is
compared with the library's reference in the grader's own process
(:mod:`~rlfd_teach.grading.grader`); points come from the nbgrader metadata of the
solution notebook (:mod:`~rlfd_teach.grading.assignment`); results go to an
atomically written gradebook CSV and per-student Markdown and HTML feedback.

Modules are imported lazily, so that the sandbox launcher stays light.
"""

from .cli import register

__all__ = ["grade", "register"]


def grade(*args, **kwargs):
    """:func:`rlfd_teach.grading.grader.grade` (imported on first use)."""
    from .grader import grade as _grade

    return _grade(*args, **kwargs)
