"""An nbgrader course for rlfd-teach: ``nbgrader_config.py`` at the root of the course folder.

Layout (nbgrader's own)::

    course/
      nbgrader_config.py        this file
      source/04_demo_potential/04_demo_potential.ipynb   a copy of solutions/04_demo_potential.ipynb
      release/ submitted/ autograded/ feedback/          made by nbgrader

``nbgrader generate_assignment 04_demo_potential`` then writes exactly
``exercises/04_demo_potential.ipynb`` (byte for byte: ``rlfd-teach release``
writes nbgrader's checksums too), and ``nbgrader validate`` / ``collect`` /
``autograde`` / ``generate_feedback`` work as usual.

Two things differ from ``rlfd-teach grade`` (see the README's threat model):

* nbgrader runs the test cells *in the student's kernel*: a student who
  redefines ``check`` passes every test there; ``rlfd-teach grade`` compares in
  its own process and skips the test cells;
* nbgrader scores a test cell all or nothing, unless the cell's value is a
  number: write the test cells as ``check.gaussian_similarity(gaussian_similarity,
  points=2)`` (the task's points) for partial credit in nbgrader too.  nbgrader
  takes the cell's value, its last line, so a hidden check goes before it or is
  combined with it: ``min(check.x(f, seed=19, points=3), check.x(f, points=3))``.

To grade with ``rlfd-teach grade`` instead, point it at nbgrader's ``submitted/``
folder: ``rlfd-teach grade submitted/ --assignment 04_demo_potential`` reads the
``submitted/<student>/<assignment>/`` layout and names each row after the
student's folder.
"""

c = get_config()  # noqa: F821 -- nbgrader provides get_config when it reads this file

c.CourseDirectory.course_id = "rlfd-teach"
c.CourseDirectory.root = "."
# The solutions already hold nbgrader's markers and metadata; keep nbgrader's stubs, which ours equal.
c.ClearSolutions.code_stub = {"python": "# YOUR CODE HERE\nraise NotImplementedError()"}
c.ClearSolutions.text_stub = "YOUR ANSWER HERE"
# Kernels: every exercise runs in the course's Python 3 kernel, with its usual time limit per cell.
c.Execute.timeout = 120
c.ExecutePreprocessor.kernel_name = "python3"
