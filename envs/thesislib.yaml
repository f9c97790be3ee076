# Conda environment equivalent to the pip dependencies of pyproject.toml,
# for `snakemake --sdm conda`.  The project itself is installed from the
# repository root (the parent of this folder).
name: thesislib
channels:
  - conda-forge
dependencies:
  - python>=3.11
  - numpy>=1.26
  - scipy>=1.11
  - numba>=0.59
  - pandas>=2.0
  - matplotlib>=3.8
  - snakemake-minimal>=8.0
  - jupytext>=1.16
  - nbconvert>=7.0
  - nbclient>=0.7
  - ipykernel>=6.0
  - tqdm>=4.66
  - pyyaml>=6.0
  - xarray>=2024.1
  - h5netcdf>=1.3
  - h5py>=3.10
  - pytest>=7.4
  - nbval>=0.11
  - hypothesis>=6.90
  - pip
  - pip:
      - jupyter-server-mathjax>=0.2.6  # MathJax for the rendered chapters (PyPI)
      - typst>=0.13  # compiles the manuscript paper/main.typ (PyPI)
      - -e ..
