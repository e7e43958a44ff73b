# fk.awk - forward kinematics written apart from the C code, for the CLI tests.
#
# The DH table comes from a robot file (-v robot=FILE: a,alpha,d,theta,min,max,
# degrees), standard convention T_i = Rz(q_i + theta) Tz(d) Tx(a) Rx(alpha),
# chained as 4x4 products.  Input: CSV with a header; columns q1..qN are read.
# Output per row: the input row, then ",fx,fy,fz" (the position) and
# ",inlim" (1 when every angle lies within the limits).
BEGIN {
    FS = ","; pi = atan2(0, -1); n = 0
    while ((getline line < robot) > 0) {
        if (line ~ /^#/ || line ~ /^[ \t]*$/ || line ~ /^a,/) continue
        split(line, f, ",")
        n++; A[n] = f[1]; AL[n] = f[2] * pi / 180; D[n] = f[3]
        TH[n] = f[4] * pi / 180; LO[n] = f[5]; HI[n] = f[6]
    }
}
NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; print $0 ",fx,fy,fz,inlim"; next }
{
    for (r = 1; r <= 3; r++) for (c = 1; c <= 4; c++) T[r, c] = (r == c)
    inlim = 1
    for (j = 1; j <= n; j++) {
        qd = $(col["q" j]); if (qd < LO[j] - 1e-6 || qd > HI[j] + 1e-6) inlim = 0
        th = qd * pi / 180 + TH[j]
        ct = cos(th); st = sin(th); ca = cos(AL[j]); sa = sin(AL[j])
        M[1,1] = ct; M[1,2] = -st * ca; M[1,3] = st * sa;  M[1,4] = A[j] * ct
        M[2,1] = st; M[2,2] = ct * ca;  M[2,3] = -ct * sa; M[2,4] = A[j] * st
        M[3,1] = 0;  M[3,2] = sa;       M[3,3] = ca;       M[3,4] = D[j]
        for (r = 1; r <= 3; r++) {
            for (c = 1; c <= 4; c++)
                R[r, c] = T[r, 1] * M[1, c] + T[r, 2] * M[2, c] + T[r, 3] * M[3, c] + (c == 4 ? T[r, 4] : 0)
        }
        for (r = 1; r <= 3; r++) for (c = 1; c <= 4; c++) T[r, c] = R[r, c]
    }
    printf "%s,%.12g,%.12g,%.12g,%d\n", $0, T[1,4], T[2,4], T[3,4], inlim
}
