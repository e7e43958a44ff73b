#!/bin/sh
# mk/bench_keepout.sh KEEPOUT_BENCH KDL_KEEPOUT N REPS CLEARANCE DIR - keep-out on the iiwa 14 and
# the Panda (make bench-keepout, mk/keepout_bench.mk).  Per arm: keepout_bench samples N clear targets
# and solves each with and without the model (least of REPS runs each), its answers are checked
# by KDL's FK and FCL (kdl_keepout --check), and KDL's LMA with restarts and an FCL check per
# answer solves the same targets (each restart the least of REPS runs).  Prints CSV rows: arm,run,targets,ok_pct,median_us,mean_us,
# p99_us,max_us (runs keepout, free, kdl_lma_fcl) and arm,fcl_check,rows,ok_pct,worst_m,
# worst_rad,worst_clearance_diff_m.
set -eu
KB=${1:?usage: bench_keepout.sh KEEPOUT_BENCH KDL_KEEPOUT N REPS CLEARANCE DIR}
KK=${2:?} N=${3:?} REPS=${4:?} CL=${5:?} DIR=${6:?}
SCENE=examples/keepout/scene.csv
echo "arm,run,targets,ok_pct,median_us,mean_us,p99_us,max_us"
for arm in "iiwa14 iiwa_link_0 iiwa_link_ee examples/keepout/iiwa14_spheres.csv" \
           "panda panda_link0 panda_hand examples/keepout/panda_spheres.csv"; do
    # shellcheck disable=SC2086 # the arm's four words
    set -- $arm
    name=$1 base=$2 tip=$3 spheres=$4
    urdf=data/robots/$name.urdf
    "$KB" --robot "$urdf" --base "$base" --tip "$tip" --spheres "$spheres" --obstacles "$SCENE" \
        --targets "$N" --reps "$REPS" --clearance "$CL" --out "$DIR/keepout-$name-answers.csv" \
        --targets-out "$DIR/keepout-$name-targets.csv" > "$DIR/keepout-$name.out"
    awk -v arm="$name" -F, '/^(keepout|free),/ { print arm "," $0 }' "$DIR/keepout-$name.out"
    "$KK" "$urdf" "$base" "$tip" "$spheres" "$SCENE" "$DIR/keepout-$name-targets.csv" --clearance "$CL" \
        --reps "$REPS" | awk -v arm="$name" '{ print arm "," $0 }'
    "$KK" "$urdf" "$base" "$tip" "$spheres" "$SCENE" "$DIR/keepout-$name-targets.csv" --clearance "$CL" \
        --check "$DIR/keepout-$name-answers.csv" | awk -v arm="$name" '{ print arm "," $0 }'
done
