# conda alternative to `make lab`:  conda env create -f environment.yml && conda activate rlfd-teach
# The same versions as the lock (requirements/lock.txt) for the supported Pythons, one entry per name of
# pyproject.toml's dependencies and extras; tests/test_packaging.py checks both.  After `make lock`,
# copy the new versions here.
name: rlfd-teach
channels:
  - conda-forge
dependencies:
  - python >=3.11,<3.14
  - pip
  # runtime
  - numpy ==2.4.6
  - gymnasium ==1.4.0
  - matplotlib ==3.11.2
  - ipywidgets ==8.1.9
  - jupyterlab ==4.7.0
  - ipykernel ==7.4.0
  - scikit-learn ==1.9.1
  - numba ==0.68.1
  - joblib ==1.6.0
  - tqdm ==4.70.2
  - nbformat ==5.11.1
  - nbclient ==0.11.0
  - jupyter_client ==8.10.0
  - jupytext ==1.19.8
  # cluster
  - distributed ==2026.11.0
  # test
  - pytest ==9.2.0
  - nbval ==0.11.0
  - pytest-xdist ==3.9.0
  - pyyaml ==6.0.5
  - pandas ==3.1.2
  - playwright ==1.66.0
  - psutil ==7.2.2
  - nbgrader ==0.9.6
  - ruff ==0.17.7
  - import-linter ==2.17
  - numpydoc ==1.11.0
  - pip:
      - --no-deps -e .
