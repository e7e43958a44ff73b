# spread.awk - how solve --solutions spreads its answers over a family enumerated apart
# (srs.awk), for tests/cli/solutions.sh and make bench-solutions.
#
# awk -F, -v k=K -v n=JOINTS -f spread.awk FAMILY ANSWERS
# FAMILY: id,q1..qN (degrees), samples of each target's family; ANSWERS: solve's output
# (id, solution, q1..qN among its columns).  The distance is the distinct rule's: the largest
# joint difference, modulo 360 (degrees).  Per target, one line:
#   id,answers,min_pair,off_family,cover,cover_fps,lower
# min_pair the least distance between two answers; off_family the largest distance from an
# answer to its nearest family sample; cover the covering radius, the largest distance from a
# family sample to its nearest answer; cover_fps the same for farthest-point sampling done
# here on the family samples from the same first answer, as many answers; lower a lower bound
# of the least covering radius any that many answers achieve (half the distance of the next
# farthest-point choice: k + 1 samples that far apart need k + 1 answers for a smaller one).
function ad(a) { a = a % 360; if (a < 0) a = -a; return a > 180 ? 360 - a : a }
function dist(X, i, Y, j,   m, d, c) { m = 0; for (c = 1; c <= n; c++) { d = ad(X[i, c] - Y[j, c]); if (d > m) m = d } return m }
FNR == 1 { f++; for (i = 1; i <= NF; i++) col[f, $i] = i; next }
f == 1 { id = $(col[1, "id"]); m = ++ns[id]; key = id SUBSEP m; for (c = 1; c <= n; c++) F[key, c] = $(col[1, "q" c]); next }
f == 2 { id = $(col[2, "id"]); m = ++na[id]; key = id SUBSEP m; ids[id] = 1; for (c = 1; c <= n; c++) A[key, c] = $(col[2, "q" c]) }
END {
    print "id,answers,min_pair,off_family,cover,cover_fps,lower"
    for (id in ids) {
        mp = 1e9; off = 0
        for (a = 1; a <= na[id]; a++) {
            for (b = 1; b < a; b++) { d = dist(A, id SUBSEP a, A, id SUBSEP b); if (d < mp) mp = d }
            best = 1e9; for (s = 1; s <= ns[id]; s++) { d = dist(A, id SUBSEP a, F, id SUBSEP s); if (d < best) best = d }
            if (best > off) off = best
        }
        cover = 0; for (s = 1; s <= ns[id]; s++) { best = 1e9
            for (a = 1; a <= na[id]; a++) { d = dist(F, id SUBSEP s, A, id SUBSEP a); if (d < best) best = d }
            if (best > cover) cover = best }
        # farthest-point sampling here: from the first answer, na[id] - 1 more, then one more
        for (s = 1; s <= ns[id]; s++) near[s] = dist(F, id SUBSEP s, A, id SUBSEP 1)
        for (c = 1; c <= na[id]; c++) { far = 0
            for (s = 1; s <= ns[id]; s++) if (!far || near[s] > near[far]) far = s
            if (c == na[id]) break
            for (s = 1; s <= ns[id]; s++) { d = dist(F, id SUBSEP s, F, id SUBSEP far); if (d < near[s]) near[s] = d } }
        fps = far ? near[far] : 0
        printf "%s,%d,%.4g,%.4g,%.4g,%.4g,%.4g\n", id, na[id], (na[id] > 1 ? mp : 0), off, cover, fps, fps / 2
    }
}
