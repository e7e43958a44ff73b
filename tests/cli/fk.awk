# fk.awk - forward kinematics written apart from the C code, for the CLI tests
# (awk -v robot=FILE -f dh.awk -f fk.awk: the chain is dh.awk's).
# Input: CSV with a header; columns q1..qN are read.  Output per row: the input
# row, then ",fx,fy,fz" (the position) and ",inlim" (1 when every angle lies
# within the limits, to 1e-6 degrees).
BEGIN { FS = ","; load_robot(robot) }
NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; print $0 ",fx,fy,fz,inlim"; next }
{
    fk(1e-6)
    printf "%s,%.12g,%.12g,%.12g,%d\n", $0, T[1,4], T[2,4], T[3,4], inlim
}
