# pose.awk - the tool's pose written apart from the C code, for the CLI tests of pose targets.
#
# awk -v robot=FILE -f dh.awk -f pose.awk: the chain (a robot file's DH table) is dh.awk's.
# Input: CSV with a header and columns q1..qN (degrees).
#   -v mode=target [-v axis=1]: print id,x,y,z,qx,qy,qz,qw (the quaternion by Shepperd's
#       method, qw >= 0) or id,x,y,z,ax,ay,az (the tool's z axis) of each row's pose.
#   -v mode=check: the rows are solve's output for such targets; print per row
#       id,pos_err,rot_err,inlim,error_m,rot_error_rad,status: the position error and the
#       rotation error (geodesic angle, or the angle between the z axes) computed here.
BEGIN {
    FS = ","; load_robot(robot)
    if (mode == "target") print axis ? "id,x,y,z,ax,ay,az" : "id,x,y,z,qx,qy,qz,qw"
    if (mode == "check") print "id,pos_err,rot_err,inlim,error_m,rot_error_rad,status"
}
function quat(   tr, s) {
    tr = T[1,1] + T[2,2] + T[3,3]
    if (tr > 0) { s = 2 * sqrt(tr + 1); qw = s / 4; qx = (T[3,2] - T[2,3]) / s; qy = (T[1,3] - T[3,1]) / s; qz = (T[2,1] - T[1,2]) / s }
    else if (T[1,1] > T[2,2] && T[1,1] > T[3,3]) { s = 2 * sqrt(1 + T[1,1] - T[2,2] - T[3,3]); qx = s / 4; qy = (T[1,2] + T[2,1]) / s; qz = (T[1,3] + T[3,1]) / s; qw = (T[3,2] - T[2,3]) / s }
    else if (T[2,2] > T[3,3]) { s = 2 * sqrt(1 + T[2,2] - T[1,1] - T[3,3]); qy = s / 4; qx = (T[1,2] + T[2,1]) / s; qz = (T[2,3] + T[3,2]) / s; qw = (T[1,3] - T[3,1]) / s }
    else { s = 2 * sqrt(1 + T[3,3] - T[1,1] - T[2,2]); qz = s / 4; qx = (T[1,3] + T[3,1]) / s; qy = (T[2,3] + T[3,2]) / s; qw = (T[2,1] - T[1,2]) / s }
    if (qw < 0) { qx = -qx; qy = -qy; qz = -qz; qw = -qw }
}
NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
mode == "target" {
    fk(1e-9)
    if (axis) printf "%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", $(col["id"]), T[1,4], T[2,4], T[3,4], T[1,3], T[2,3], T[3,3]
    else { quat(); printf "%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", $(col["id"]), T[1,4], T[2,4], T[3,4], qx, qy, qz, qw }
    next
}
mode == "check" {
    fk(1e-9)
    dx = T[1,4] - $(col["x"]); dy = T[2,4] - $(col["y"]); dz = T[3,4] - $(col["z"])
    pe = sqrt(dx * dx + dy * dy + dz * dz)
    if ("ax" in col) {
        ax = $(col["ax"]); ay = $(col["ay"]); az = $(col["az"])
        cx = T[2,3] * az - T[3,3] * ay; cy = T[3,3] * ax - T[1,3] * az; cz = T[1,3] * ay - T[2,3] * ax
        re = atan2(sqrt(cx * cx + cy * cy + cz * cz), T[1,3] * ax + T[2,3] * ay + T[3,3] * az)
    } else {
        # the target's rotation from its quaternion, then the angle of Rt^T R
        x = $(col["qx"]); y = $(col["qy"]); z = $(col["qz"]); w = $(col["qw"])
        G[1,1] = 1 - 2 * (y * y + z * z); G[1,2] = 2 * (x * y - z * w); G[1,3] = 2 * (x * z + y * w)
        G[2,1] = 2 * (x * y + z * w); G[2,2] = 1 - 2 * (x * x + z * z); G[2,3] = 2 * (y * z - x * w)
        G[3,1] = 2 * (x * z - y * w); G[3,2] = 2 * (y * z + x * w); G[3,3] = 1 - 2 * (x * x + y * y)
        for (i = 1; i <= 3; i++) for (k = 1; k <= 3; k++) E[i, k] = G[1,i] * T[1,k] + G[2,i] * T[2,k] + G[3,i] * T[3,k]
        vx = E[3,2] - E[2,3]; vy = E[1,3] - E[3,1]; vz = E[2,1] - E[1,2]
        re = atan2(0.5 * sqrt(vx * vx + vy * vy + vz * vz), 0.5 * (E[1,1] + E[2,2] + E[3,3] - 1))
    }
    printf "%s,%.17g,%.17g,%d,%s,%s,%s\n", $(col["id"]), pe, re, inlim, $(col["error_m"]), $(col["rot_error_rad"]), $(col["status"])
}
