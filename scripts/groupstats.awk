# scripts/groupstats.awk - order statistics per group, for the demo's tables and plots.
#
# Input: comma-separated lines whose last field is a number and whose other
# fields are the group key, already sorted so that each group's lines are
# together and its values ascend (sort -t, -k1,1 ... -kN,Ng).  Output, one
# line per group:  key...,median,p90,min,max,n
# The median of an even count is the mean of the two middle values; p90 is
# the nearest-rank 90th percentile (the value at rank ceil(0.9 n)).
# POSIX awk (mawk), no asort: the sorting is sort's job.
BEGIN { FS = ","; OFS = "," }
function flush(   m, r) {
    if (n == 0) return
    m = (n % 2) ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2
    r = int(0.9 * n); if (r < 0.9 * n) r++
    if (header != "") { print header, "median", "p90", "min", "max", "n"; header = "" }
    print key, sprintf("%.6g", m), sprintf("%.6g", v[r]), sprintf("%.6g", v[1]), sprintf("%.6g", v[n]), n
    n = 0
}
{
    k = $1; for (i = 2; i < NF; i++) k = k "," $i
    if (n > 0 && k != key) flush()
    key = k; v[++n] = $NF + 0
}
END { flush() }
