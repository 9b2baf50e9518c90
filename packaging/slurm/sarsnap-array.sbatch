#!/bin/bash
# One sarsnap batch as a Slurm job array: every array task runs one shard of the job list (the
# shard comes from SLURM_ARRAY_TASK_ID / SLURM_ARRAY_TASK_COUNT), resumable: resubmit the same
# command after preemption or node loss and only unfinished jobs run.
#   sbatch --array=0-63 sarsnap-array.sbatch JOBS.jsonl OUT_DIR
#   sarsnap-cli batch-report OUT_DIR > report.csv
#SBATCH --job-name=sarsnap
#SBATCH --array=0-3
#SBATCH --cpus-per-task=2
#SBATCH --output=sarsnap-%A_%a.log
set -euo pipefail
exec "${SARSNAP_CLI:-sarsnap-cli}" batch "$1" --out "$2" --threads "${SLURM_CPUS_PER_TASK:-1}"
