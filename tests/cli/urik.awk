# urik.awk - every inverse-kinematics solution of a UR5-class arm, closed form, written apart
# from the C code (the standard analytic solution of the UR family's DH chain: Hawkins 2013).
#
# DH (standard): d1, a2, a3, d4, d5, d6 as -v values (UR5's by default); alpha = 90,0,0,90,-90,0.
# Input: CSV with a header, columns id,x,y,z,qx,qy,qz,qw: the flange pose in the DH base frame,
# turned first by -v yaw DEG about z (a URDF base_link is the DH base turned by 180 degrees).
# Output: id,k,q1..q6 (degrees, -180..180) for every solution whose FK (computed here) is within
# -v tol (default 1e-6) m and rad of the target; solutions within 1e-6 degrees of an earlier one are left out.
BEGIN {
    FS = ","; OFS = ","; pi = atan2(0, -1)
    if (tol == "") tol = 1e-6
    if (d1 == "") d1 = 0.089159; if (a2 == "") a2 = -0.425; if (a3 == "") a3 = -0.39225
    if (d4 == "") d4 = 0.10915; if (d5 == "") d5 = 0.09465; if (d6 == "") d6 = 0.0823
    D[1] = d1; D[2] = 0; D[3] = 0; D[4] = d4; D[5] = d5; D[6] = d6
    A[1] = 0; A[2] = a2; A[3] = a3; A[4] = 0; A[5] = 0; A[6] = 0
    AL[1] = pi / 2; AL[2] = 0; AL[3] = 0; AL[4] = pi / 2; AL[5] = -pi / 2; AL[6] = 0
    print "id,k,q1,q2,q3,q4,q5,q6"
}
function acos(x) { if (x > 1) x = 1; if (x < -1) x = -1; return atan2(sqrt(1 - x * x), x) }
function asin(x) { if (x > 1) x = 1; if (x < -1) x = -1; return atan2(x, sqrt(1 - x * x)) }
function wrap(a) { while (a > pi) a -= 2 * pi; while (a <= -pi) a += 2 * pi; return a }
function fk(q,   i, r, c, k, ct, st, ca, sa) {          # F = A1..A6 (q[1..6] rad)
    for (r = 1; r <= 3; r++) for (c = 1; c <= 4; c++) F[r, c] = (r == c)
    for (i = 1; i <= 6; i++) {
        ct = cos(q[i]); st = sin(q[i]); ca = cos(AL[i]); sa = sin(AL[i])
        M[1,1] = ct; M[1,2] = -st * ca; M[1,3] = st * sa; M[1,4] = A[i] * ct
        M[2,1] = st; M[2,2] = ct * ca; M[2,3] = -ct * sa; M[2,4] = A[i] * st
        M[3,1] = 0; M[3,2] = sa; M[3,3] = ca; M[3,4] = D[i]
        for (r = 1; r <= 3; r++) for (c = 1; c <= 4; c++) {
            N[r, c] = F[r, 1] * M[1, c] + F[r, 2] * M[2, c] + F[r, 3] * M[3, c] + (c == 4 ? F[r, 4] : 0) }
        for (r = 1; r <= 3; r++) for (c = 1; c <= 4; c++) F[r, c] = N[r, c]
    }
}
function try(q,   r, c, e, tr, ang, j, m, d, s) {       # keep q when its FK is the target
    fk(q); e = 0
    for (r = 1; r <= 3; r++) e += (F[r, 4] - T[r, 4]) ^ 2
    tr = 0; for (r = 1; r <= 3; r++) for (c = 1; c <= 3; c++) tr += F[r, c] * T[r, c]
    ang = acos((tr - 1) / 2)
    if (sqrt(e) > tol + 0 || ang > tol + 0) return
    for (s = 1; s <= ns; s++) { m = 0
        for (j = 1; j <= 6; j++) { d = wrap(q[j] - S[s, j]); d = d < 0 ? -d : d; if (d > m) m = d }
        if (m < 1e-6 * pi / 180) return }
    ns++; for (j = 1; j <= 6; j++) S[ns, j] = q[j]
}
NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
{
    x = $(col["x"]); y = $(col["y"]); z = $(col["z"])
    qx = $(col["qx"]); qy = $(col["qy"]); qz = $(col["qz"]); qw = $(col["qw"])
    R[1,1] = 1 - 2 * (qy * qy + qz * qz); R[1,2] = 2 * (qx * qy - qz * qw); R[1,3] = 2 * (qx * qz + qy * qw)
    R[2,1] = 2 * (qx * qy + qz * qw); R[2,2] = 1 - 2 * (qx * qx + qz * qz); R[2,3] = 2 * (qy * qz - qx * qw)
    R[3,1] = 2 * (qx * qz - qy * qw); R[3,2] = 2 * (qy * qz + qx * qw); R[3,3] = 1 - 2 * (qx * qx + qy * qy)
    P[1] = x; P[2] = y; P[3] = z
    cy = cos(yaw * pi / 180); sy = sin(yaw * pi / 180)         # T = Rz(yaw) [R P]
    for (c = 1; c <= 3; c++) { T[1, c] = cy * R[1, c] - sy * R[2, c]; T[2, c] = sy * R[1, c] + cy * R[2, c]; T[3, c] = R[3, c] }
    T[1,4] = cy * P[1] - sy * P[2]; T[2,4] = sy * P[1] + cy * P[2]; T[3,4] = P[3]
    ns = 0
    p5x = T[1,4] - d6 * T[1,3]; p5y = T[2,4] - d6 * T[2,3]   # the wrist centre (frame 5's origin)
    rho = sqrt(p5x * p5x + p5y * p5y)
    for (s1 = -1; s1 <= 1; s1 += 2) {
        if (rho < abs(d4)) continue
        t1 = wrap(atan2(p5y, p5x) + s1 * acos(d4 / rho) + pi / 2)
        c1 = cos(t1); n1 = sin(t1)
        for (s5 = -1; s5 <= 1; s5 += 2) {
            t5 = s5 * acos((T[1,4] * n1 - T[2,4] * c1 - d4) / d6)
            n5 = sin(t5)
            if (n5 > -1e-12 && n5 < 1e-12) continue            # wrist singular: a family, skipped
            t6 = atan2((-T[1,2] * n1 + T[2,2] * c1) / n5, (T[1,1] * n1 - T[2,1] * c1) / n5)
            # T14 = A1^-1 T A6^-1 A5^-1 = A2 A3 A4: its x, y the planar 2R problem of q2, q3
            q[1] = t1; q[5] = t5; q[6] = t6; planar()
            for (s3 = -1; s3 <= 1; s3 += 2) {
                cc = (px * px + pz * pz - a2 * a2 - a3 * a3) / (2 * a2 * a3)
                if (cc > 1 + 1e-12 || cc < -1 - 1e-12) continue
                t3 = s3 * acos(cc)
                t2 = atan2(pz, px) - atan2(a3 * sin(t3), a2 + a3 * cos(t3))
                # q4: the rest of the rotation of T14 after q2 + q3
                t4 = atan2(r14y, r14x) - t2 - t3
                q[2] = wrap(t2); q[3] = wrap(t3); q[4] = wrap(t4)
                try(q)
            }
        }
    }
    for (s = 1; s <= ns; s++) { printf "%s,%d", $(col["id"]), s; for (j = 1; j <= 6; j++) printf ",%.12f", S[s, j] * 180 / pi; print "" }
}
function abs(v) { return v < 0 ? -v : v }
# T14 = A1(q1)^-1 T A6(q6)^-1 A5(q5)^-1: px, pz its translation's x and y; r14x, r14y its first column's x, y
function planar(   i, r, c, k, ct, st, ca, sa, B, G, H) {
    for (r = 1; r <= 3; r++) for (c = 1; c <= 4; c++) G[r, c] = T[r, c]
    for (r = 1; r <= 3; r++) G[r, 4] = T[r, 4]
    # left: A1^-1 G
    inv_dh(1, q[1]); mul_left(G)
    inv_dh(6, q[6]); mul_right(G)
    inv_dh(5, q[5]); mul_right(G)
    px = G[1, 4]; pz = G[2, 4]; r14x = G[1, 1]; r14y = G[2, 1]
}
function inv_dh(i, th,   ct, st, ca, sa, r, c) {         # V = A_i(th)^-1
    ct = cos(th); st = sin(th); ca = cos(AL[i]); sa = sin(AL[i])
    M[1,1] = ct; M[1,2] = -st * ca; M[1,3] = st * sa; M[1,4] = A[i] * ct
    M[2,1] = st; M[2,2] = ct * ca; M[2,3] = -ct * sa; M[2,4] = A[i] * st
    M[3,1] = 0; M[3,2] = sa; M[3,3] = ca; M[3,4] = D[i]
    for (r = 1; r <= 3; r++) for (c = 1; c <= 3; c++) V[r, c] = M[c, r]
    for (r = 1; r <= 3; r++) V[r, 4] = -(V[r, 1] * M[1, 4] + V[r, 2] * M[2, 4] + V[r, 3] * M[3, 4])
}
function mul_left(G,   r, c, W) {                         # G = V G
    for (r = 1; r <= 3; r++) for (c = 1; c <= 4; c++) W[r, c] = V[r, 1] * G[1, c] + V[r, 2] * G[2, c] + V[r, 3] * G[3, c] + (c == 4 ? V[r, 4] : 0)
    for (r = 1; r <= 3; r++) for (c = 1; c <= 4; c++) G[r, c] = W[r, c]
}
function mul_right(G,   r, c, W) {                        # G = G V
    for (r = 1; r <= 3; r++) for (c = 1; c <= 4; c++) W[r, c] = G[r, 1] * V[1, c] + G[r, 2] * V[2, c] + G[r, 3] * V[3, c] + (c == 4 ? G[r, 4] : 0)
    for (r = 1; r <= 3; r++) for (c = 1; c <= 4; c++) G[r, c] = W[r, c]
}
