# The population's statistics on the first 32 cells (README: "Each tracked cell as itself"),
# on top of config.yaml: about 13 400 CPU-seconds, two hours of 2 cores:
#   snakemake --cores 2 --configfile config/population_sample.yaml -- all
population_runs:
  cells: 32
