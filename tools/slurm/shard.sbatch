#!/usr/bin/env bash
# One shard of a dlmsim batch: a task of the job array that tools/slurm/submit makes.
# Arguments: DLMSIM BATCHFILE OUT [dlmsim batch options...]
# --resume makes a requeued task go on where it stopped.
set -euo pipefail
DLMSIM="$1"
BATCH="$2"
OUT="$3"
shift 3
: "${SLURM_ARRAY_TASK_ID:?not a task of a Slurm job array}"
: "${SLURM_ARRAY_TASK_COUNT:?not a task of a Slurm job array}"
exec "$DLMSIM" batch "$BATCH" --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" \
  --out "$OUT/shard-$SLURM_ARRAY_TASK_ID" --jobs "${SLURM_CPUS_PER_TASK:-1}" --resume "$@"
