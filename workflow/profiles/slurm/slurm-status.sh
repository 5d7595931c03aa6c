#!/usr/bin/env bash
# Snakemake --cluster-status script: prints running, success or failed for one Slurm job id
# (as printed by `sbatch --parsable`: ID or ID;CLUSTER). Needs no accounting: the state comes
# from `scontrol show job`; sacct is asked only when slurmctld no longer knows the job.
set -u
id=${1%%;*}
state=""
if out=$(scontrol show job -o "$id" 2>&1); then
  state=$(sed -n 's/.*[[:space:]]JobState=\([A-Z_]*\).*/\1/p' <<<"$out" | head -n 1)
elif grep -qi "invalid job id" <<<"$out" && command -v sacct >/dev/null 2>&1; then
  state=$(sacct -j "$id" -X -n -P -o State 2>/dev/null | head -n 1 | cut -d' ' -f1)
  # Unknown to both (no accounting and the job purged): only a finished job is purged;
  # Snakemake then checks that the job's outputs exist.
  [ -n "$state" ] || state=COMPLETED
elif grep -qi "invalid job id" <<<"$out"; then
  state=COMPLETED
fi
case "$state" in
  COMPLETED) echo success ;;
  PENDING | CONFIGURING | RUNNING | COMPLETING | SUSPENDED | REQUEUED | REQUEUE_FED | \
    REQUEUE_HOLD | RESIZING | RESV_DEL_HOLD | SIGNALING | STAGE_OUT | STOPPED | "")
    # "" : slurmctld did not answer this time (busy, restarting): ask again later.
    echo running ;;
  *) echo failed ;;  # FAILED, CANCELLED, TIMEOUT, NODE_FAIL, OUT_OF_MEMORY, PREEMPTED, BOOT_FAIL, DEADLINE, SPECIAL_EXIT
esac
