# CI for forks of the course.
#
# test:    on every push and pull request, for the lowest and the highest supported Python: install
#          exactly the lock (`make test` does), run every test (unit, theory, nbval over every notebook in
#          the perturbed numeric environment, grading, the browser tests in JupyterLab on scratch
#          notebooks), upload the screenshots.
# run-all: every Monday (and on demand): `make test` on the lock with RLFD_BROWSER_RUN_ALL=1, which adds
#          the full Run-All pass of every course notebook with widgets in the browser, each dashboard played.
# newest:  every Monday (and on demand), not gating: the newest versions pyproject.toml allows, without
#          the lock, and the whole suite (`make newest`, the browser Run-All pass included), so an upstream
#          release that breaks the course is seen here before a student installs it.  Its first step
#          prints the versions it got.
#
# The jobs run in Debian (bookworm), the system the course targets: Debian's Chromium is a real
# package at /usr/bin/chromium (Ubuntu's is a snap), and the grader's sandbox needs bubblewrap.
name: CI

on:
  push:
  pull_request:
  workflow_dispatch:
  schedule:
    - cron: "23 4 * * 1"

jobs:
  test:
    if: github.event_name != 'schedule'
    runs-on: ubuntu-latest
    strategy:
      fail-fast: false
      matrix:
        python: ["3.11", "3.13"]
    container: python:${{ matrix.python }}-bookworm
    timeout-minutes: 30
    steps:
      - uses: actions/checkout@v4

      - name: Cache pip downloads
        uses: actions/cache@v4
        with:
          path: ~/.cache/pip
          key: pip-${{ matrix.python }}-${{ hashFiles('requirements/lock.txt') }}

      - name: Install Chromium (browser tests) and bubblewrap (the grader's sandbox)
        run: |
          apt-get update -qq
          DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium bubblewrap

      - name: make test
        env:
          RLFD_REQUIRE_BROWSER: "1"  # a missing browser fails the browser tests instead of skipping them
        run: make test

      - name: Upload the browser screenshots
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: browser-screenshots-${{ matrix.python }}
          path: test-artifacts/browser/
          if-no-files-found: warn

  run-all:
    if: github.event_name == 'schedule' || github.event_name == 'workflow_dispatch'
    runs-on: ubuntu-latest
    container: python:3.13-bookworm
    timeout-minutes: 45
    steps:
      - uses: actions/checkout@v4

      - name: Install Chromium (browser tests) and bubblewrap (the grader's sandbox)
        run: |
          apt-get update -qq
          DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium bubblewrap

      - name: make test, with the course notebooks run in the browser
        env:
          RLFD_REQUIRE_BROWSER: "1"
          RLFD_BROWSER_RUN_ALL: "1"  # every course notebook with widgets: Run All in JupyterLab, dashboards played
        run: make test

      - name: Upload the browser screenshots
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: browser-screenshots-run-all
          path: test-artifacts/browser/
          if-no-files-found: warn

  newest:
    if: github.event_name == 'schedule' || github.event_name == 'workflow_dispatch'
    runs-on: ubuntu-latest
    continue-on-error: true  # reports, never gates
    container: python:3.13-bookworm
    timeout-minutes: 45
    steps:
      - uses: actions/checkout@v4

      - name: Install Chromium (browser tests) and bubblewrap (the grader's sandbox)
        run: |
          apt-get update -qq
          DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium bubblewrap

      - name: make newest (no lock)
        env:
          RLFD_REQUIRE_BROWSER: "1"
          RLFD_BROWSER_RUN_ALL: "1"
        run: make newest

      - name: Upload the browser screenshots
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: browser-screenshots-newest
          path: test-artifacts/browser/
          if-no-files-found: warn
