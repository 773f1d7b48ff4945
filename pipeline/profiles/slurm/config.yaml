# Snakemake executor profile for a Slurm cluster:
#   snakemake -s pipeline/Snakefile --profile pipeline/profiles/slurm
# (needs snakemake-executor-plugin-slurm, pinned in requirements-cluster.txt). Each run is a job.
executor: slurm
jobs: 100
latency-wait: 60
rerun-incomplete: true
rerun-triggers: [params, input, code]
default-resources:
  slurm_partition: "normal"
  mem_mb: 500
  runtime: 30
  cpus_per_task: 1
