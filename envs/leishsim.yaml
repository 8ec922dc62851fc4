# Conda twin of envs/requirements.txt, for `snakemake --sdm conda`.
# The same exact pins, taken from PyPI so both environments are the same builds.
name: leishsim
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  - pip:
      - snakemake==9.27.1
      - numpy==2.4.6
      - scipy==1.17.1
      - numba==0.68.1
      - pandas==3.1.2
      - pyarrow==26.0.1
      - matplotlib==3.11.2
      - opencv-python-headless==5.1.0.95
      - pytest==9.2.0
      - snakemake-executor-plugin-slurm==2.8.0
