# Run the workflow on a SLURM cluster through snakemake-executor-plugin-slurm (pinned in
# envs/requirements.txt):
#
#   snakemake --profile config/profiles/slurm all
#
# Each job becomes one SLURM job (the phase-plane angles, long-time runs and sweep values
# are independent jobs, so they run side by side). Set your partition and account below,
# or on the command line: --default-resources slurm_partition=NAME slurm_account=NAME.
# Clusters without job accounting (sacct) need --slurm-status-command squeue.
executor: slurm
jobs: 100
latency-wait: 60
printshellcmds: true
default-resources:
  runtime: 60          # minutes
  mem_mb: 2000
  # slurm_partition: compute
  # slurm_account: my_project
set-resources:
  long_time_run:       # up to 160 beats of the paper's pusher run: ~30 min on one core;
    runtime: 240       # the step checks' runs at T/80 keep up to 160 phase states, 2.5 GB
    mem_mb: 4000
  sweep_member:
    runtime: 120
  near_contact_configuration:  # the finest flagellum mesh: about 4 GB, 3 min on one core
    mem_mb: 8000
    runtime: 60
  population_cell:     # a measured cell's own mesh, up to 200 bands: 20 phase states of
    mem_mb: 10000      # 0.3 GB and the wall image, up to about 8 GB; 30 min on one core
    runtime: 120
