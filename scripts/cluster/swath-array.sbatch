#!/usr/bin/env bash
# A Slurm job array over the lines of `swath plan` (one job or part a task): task K runs line
# K + 1 of LINES with --threads from SLURM_CPUS_PER_TASK (unless the line sets its own).
#
#   swath plan jobs.csv > parts.txt
#   swath plan jobs.csv --mosaics > mosaics.txt
#   parts=$(sbatch --parsable --array=0-$(($(wc -l < parts.txt) - 1))%100 --cpus-per-task=8 \
#           scripts/cluster/swath-array.sbatch parts.txt)
#   sbatch --dependency=afterok:$parts --array=0-$(($(wc -l < mosaics.txt) - 1)) \
#          scripts/cluster/swath-array.sbatch mosaics.txt
#
# A task stopped by its time limit gets SIGTERM: swath removes its temporary file and leaves
# nothing under the final name (exit 143). The lines carry --skip-existing, so submitting the
# same array again redoes only the parts that are missing.
#SBATCH --job-name=swath
#SBATCH --cpus-per-task=4
#SBATCH --output=swath-%A_%a.log
set -euo pipefail

lines=${1:?usage: sbatch --array=0-K swath-array.sbatch LINES.txt (from swath plan)}
task=${SLURM_ARRAY_TASK_ID:?swath-array.sbatch runs as a Slurm array task (sbatch --array=0-K)}
[ -r "$lines" ] || { echo "swath-array: cannot read $lines" >&2; exit 2; }
line=$(sed -n "$((task + 1))p" "$lines")
if [ -z "$line" ]; then
  echo "swath-array: $lines has no line $((task + 1)) for array task $task" >&2
  exit 2
fi
read -r -a words <<<"$line"
# Threads from the allocation: a line of a raster command without its own --threads gets
# the task's CPUs (mosaic takes none).
if [ "${words[1]:-}" != mosaic ] && [[ " $line " != *" --threads "* ]]; then
  line="$line --threads ${SLURM_CPUS_PER_TASK:-1}"
fi
echo "swath-array: task $task of job ${SLURM_ARRAY_JOB_ID:-?} on $(hostname): $line" >&2
# exec: the scheduler's SIGTERM reaches swath itself, not a shell that waits for it.
eval "exec $line"
