#!/usr/bin/env bash
# Runs one MD shard of the pipeline as a SLURM job (make SCHEDULER=slurm; docs/cluster.md).
#
#   tools/slurm-shard.sh --name NAME --cpu SECONDS --checkpoint FILE [--retries N] [--margin M]
#                        [--flags "SRUN FLAGS"] -- knudsen md ...
#
# The job is one task on one CPU, submitted with srun (which waits for it; inside an allocation
# it becomes a job step), with a time limit of M times the shard's estimated CPU time plus five
# minutes. The command writes its checkpoint to FILE. When SLURM stops the job with SIGTERM (its
# time limit, preemption, scancel) the shard saves its state there and exits with status 75; it
# is then submitted again, resuming from FILE, up to N times (default 2), and after that the
# status 75 is passed on: make counts the target as not made, and the next make resumes it.
# Interrupting make (Ctrl-C, once) stops the job the same way and submits nothing more.
set -uo pipefail

name='' cpu='' checkpoint='' retries=2 margin=1.5 flags=''
while [[ $# -gt 0 && $1 != -- ]]; do
  [[ $# -ge 2 ]] || { echo "slurm-shard: $1 needs a value" >&2; exit 2; }
  case $1 in
    --name) name=$2 ;;
    --cpu) cpu=$2 ;;
    --checkpoint) checkpoint=$2 ;;
    --retries) retries=$2 ;;
    --margin) margin=$2 ;;
    --flags) flags=$2 ;;
    *) echo "slurm-shard: unknown option $1 (known: --name --cpu --checkpoint --retries --margin --flags)" >&2; exit 2 ;;
  esac
  shift 2
done
[[ ${1:-} == -- ]] && shift
[[ -n $name && -n $checkpoint && $# -gt 0 ]] \
  || { echo "slurm-shard: usage: slurm-shard.sh --name NAME --cpu SECONDS --checkpoint FILE -- COMMAND..." >&2; exit 2; }
[[ $cpu =~ ^[0-9]+([.][0-9]*)?$ ]] \
  || { echo "slurm-shard: --cpu must be the shard's estimated CPU seconds (got '$cpu'; is its plan in data/plan/?)" >&2; exit 2; }
[[ $retries =~ ^[0-9]+$ ]] || { echo "slurm-shard: SHARD_RETRIES must be a non-negative integer (got '$retries')" >&2; exit 2; }
minutes=$(awk -v c="$cpu" -v m="$margin" 'BEGIN { if (!(m >= 1)) exit 1; t = c * m / 60 + 5; printf "%d", t == int(t) ? t : int(t) + 1 }') \
  || { echo "slurm-shard: SHARD_TIME_MARGIN must be a number >= 1 (got '$margin')" >&2; exit 2; }
command -v srun >/dev/null || { echo "slurm-shard: srun not found: SCHEDULER=slurm needs the SLURM client commands" >&2; exit 2; }

# Interrupting make: SIGTERM to the job's step through SLURM (srun itself would kill the task at
# once), so the shard saves its state; a job still waiting is cancelled. The step is found by its
# name, which the launcher's host and process id make unique.
job_name="$name@$(hostname -s).$$"
stopping=0 pid=''
stop_job() {
  local steps
  steps=$(squeue -h -s --user="$(id -un)" -o "%i %j" 2>/dev/null | awk -v n="$job_name" '$2 == n { print $1 }')
  if [[ -n $steps ]]; then
    scancel --signal=TERM $steps 2>/dev/null
  else
    scancel --user="$(id -un)" --name="$job_name" 2>/dev/null
  fi
}
trap 'stopping=1; [[ -n $pid ]] && stop_job' INT TERM HUP

read -r -a extra <<< "$flags"
for ((attempt = 1; ; ++attempt)); do
  resume=()
  [[ -f $checkpoint ]] && resume=(--resume "$checkpoint")
  echo "slurm: $name: one CPU, --time=$minutes min (estimated $(awk -v c="$cpu" 'BEGIN { printf "%.3g", c / 60 }') min of CPU)${resume:+, resuming from $checkpoint}" >&2
  srun --ntasks=1 --cpus-per-task=1 --input=none --time="$minutes" --job-name="$job_name" "${extra[@]}" \
    "$@" "${resume[@]}" &
  pid=$!
  wait "$pid"
  status=$?
  # A trapped signal ends `wait` early: wait for srun itself.
  while ((status > 128)) && kill -0 "$pid" 2>/dev/null; do
    wait "$pid"
    status=$?
  done
  pid=''
  ((status == 75)) || exit "$status"
  if ((stopping)); then
    echo "slurm: $name: stopped; its state is saved in $checkpoint, and make resumes it" >&2
    exit 75
  fi
  if ((attempt > retries)); then
    echo "slurm: $name: stopped by SLURM $attempt times (time limit, preemption or scancel); its state is saved in $checkpoint: run make again to resume it" >&2
    exit 75
  fi
  echo "slurm: $name: stopped by SLURM (time limit, preemption or scancel) with its state saved; submitting it again ($attempt of $retries)" >&2
done
