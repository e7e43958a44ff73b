#!/usr/bin/env python3
"""scripts/arm_spheres.py SWARMIK ROBOT RADIUS FLANGE_R BASE_Z [SAMPLES] - a sphere model of an arm.

Writes (stdout) the collision rows of the arm in ROBOT (a robot file): spheres of radius
RADIUS along every link, i.e. along the segment from frame i's origin to frame i+1's (fixed
in frame i: the joints of the presets turn about their frame's origin), at most RADIUS
apart; frame 0 (the base) also down to BASE_Z m above the base frame's floor; one sphere
of FLANGE_R on the end-effector frame.  Then `ignore,A,B` for the frame pairs whose
spheres touch in the zero configuration or in every one of SAMPLES random joint vectors
(MoveIt's setup assistant drops such "default" and "always" pairs the same way).  The
frames come from `SWARMIK fk --frames --pose` (frame 0 the base, N the end effector).
"""
import math
import random
import subprocess
import sys


def frames_of(swarmik, robot, rows):
    """Each joint vector's frames (4x4 row lists) from swarmik fk --frames --pose, rad."""
    n = len(rows[0])
    text = ",".join("q%d" % (j + 1) for j in range(n)) + "\n"
    text += "".join(",".join(repr(v) for v in r) + "\n" for r in rows)
    out = subprocess.run([swarmik, "fk", "--frames", "--pose", "--units", "rad", "--robot", robot],
                         input=text, capture_output=True, text=True, check=True).stdout
    result = [[] for _ in rows]
    for line in out.splitlines()[1:]:
        f = line.split(",")
        row, x, y, z, qx, qy, qz, qw = int(f[0]) - 1, *map(float, f[2:9])
        R = [[1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qz * qw), 2 * (qx * qz + qy * qw)],
             [2 * (qx * qy + qz * qw), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qx * qw)],
             [2 * (qx * qz - qy * qw), 2 * (qy * qz + qx * qw), 1 - 2 * (qx * qx + qy * qy)]]
        result[row].append((R, (x, y, z)))
    return result


def in_frame(F, p):
    R, o = F
    d = [p[k] - o[k] for k in range(3)]
    return tuple(sum(R[k][i] * d[k] for k in range(3)) for i in range(3))


def to_base(F, c):
    R, o = F
    return tuple(o[i] + sum(R[i][k] * c[k] for k in range(3)) for i in range(3))


def limits(robot):
    lo_hi = []
    for line in open(robot):
        f = line.split("#")[0].strip().split(",")
        if len(f) == 6 and f[0] not in ("a", "frame"):
            lo_hi.append((math.radians(float(f[4])), math.radians(float(f[5]))))
    return lo_hi


def main():
    swarmik, robot, radius, flange, base_z = sys.argv[1], sys.argv[2], *map(float, sys.argv[3:6])
    samples = int(sys.argv[6]) if len(sys.argv) > 6 else 500
    lim = limits(robot)
    n = len(lim)
    zero = frames_of(swarmik, robot, [[0.0] * n])[0]
    spheres = []
    for i in range(n):
        end = in_frame(zero[i], zero[i + 1][1])
        length = math.sqrt(sum(v * v for v in end))
        count = max(1, int(math.ceil(length / radius))) + 1 if length > 0 else 1
        for s in range(count):
            t = s / (count - 1) if count > 1 else 0.0
            spheres.append((i, tuple(t * v for v in end), radius))
    # the base column: frame 0 down to base_z above the base frame's floor (z = 0 of frame 0's parent)
    depth = zero[0][1][2] - base_z
    steps = max(1, int(math.ceil(depth / radius)))
    for s in range(1, steps + 1):
        spheres.append((0, (0.0, 0.0, -depth * s / steps), radius))
    spheres.append((n, (0.0, 0.0, 0.0), flange))

    def touching(frames):
        c = [to_base(frames[f], p) for f, p, _ in spheres]
        pairs = set()
        for a in range(len(spheres)):
            for b in range(a + 1, len(spheres)):
                fa, fb = spheres[a][0], spheres[b][0]
                if abs(fa - fb) < 2:
                    continue
                if math.dist(c[a], c[b]) < spheres[a][2] + spheres[b][2]:
                    pairs.add((min(fa, fb), max(fa, fb)))
        return pairs

    ignore = touching(zero)
    rng = random.Random(1)
    rows = [[rng.uniform(lo, hi) for lo, hi in lim] for _ in range(samples)]
    always = None
    for frames in frames_of(swarmik, robot, rows):
        t = touching(frames)
        always = t if always is None else always & t
    ignore |= always or set()
    print("# %s: %d spheres (radius %g m along the links, %g m on the flange), written by"
          % (robot.split("/")[-1], len(spheres), radius, flange))
    print("# scripts/arm_spheres.py with base column to %g m; rows frame,x,y,z,r (frame as fk --frames"
          % base_z)
    print("# numbers them), then the frame pairs never checked (touching at zero or always)")
    print("frame,x,y,z,r")
    for f, c, r in spheres:
        print("%d,%s,%g" % (f, ",".join("%.6g" % (v if abs(v) > 1e-12 else 0.0) for v in c), r))
    for a, b in sorted(ignore):
        print("ignore,%d,%d" % (a, b))


main()
