"""Real-browser tests: the course's widgets in JupyterLab, driven through Debian's Chromium.

nbval proves the kernel side runs; these tests prove what a student sees works.  Modules:

- :mod:`.notebooks` -- which notebooks have widgets, the throwaway copy, the scratch notebooks;
- :mod:`.server`    -- JupyterLab started with ``make lab``'s options, on loopback, killed with its process group;
- :mod:`.lab`       -- one notebook open in the browser: run all through the command palette, read cells and outputs;
- :mod:`.checks`    -- what a student does with each widget, and what must then be true;
- ``test_widgets_in_lab.py`` -- the widget tests (one module: pytest-xdist's ``loadscope`` keeps them on one worker);
- ``test_make_lab.py`` -- ``make lab``: the welcome notebook first, a lecture's link opens its exercise, no news prompt.

They skip when Chromium or Playwright is absent (a student's laptop) and fail instead when
``RLFD_REQUIRE_BROWSER=1`` (set by ``.ci/run``).
"""
