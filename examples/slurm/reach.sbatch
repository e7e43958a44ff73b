#!/bin/sh
# reach.sbatch - one shard of a reachability map per task of a Slurm job array.
#
#   sbatch --array=1-16 examples/slurm/reach.sbatch
#   sh examples/slurm/merge.sh reach-part.*.csv > map.csv     (when all tasks are done)
#
# Task I of N computes `swarmik reach ... --part I/N` into reach-part.I.csv (written
# under a temporary name and renamed when complete, so a file there is a whole part);
# the parts merged are the bytes one process writes.  REACH_ARGS (exported to the
# job: sbatch --export=ALL,REACH_ARGS='...') are the map's options; SWARMIK the
# binary (default: swarmik on PATH).  The array may start at any index.
#SBATCH --job-name=swarmik-reach
#SBATCH --cpus-per-task=1
#SBATCH --time=02:00:00
#SBATCH --output=reach-%A_%a.log
set -eu
SWARMIK=${SWARMIK:-swarmik}
REACH_ARGS=${REACH_ARGS:---robot iiwa14.urdf --tip iiwa_link_ee --step 0.1 --orientations 50}
: "${SLURM_ARRAY_TASK_ID:?run as a job array: sbatch --array=1-N reach.sbatch}"
N=${SLURM_ARRAY_TASK_COUNT:?run as a job array: sbatch --array=1-N reach.sbatch}
I=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-1} + 1))
OUT=reach-part.$I.csv
# shellcheck disable=SC2086 # REACH_ARGS is a list of options
"$SWARMIK" reach $REACH_ARGS --part "$I/$N" > "$OUT.tmp"
mv "$OUT.tmp" "$OUT"
