# dh.awk - the DH chain of a robot file, written apart from the C code: the
# reference of the CLI tests (fk.awk, pose.awk load it first: awk -f dh.awk -f ...).
#
# load_robot(FILE): the rows a,alpha,d,theta,min,max (degrees) of a robot file,
# standard convention T_i = Rz(q_i + theta) Tz(d) Tx(a) Rx(alpha).
# fk(tol): T[1..3, 1..4], the chain's 4x4 product for the current row's columns
# q1..qN (degrees; col[] maps the header's names to fields), and inlim: 1 when
# every angle lies within its limits widened by tol degrees.
function load_robot(file,   line, f) {
    pi = atan2(0, -1); n = 0
    while ((getline line < file) > 0) {
        if (line ~ /^#/ || line ~ /^[ \t]*$/ || line ~ /^a,/) continue
        split(line, f, ",")
        n++; A[n] = f[1]; AL[n] = f[2] * pi / 180; D[n] = f[3]
        TH[n] = f[4] * pi / 180; LO[n] = f[5]; HI[n] = f[6]
    }
    close(file)
}
function fk(tol,   j, r, c, qd, th, ct, st, ca, sa) {
    for (r = 1; r <= 3; r++) for (c = 1; c <= 4; c++) T[r, c] = (r == c)
    inlim = 1
    for (j = 1; j <= n; j++) {
        qd = $(col["q" j]); if (qd < LO[j] - tol || qd > HI[j] + tol) inlim = 0
        th = qd * pi / 180 + TH[j]
        ct = cos(th); st = sin(th); ca = cos(AL[j]); sa = sin(AL[j])
        M[1,1] = ct; M[1,2] = -st * ca; M[1,3] = st * sa;  M[1,4] = A[j] * ct
        M[2,1] = st; M[2,2] = ct * ca;  M[2,3] = -ct * sa; M[2,4] = A[j] * st
        M[3,1] = 0;  M[3,2] = sa;       M[3,3] = ca;       M[3,4] = D[j]
        for (r = 1; r <= 3; r++)
            for (c = 1; c <= 4; c++)
                R[r, c] = T[r, 1] * M[1, c] + T[r, 2] * M[2, c] + T[r, 3] * M[3, c] + (c == 4 ? T[r, 4] : 0)
        for (r = 1; r <= 3; r++) for (c = 1; c <= 4; c++) T[r, c] = R[r, c]
    }
}
