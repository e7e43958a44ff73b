#!/bin/sh
# mk/reach_doc.sh BENCH_REACH_OUT [DOC] - docs/reach.md's measured tables, from the
# key,value output of mk/bench_reach.sh (make bench-reach runs both), between the
# <!-- reach-table --> and <!-- end reach-table --> markers: nothing typed by hand.
set -eu
F=${1:?usage: reach_doc.sh BENCH_REACH_OUT [DOC]}
DOC=${2:-docs/reach.md}
[ -s "$F" ] || { echo "reach_doc.sh: $F is empty" >&2; exit 1; }
awk -F, '
    { k = $1; sub(/^[^,]*,/, ""); v[k] = $0 }
    function rate(p, s) { return (s > 0) ? sprintf("%.0f", p / s) : "" }
    function pct(a, b) { return (b > 0) ? sprintf("%.1f%%", 100 * a / b) : "" }
    END {
        printf "The KUKA iiwa 14 at %s m, %s orientations per voxel (measured %s):\n", v["step"], v["orientations"], v["env"]
        printf "%s voxels in the reach bound'\''s cube, %s of them within the bound and solved, %s poses.\n\n", v["voxels"], v["voxels_solved"], v["poses"]
        print "| run | wall s | poses per s | poses reached | peak memory |"
        print "| --- | --- | --- | --- | --- |"
        printf "| one process, %s attempts a pose (`--iters`; reach'\''s default: 4) | %s | %s | %s (%s) | %s MiB |\n", v["attempts"], v["map_s"], v["map_poses_per_s"], v["reached"], pct(v["reached"], v["poses"]), sprintf("%.1f", v["map_kb"] / 1024)
        if (v["shards_s"] != "skipped")
            printf "| two shards, `parallel -j2` (merged: %s bytes as one process) | %s | %s | %s | |\n", (v["shards_same_bytes"] == "yes" ? "the same" : "NOT the same"), v["shards_s"], v["shards_poses_per_s"], v["reached"]
        printf "| one process, 4x the budget (`--iters %s`) | %s | %s | %s (%s) | %s MiB |\n", v["attempts4"], v["budget4_s"], rate(v["poses"], v["budget4_s"]), v["budget4_reached"], pct(v["budget4_reached"], v["poses"]), sprintf("%.1f", v["budget4_kb"] / 1024)
        printf "| the map at %s m (%s voxels) | %s | | | %s MiB |\n", 2 * v["step"], v["coarse_voxels"], v["coarse_s"], sprintf("%.1f", v["coarse_kb"] / 1024)
        if (v["fine_s"] != "")
            printf "| the map at %s m, two shards (%s poses) | %s | %s | | |\n", v["fine_step"], v["fine_poses"], v["fine_s"], rate(v["fine_poses"], v["fine_s"])
        print ""
        printf "At 4x the budget %s of the %s solved voxels change their index (by at most %s); the\n", v["budget4_voxels_changed"], v["voxels_solved"], v["budget4_largest_change"]
        printf "map costs %.1fx the time.\n\n", v["budget4_s"] / v["map_s"]
        printf "The same poses three ways, on every %sth voxel (`--part 1/%s`: %s poses), time per pose in\n", v["sample_every"], v["sample_every"], v["sample_poses"]
        print "microseconds, median / mean / p99 / max (reach: its wall time over its poses, the whole run):"
        print ""
        print "| solver | poses reached | us per pose | poses per s | poses per s over KDL'\''s |"
        print "| --- | --- | --- | --- | --- |"
        rr = v["sample_reach_s"] > 0 ? v["sample_poses"] / v["sample_reach_s"] : 0
        kd = v["sample_kdl_mean_us"] > 0 ? 1e6 / v["sample_kdl_mean_us"] : 0
        printf "| `swarmik reach` (warm starts within a voxel, %s attempts) | %s | %.1f (mean, wall) | %.0f | %s |\n", v["attempts"], v["sample_reach_reached"], 1e6 * v["sample_reach_s"] / v["sample_poses"], rr, (kd > 0 ? sprintf("%.1fx", rr / kd) : "")
        printf "| `swarmik solve --solver hybrid --iters %s` (each pose cold) | %s | %s | %.0f | %s |\n", v["attempts"], v["sample_solve_reached"], v["sample_solve_us"], 1e6 / v["sample_solve_mean_us"], (kd > 0 ? sprintf("%.1fx", (1e6 / v["sample_solve_mean_us"]) / kd) : "")
        if (kd > 0)
            printf "| KDL LMA, random restarts, 5 ms budget | %s | %s | %.0f | 1x |\n", v["sample_kdl_reached"], v["sample_kdl_us"], kd
        else
            print "| KDL LMA | skipped (Orocos KDL not installed) | | | |"
    }' "$F" | README_BLOCK_RAW=1 sh "$(dirname "$0")/readme_block.sh" reach-table - "$DOC"
