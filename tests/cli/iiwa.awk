# iiwa.awk - the iiwa 14's tool pose (data/robots/iiwa14.urdf, iiwa_link_ee) written apart from
# the C code: the URDF's joint origins typed in here (xyz, then rpy as Rz(y) Ry(p) Rx(r)),
# each revolute joint a turn about its z axis.
# Input: CSV with a header and columns q1..q7 (degrees) and x,y,z,qx,qy,qz,qw (the target).
# Output per row: id,pos_err,rot_err: |p - target| (m) and the largest entry of R - R(target)
# (the rotation matrices; no quaternion sign to choose).
BEGIN {
    FS = ","; CONVFMT = "%.17g"; pi = atan2(0, -1); h = pi / 2 # CONVFMT: h and pi into the strings below whole
    # joint k's origin in its parent: x y z roll pitch yaw; 8: the fixed tool0 joint
    split("0 0 0.1575 0 0 0", o1, " "); split("0 0 0.2025 " h " 0 " pi, o2, " ")
    split("0 0.2045 0 " h " 0 " pi, o3, " "); split("0 0 0.2155 " h " 0 0", o4, " ")
    split("0 0.1845 0 " (-h) " " pi " 0", o5, " "); split("0 0 0.2155 " h " 0 0", o6, " ")
    split("0 0.081 0 " (-h) " " pi " 0", o7, " "); split("0 0 0.045 0 " (-h) " 0", o8, " ")
    for (k = 1; k <= 6; k++) { O[1, k] = o1[k]; O[2, k] = o2[k]; O[3, k] = o3[k]; O[4, k] = o4[k]
        O[5, k] = o5[k]; O[6, k] = o6[k]; O[7, k] = o7[k]; O[8, k] = o8[k] }
    print "id,pos_err,rot_err"
}
function mul(   r, c) {                      # F = F * M
    for (r = 1; r <= 3; r++) for (c = 1; c <= 4; c++)
        N[r, c] = F[r, 1] * M[1, c] + F[r, 2] * M[2, c] + F[r, 3] * M[3, c] + (c == 4 ? F[r, 4] : 0)
    for (r = 1; r <= 3; r++) for (c = 1; c <= 4; c++) F[r, c] = N[r, c]
}
function origin(k,   cr, sr, cp, sp, cy, sy) { # M = the origin of joint k
    cr = cos(O[k, 4]); sr = sin(O[k, 4]); cp = cos(O[k, 5]); sp = sin(O[k, 5]); cy = cos(O[k, 6]); sy = sin(O[k, 6])
    M[1,1] = cy * cp; M[1,2] = cy * sp * sr - sy * cr; M[1,3] = cy * sp * cr + sy * sr; M[1,4] = O[k, 1]
    M[2,1] = sy * cp; M[2,2] = sy * sp * sr + cy * cr; M[2,3] = sy * sp * cr - cy * sr; M[2,4] = O[k, 2]
    M[3,1] = -sp; M[3,2] = cp * sr; M[3,3] = cp * cr; M[3,4] = O[k, 3]
}
function turn(a,   r, c) {                    # M = Rz(a)
    for (r = 1; r <= 3; r++) for (c = 1; c <= 4; c++) M[r, c] = (r == c)
    M[1,1] = cos(a); M[1,2] = -sin(a); M[2,1] = sin(a); M[2,2] = cos(a)
}
function abs(v) { return v < 0 ? -v : v }
NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
{
    for (r = 1; r <= 3; r++) for (c = 1; c <= 4; c++) F[r, c] = (r == c)
    for (k = 1; k <= 7; k++) { origin(k); mul(); turn($(col["q" k]) * pi / 180); mul() }
    origin(8); mul()
    x = $(col["qx"]); y = $(col["qy"]); z = $(col["qz"]); w = $(col["qw"])
    R[1,1] = 1 - 2 * (y * y + z * z); R[1,2] = 2 * (x * y - z * w); R[1,3] = 2 * (x * z + y * w)
    R[2,1] = 2 * (x * y + z * w); R[2,2] = 1 - 2 * (x * x + z * z); R[2,3] = 2 * (y * z - x * w)
    R[3,1] = 2 * (x * z - y * w); R[3,2] = 2 * (y * z + x * w); R[3,3] = 1 - 2 * (x * x + y * y)
    dx = F[1,4] - $(col["x"]); dy = F[2,4] - $(col["y"]); dz = F[3,4] - $(col["z"])
    e = 0; for (r = 1; r <= 3; r++) for (c = 1; c <= 3; c++) if (abs(F[r, c] - R[r, c]) > e) e = abs(F[r, c] - R[r, c])
    printf "%s,%.3g,%.3g\n", $(col["id"]), sqrt(dx * dx + dy * dy + dz * dz), e
}
