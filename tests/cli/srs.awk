# srs.awk - the self-motion of a 7R arm with a spherical shoulder and wrist (the iiwa 14),
# enumerated apart from the C code, for tests/cli/solutions.sh.
#
# awk -v urdf=FILE -v tip=LINK [-v mode=family -v grid=DEG | -v mode=check] INPUT
# The chain from the URDF's root to tip (its joints' origins, rpy and axes, read here), as a
# product of exponentials at q = 0: g(q) = e1(q1) ... e7(q7) g0.  Joints 1-3 meet at the
# shoulder S, 5-7 at the wrist W0 (checked).  For a pose (R, p) the wrist must reach
# W = p + R R0^T (W0 - p0); the elbow (joint 4) sets |W - S| (two angles at most, Paden and
# Kahan's third subproblem); each joint 3 angle on a grid of grid degrees then leaves joints 1
# and 2 at most two ways (the second subproblem), and the wrist's rotation joints 5-7 two ways
# (the second, then the first).  Every answer within the URDF's limits is printed.
#   mode=family: INPUT id,x,y,z,qx,qy,qz,qw; prints id,q1..q7 (degrees), each answer
#       re-checked by the chain's FK here (1e-9 m and rad; else a line "bad ...").
#   mode=check: INPUT rows with id,x,y,z,qx,qy,qz,qw,q1..q7 (degrees, solve's output);
#       prints id,pos_err,rot_err,inlim: the FK's errors and whether within the limits.
function dot(a, b) { return a[1] * b[1] + a[2] * b[2] + a[3] * b[3] }
function cross(a, b, c) { c[1] = a[2] * b[3] - a[3] * b[2]; c[2] = a[3] * b[1] - a[1] * b[3]; c[3] = a[1] * b[2] - a[2] * b[1] }
function setv(a, x, y, z) { a[1] = x; a[2] = y; a[3] = z }
function copyv(a, b) { b[1] = a[1]; b[2] = a[2]; b[3] = a[3] }
function matv(M, v, out,   i) { for (i = 1; i <= 3; i++) out[i] = M[i, 1] * v[1] + M[i, 2] * v[2] + M[i, 3] * v[3] }
function mattv(M, v, out,   i) { for (i = 1; i <= 3; i++) out[i] = M[1, i] * v[1] + M[2, i] * v[2] + M[3, i] * v[3] }
function matmul(A, B, C,   i, k, X) { for (i = 1; i <= 3; i++) for (k = 1; k <= 3; k++) X[i, k] = A[i, 1] * B[1, k] + A[i, 2] * B[2, k] + A[i, 3] * B[3, k]
    for (i = 1; i <= 3; i++) for (k = 1; k <= 3; k++) C[i, k] = X[i, k] }
function mattmul(A, B, C,   i, k, X) { for (i = 1; i <= 3; i++) for (k = 1; k <= 3; k++) X[i, k] = A[1, i] * B[1, k] + A[2, i] * B[2, k] + A[3, i] * B[3, k]
    for (i = 1; i <= 3; i++) for (k = 1; k <= 3; k++) C[i, k] = X[i, k] }
# M = the rotation by t about the unit axis w (Rodrigues)
function rot(w, t, M,   c, s, v) { c = cos(t); s = sin(t); v = 1 - c
    M[1, 1] = c + w[1] * w[1] * v; M[1, 2] = w[1] * w[2] * v - w[3] * s; M[1, 3] = w[1] * w[3] * v + w[2] * s
    M[2, 1] = w[2] * w[1] * v + w[3] * s; M[2, 2] = c + w[2] * w[2] * v; M[2, 3] = w[2] * w[3] * v - w[1] * s
    M[3, 1] = w[3] * w[1] * v - w[2] * s; M[3, 2] = w[3] * w[2] * v + w[1] * s; M[3, 3] = c + w[3] * w[3] * v }
function wrap(t) { while (t > pi) t -= 2 * pi; while (t <= -pi) t += 2 * pi; return t }
# the first subproblem: the angle about w taking u to v (their parts square to w)
function sp1(w, u, v,   a, b, up, vp, c) { a = dot(w, u); b = dot(w, v)
    setv(up, u[1] - a * w[1], u[2] - a * w[2], u[3] - a * w[3]); setv(vp, v[1] - b * w[1], v[2] - b * w[2], v[3] - b * w[3])
    cross(up, vp, c); return atan2(dot(w, c), dot(up, vp)) }
# the second: rot(w1, t1) rot(w2, t2) u = v; the solutions in S1[k], S2[k]; returns how many
function sp2(w1, w2, u, v,   c, al, be, g2, x, z, k, m, sg) {
    c = dot(w1, w2); cross(w1, w2, x)
    al = (c * dot(w2, u) - dot(w1, v)) / (c * c - 1); be = (c * dot(w1, v) - dot(w2, u)) / (c * c - 1)
    g2 = (dot(u, u) - al * al - be * be - 2 * al * be * c) / dot(x, x)
    if (g2 < 0) return 0
    m = 0
    for (k = 0; k < 2; k++) { sg = (k ? -1 : 1) * sqrt(g2)
        setv(z, al * w1[1] + be * w2[1] + sg * x[1], al * w1[2] + be * w2[2] + sg * x[2], al * w1[3] + be * w2[3] + sg * x[3])
        m++; S2[m] = sp1(w2, u, z); S1[m] = sp1(w1, z, v)
        if (g2 == 0) break }
    return m
}
function num(line, key,   s) { if (!match(line, key "=\"[^\"]*\"")) return ""; s = substr(line, RSTART + length(key) + 2, RLENGTH - length(key) - 3); return s }
function load(file,   c, line, inj, name, f, nj, j, k, link, chain, cnt, T, R0, M, a, b, i, P, Q) {
    pi = atan2(0, -1); inj = 0
    while ((getline line < file) > 0) {
        # (a transmission's <joint name=...> has no type: not a joint of the chain)
        if (line ~ /<joint / && num(line, "type") != "") { inj = 1; name = num(line, "name"); JT[name] = num(line, "type"); JX[name] = "0 0 0"; JR[name] = "0 0 0"; JA[name] = "1 0 0" }
        if (!inj) continue
        if (line ~ /<origin /) { if (num(line, "xyz") != "") JX[name] = num(line, "xyz"); if (num(line, "rpy") != "") JR[name] = num(line, "rpy") }
        if (line ~ /<axis /) JA[name] = num(line, "xyz")
        if (line ~ /<parent /) JP[name] = num(line, "link")
        if (line ~ /<child /) { JC[name] = num(line, "link"); BY[JC[name]] = name }
        if (line ~ /<limit /) { JLO[name] = num(line, "lower"); JHI[name] = num(line, "upper") }
        if (line ~ /<\/joint>/) inj = 0
    }
    close(file)
    cnt = 0; link = tip
    while (link in BY) { chain[++cnt] = BY[link]; link = JP[BY[link]] }
    N = 0; setv(P, 0, 0, 0); for (i = 1; i <= 3; i++) for (k = 1; k <= 3; k++) RT[i, k] = (i == k)
    for (j = cnt; j >= 1; j--) { name = chain[j]
        split(JX[name], f, " "); setv(a, f[1], f[2], f[3]); matv(RT, a, b); setv(P, P[1] + b[1], P[2] + b[2], P[3] + b[3])
        split(JR[name], f, " "); setv(a, 0, 0, 1); rot(a, f[3], M); setv(a, 0, 1, 0); rot(a, f[2], Q); matmul(M, Q, M); setv(a, 1, 0, 0); rot(a, f[1], Q); matmul(M, Q, M)
        matmul(RT, M, RT)
        # the origin's transform kept for fk(): OX, OR; OJ the joint it moves (0: fixed)
        c = cnt - j + 1; split(JX[name], f, " "); for (k = 1; k <= 3; k++) OX[c, k] = f[k]
        for (i = 1; i <= 3; i++) for (k = 1; k <= 3; k++) OR[c, i, k] = M[i, k]
        OJ[c] = JT[name] == "fixed" ? 0 : N + 1
        if (JT[name] == "fixed") continue
        N++; split(JA[name], f, " "); setv(a, f[1], f[2], f[3]); matv(RT, a, b)
        for (k = 1; k <= 3; k++) { W[N, k] = b[k]; O[N, k] = P[k]; LA[N, k] = f[k] }
        LO[N] = JLO[name]; HI[N] = JHI[name]; CH[N] = name
    }
    copyv(P, P0); for (i = 1; i <= 3; i++) for (k = 1; k <= 3; k++) R0[i, k] = RT[i, k]
    for (i = 1; i <= 3; i++) for (k = 1; k <= 3; k++) G0[i, k] = R0[i, k]
    NCH = cnt
}
function axis(j, w) { setv(w, W[j, 1], W[j, 2], W[j, 3]) }
function point(j, p) { setv(p, O[j, 1], O[j, 2], O[j, 3]) }
# the distance from point p to joint j's axis
function off_axis(j, p,   w, o, d, t) { axis(j, w); point(j, o); setv(d, p[1] - o[1], p[2] - o[2], p[3] - o[3]); t = dot(d, w)
    return sqrt((d[1] - t * w[1]) ^ 2 + (d[2] - t * w[2]) ^ 2 + (d[3] - t * w[3]) ^ 2) }
# the chain's FK (joint values Q[1..N] in rad, the URDF's transforms one after another): FP, FR
function fk(   j, a, b, M, k, i) {
    setv(FP, 0, 0, 0); for (i = 1; i <= 3; i++) for (k = 1; k <= 3; k++) FR[i, k] = (i == k)
    for (j = 1; j <= NCH; j++) {
        setv(a, OX[j, 1], OX[j, 2], OX[j, 3]); matv(FR, a, b); setv(FP, FP[1] + b[1], FP[2] + b[2], FP[3] + b[3])
        for (i = 1; i <= 3; i++) for (k = 1; k <= 3; k++) M[i, k] = OR[j, i, k]
        matmul(FR, M, FR)
        if (OJ[j] == 0) continue
        setv(a, LA[OJ[j], 1], LA[OJ[j], 2], LA[OJ[j], 3]); rot(a, Q[OJ[j]], M); matmul(FR, M, FR) }
}
# the target's rotation TR from the row's quaternion, its position TP
function target(   x, y, z, w, n) {
    x = $(col["qx"]); y = $(col["qy"]); z = $(col["qz"]); w = $(col["qw"]); n = sqrt(x * x + y * y + z * z + w * w); x /= n; y /= n; z /= n; w /= n
    TR[1,1] = 1 - 2 * (y * y + z * z); TR[1,2] = 2 * (x * y - z * w); TR[1,3] = 2 * (x * z + y * w)
    TR[2,1] = 2 * (x * y + z * w); TR[2,2] = 1 - 2 * (x * x + z * z); TR[2,3] = 2 * (y * z - x * w)
    TR[3,1] = 2 * (x * z - y * w); TR[3,2] = 2 * (y * z + x * w); TR[3,3] = 1 - 2 * (x * x + y * y)
    setv(TP, $(col["x"]), $(col["y"]), $(col["z"]))
}
# the FK's errors against the target: EP (m), ER (rad, the geodesic angle)
function errors(   i, k, E, t) { fk()
    EP = sqrt((FP[1] - TP[1]) ^ 2 + (FP[2] - TP[2]) ^ 2 + (FP[3] - TP[3]) ^ 2)
    mattmul(TR, FR, E); t = (E[1,1] + E[2,2] + E[3,3] - 1) / 2
    ER = atan2(0.5 * sqrt((E[3,2] - E[2,3]) ^ 2 + (E[1,3] - E[3,1]) ^ 2 + (E[2,1] - E[1,2]) ^ 2), t) }
function inlim(   j) { for (j = 1; j <= N; j++) if (Q[j] < LO[j] - 1e-9 || Q[j] > HI[j] + 1e-9) return 0; return 1 }
function emit(   j) { for (j = 1; j <= N; j++) Q[j] = wrap(Q[j]); if (!inlim()) return
    errors(); if (EP > 1e-9 || ER > 1e-9) { print "bad " $(col["id"]) ": the enumeration's answer is off by " EP " m, " ER " rad"; return }
    printf "%s", $(col["id"]); for (j = 1; j <= N; j++) printf ",%.12g", Q[j] * 180 / pi; print "" }
function family(   S, W0, Wt, d, u, v, w4, r4, w, wq, u3, w1, w2, w3, w5, w6, w7, R, M, R567, n4, k4, t4, t3, steps, s, n2, k2, n5, k5, up, vp, c, a, b, dp, cf, phi, t0, q1s, q2s, i, e, va, vb, A1, A2) {
    point(2, S); point(6, W0)
    # W = p + R R0^T (W0 - p0)
    setv(d, W0[1] - P0[1], W0[2] - P0[2], W0[3] - P0[3]); mattv(G0, d, u); matv(TR, u, v); setv(Wt, TP[1] + v[1], TP[2] + v[2], TP[3] + v[3])
    setv(w, Wt[1] - S[1], Wt[2] - S[2], Wt[3] - S[3]); dp = sqrt(dot(w, w))
    # the elbow: |rot(w4, q4) (W0 - r4) + r4 - S| = |W - S|
    axis(4, w4); point(4, r4); setv(u, W0[1] - r4[1], W0[2] - r4[2], W0[3] - r4[3]); setv(v, S[1] - r4[1], S[2] - r4[2], S[3] - r4[3])
    a = dot(w4, u); b = dot(w4, v)
    setv(up, u[1] - a * w4[1], u[2] - a * w4[2], u[3] - a * w4[3]); setv(vp, v[1] - b * w4[1], v[2] - b * w4[2], v[3] - b * w4[3])
    cross(up, vp, c); t0 = atan2(dot(w4, c), dot(up, vp))
    cf = (dot(up, up) + dot(vp, vp) - (dp * dp - (a - b) ^ 2)) / (2 * sqrt(dot(up, up) * dot(vp, vp)))
    if (cf > 1 || cf < -1) return
    phi = atan2(sqrt(1 - cf * cf), cf)
    axis(1, w1); axis(2, w2); axis(3, w3); axis(5, w5); axis(6, w6); axis(7, w7)
    steps = int((HI[3] - LO[3]) / (grid * pi / 180))
    for (k4 = 0; k4 < 2; k4++) { t4 = t0 + (k4 ? -phi : phi)
        rot(w4, t4, M); matv(M, up, va); setv(wq, va[1] + a * w4[1] + r4[1] - S[1], va[2] + a * w4[2] + r4[2] - S[2], va[3] + a * w4[3] + r4[3] - S[3])
        for (s = 0; s <= steps; s++) { t3 = LO[3] + (HI[3] - LO[3]) * s / steps
            rot(w3, t3, M); matv(M, wq, u3)
            n2 = sp2(w1, w2, u3, w); A1[1] = S1[1]; A2[1] = S2[1]; A1[2] = S1[2]; A2[2] = S2[2]
            for (k2 = 1; k2 <= n2; k2++) { q1s = A1[k2]; q2s = A2[k2]
                rot(w1, q1s, R); rot(w2, q2s, M); matmul(R, M, R); rot(w3, t3, M); matmul(R, M, R); rot(w4, t4, M); matmul(R, M, R)
                # rot5 rot6 rot7 = R^T Rt R0^T
                mattmul(R, TR, R567); for (i = 1; i <= 3; i++) for (e = 1; e <= 3; e++) M[i, e] = G0[e, i]; matmul(R567, M, R567)
                matv(R567, w7, vb); n5 = sp2(w5, w6, w7, vb)
                for (k5 = 1; k5 <= n5; k5++) { Q[5] = S1[k5]; Q[6] = S2[k5]
                    cross(w7, w5, va); if (dot(va, va) < 1e-12) cross(w7, w6, va)
                    rot(w5, Q[5], M); rot(w6, Q[6], R); matmul(M, R, M); matv(R567, va, vb); mattv(M, vb, u)
                    Q[7] = sp1(w7, va, u); Q[1] = q1s; Q[2] = q2s; Q[3] = t3; Q[4] = t4
                    emit() } } } }
}
BEGIN { FS = ","; load(urdf)
    if (N != 7) { print "bad: " N " joints, not 7"; exit 1 }
    setv(x, O[2, 1], O[2, 2], O[2, 3]); if (off_axis(1, x) > 1e-9 || off_axis(3, x) > 1e-9) { print "bad: joints 1-3 do not meet"; exit 1 }
    setv(x, O[6, 1], O[6, 2], O[6, 3]); if (off_axis(5, x) > 1e-9 || off_axis(7, x) > 1e-9) { print "bad: joints 5-7 do not meet"; exit 1 }
    if (mode == "family") { printf "id"; for (j = 1; j <= N; j++) printf ",q%d", j; print "" }
    if (mode == "check") print "id,pos_err,rot_err,inlim"
}
FNR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
mode == "family" { target(); family(); next }
mode == "check" { target(); for (j = 1; j <= N; j++) Q[j] = $(col["q" j]) * pi / 180; errors()
    printf "%s,%.3g,%.3g,%d\n", $(col["id"]), EP, ER, inlim() }
