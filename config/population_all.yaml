# Every cell of the paper's population simulated as itself, one job per cell: for a cluster
# (README: "Each tracked cell as itself"), on top of config.yaml:
#   snakemake --profile config/profiles/slurm results/tables/population_behaviour.csv \
#       results/figures/population_behaviour.pdf --configfile config/population_all.yaml
population_runs:
  cells: 126  # video.population of config.yaml
