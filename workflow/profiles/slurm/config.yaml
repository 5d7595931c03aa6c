# Snakemake 7 profile: every rule instance is one Slurm job, sized by the rule's threads,
# resources.mem_mb and resources.runtime (minutes) from workflow/Snakefile / config.yaml.
#   snakemake --profile workflow/profiles/slurm -s workflow/Snakefile
# Generic cluster submission (not Snakemake 7's --slurm executor, which needs Slurm
# accounting: sacct). Job states come from `scontrol show job` (slurm-status.sh), with sacct
# as a fallback once slurmctld has forgotten a finished job (MinJobAge). The sbatch logs go to
# .snakemake/slurm-logs/ in the working directory, not into the results.
# Add site options (--partition=..., --account=..., --qos=...) to the sbatch line.
cluster: >-
  mkdir -p .snakemake/slurm-logs &&
  sbatch --parsable
  --job-name=smk-{rule}
  --cpus-per-task={threads}
  --mem={resources.mem_mb}
  --time={resources.runtime}
  --output=.snakemake/slurm-logs/{rule}-%j.out
cluster-status: slurm-status.sh
cluster-cancel: scancel
jobs: 50
max-jobs-per-second: 10
max-status-checks-per-second: 10
latency-wait: 30
restart-times: 0
rerun-incomplete: true
printshellcmds: true
