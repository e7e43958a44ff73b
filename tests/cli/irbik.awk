# irbik.awk - every inverse-kinematics solution of the ABB IRB 2400 within its limits, closed
# form, written apart from the C code (the textbook solution of an arm with a spherical wrist:
# the wrist centre from the pose, joint 1 from its direction, joints 2 and 3 a planar 2R problem,
# joints 4, 5 and 6 the x-y-x Euler angles of the wrist's rotation).
#
# The chain, typed from data/robots/irb2400.urdf (base_link to tool0): Rz(q1), (0.1, 0, 0.615)
# Ry(q2), (0, 0, 0.705) Ry(q3), (0.258, 0, 0.135) Rx(q4), (0.497, 0, 0) Ry(q5), (0.085, 0, 0)
# Rx(q6), then tool0 turned by 90 degrees about y.
# Input: CSV with a header, columns id,x,y,z,qx,qy,qz,qw: tool0's pose in base_link.
# Output: id,k,q1..q6 (degrees, each joint moved by whole turns into its limits) for every
# solution whose FK (computed here) is within -v tol (default 1e-6) m and rad of the target and
# that lies within the limits; solutions within 1e-6 degrees of an earlier one are left out.
BEGIN {
    FS = ","; OFS = ","; pi = atan2(0, -1)
    if (tol == "") tol = 1e-6
    LO[1] = -3.1416; HI[1] = 3.1416; LO[2] = -1.7453; HI[2] = 1.9199; LO[3] = -1.0472; HI[3] = 1.1345
    LO[4] = -3.49; HI[4] = 3.49; LO[5] = -2.0944; HI[5] = 2.0944; LO[6] = -6.9813; HI[6] = 6.9813
    L2 = 0.705; B1 = 0.258 + 0.497; B3 = 0.135; L3 = sqrt(B1 * B1 + B3 * B3); PSI = atan2(B1, B3)
    print "id,k,q1,q2,q3,q4,q5,q6"
}
function acos(x) { if (x > 1) x = 1; if (x < -1) x = -1; return atan2(sqrt(1 - x * x), x) }
function wrap(a) { while (a > pi) a -= 2 * pi; while (a <= -pi) a += 2 * pi; return a }
function ident(M,   r, c) { for (r = 1; r <= 3; r++) for (c = 1; c <= 4; c++) M[r, c] = (r == c) }
# F = F * [rotation about axis (1 x, 2 y, 3 z) by th, after the translation tx, ty, tz]
function step(tx, ty, tz, axis, th,   r, c, k, G, ct, st) {
    for (r = 1; r <= 3; r++) F[r, 4] += F[r, 1] * tx + F[r, 2] * ty + F[r, 3] * tz
    ct = cos(th); st = sin(th); ident(G)
    if (axis == 1) { G[2,2] = ct; G[2,3] = -st; G[3,2] = st; G[3,3] = ct }
    if (axis == 2) { G[1,1] = ct; G[1,3] = st; G[3,1] = -st; G[3,3] = ct }
    if (axis == 3) { G[1,1] = ct; G[1,2] = -st; G[2,1] = st; G[2,2] = ct }
    for (r = 1; r <= 3; r++) { for (c = 1; c <= 3; c++) { W[c] = 0; for (k = 1; k <= 3; k++) W[c] += F[r, k] * G[k, c] }
        for (c = 1; c <= 3; c++) F[r, c] = W[c] }
}
function fk(q) {
    ident(F)
    step(0, 0, 0, 3, q[1]); step(0.1, 0, 0.615, 2, q[2]); step(0, 0, 0.705, 2, q[3])
    step(0.258, 0, 0.135, 1, q[4]); step(0.497, 0, 0, 2, q[5]); step(0.085, 0, 0, 1, q[6])
    step(0, 0, 0, 2, pi / 2)
}
function try(q,   r, c, e, tr, ang, j, m, d, s, v) {    # keep q when its FK is the target
    fk(q); e = 0
    for (r = 1; r <= 3; r++) e += (F[r, 4] - T[r, 4]) ^ 2
    tr = 0; for (r = 1; r <= 3; r++) for (c = 1; c <= 3; c++) tr += F[r, c] * T[r, c]
    ang = acos((tr - 1) / 2)
    if (sqrt(e) > tol + 0 || ang > tol + 0) return
    for (j = 1; j <= 6; j++) {                             # into the limits by whole turns
        v = wrap(q[j]); if (v < LO[j]) v += 2 * pi; if (v > HI[j]) v -= 2 * pi
        if (v < LO[j] || v > HI[j]) return
        q[j] = v }
    for (s = 1; s <= ns; s++) { m = 0
        for (j = 1; j <= 6; j++) { d = wrap(q[j] - S[s, j]); d = d < 0 ? -d : d; if (d > m) m = d }
        if (m < 1e-6 * pi / 180) return }
    ns++; for (j = 1; j <= 6; j++) S[ns, j] = q[j]
}
NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
{
    qx = $(col["qx"]); qy = $(col["qy"]); qz = $(col["qz"]); qw = $(col["qw"])
    T[1,1] = 1 - 2 * (qy * qy + qz * qz); T[1,2] = 2 * (qx * qy - qz * qw); T[1,3] = 2 * (qx * qz + qy * qw)
    T[2,1] = 2 * (qx * qy + qz * qw); T[2,2] = 1 - 2 * (qx * qx + qz * qz); T[2,3] = 2 * (qy * qz - qx * qw)
    T[3,1] = 2 * (qx * qz - qy * qw); T[3,2] = 2 * (qy * qz + qx * qw); T[3,3] = 1 - 2 * (qx * qx + qy * qy)
    T[1,4] = $(col["x"]); T[2,4] = $(col["y"]); T[3,4] = $(col["z"])
    # joint 6's frame R6 = T Ry(-90): its x axis (joint 6's) is tool0's z
    for (r = 1; r <= 3; r++) C[r] = T[r, 4] - 0.085 * T[r, 3]     # the wrist centre
    ns = 0
    for (s1 = 0; s1 <= 1; s1++) {
        t1 = wrap(atan2(C[2], C[1]) + s1 * pi)
        u = cos(t1) * C[1] + sin(t1) * C[2]                  # C in joint 1's frame: (u, 0, w)
        X = u - 0.1; Z = C[3] - 0.615
        K = (X * X + Z * Z - L2 * L2 - L3 * L3) / (2 * L2)   # -B1 sin q3 + B3 cos q3 = L3 cos(q3 + PSI)
        if (K > L3 * (1 + 1e-12) || K < -L3 * (1 + 1e-12)) continue
        for (s3 = -1; s3 <= 1; s3 += 2) {
            t3 = s3 * acos(K / L3) - PSI
            g1 = B1 * cos(t3) + B3 * sin(t3); g3 = L2 - B1 * sin(t3) + B3 * cos(t3)
            t2 = atan2(X, Z) - atan2(g1, g3)                 # Ry turns the angle atan2(x, z) by q2
            # the wrist's rotation M = (Rz(q1) Ry(q2 + q3))^T R6 = Rx(q4) Ry(q5) Rx(q6)
            c1 = cos(t1); n1 = sin(t1); c23 = cos(t2 + t3); n23 = sin(t2 + t3)
            for (c = 1; c <= 3; c++) {                     # R6's column c = T Ry(-90)'s
                R6[1, c] = c == 1 ? T[1, 3] : c == 2 ? T[1, 2] : -T[1, 1]
                R6[2, c] = c == 1 ? T[2, 3] : c == 2 ? T[2, 2] : -T[2, 1]
                R6[3, c] = c == 1 ? T[3, 3] : c == 2 ? T[3, 2] : -T[3, 1] }
            for (c = 1; c <= 3; c++) {                     # M = Ry(-(q2+q3)) Rz(-q1) R6
                a = c1 * R6[1, c] + n1 * R6[2, c]; b = -n1 * R6[1, c] + c1 * R6[2, c]; h = R6[3, c]
                M[1, c] = c23 * a - n23 * h; M[2, c] = b; M[3, c] = n23 * a + c23 * h }
            for (s5 = -1; s5 <= 1; s5 += 2) {
                t5 = s5 * acos(M[1, 1]); n5 = sin(t5)
                if (n5 > -1e-12 && n5 < 1e-12) continue       # wrist singular: a family, skipped
                q[1] = t1; q[2] = wrap(t2); q[3] = wrap(t3); q[5] = t5
                q[4] = atan2(M[2, 1] / n5, -M[3, 1] / n5); q[6] = atan2(M[1, 2] / n5, M[1, 3] / n5)
                try(q)
            }
        }
    }
    for (s = 1; s <= ns; s++) { printf "%s,%d", $(col["id"]), s; for (j = 1; j <= 6; j++) printf ",%.12f", S[s, j] * 180 / pi; print "" }
}
