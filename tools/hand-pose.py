#!/usr/bin/env python3
"""Writes the objects[].pose edits that curl the fingers of the WebXR generic hand.

The generic-hand GLB (assets: generic-hand/right.glb, MIT) has a flat joint hierarchy: all
25 joints are children of one "Armature" node, because WebXR drives each joint with its own
world pose. A pose edit on one joint (dermis: objects[].pose, a local rotation multiplied on
the right and a translation added) therefore moves only that joint's segment. To curl a
finger, this script does the forward kinematics the hierarchy would have done: joint k of a
finger rotates by `angle_k` about its own local X axis (WebXR: -Z along the bone, +Y out of
the back of the hand, so X is the flexion axis), and every later joint of the finger is
carried along by the accumulated rotation. It prints the pose array (JSON) for those edits.

usage: tools/hand-pose.py [generic-hand/right.glb] > pose.json
"""
import json
import math
import struct
import sys

FINGERS = {
    # joint name prefix: flexion (degrees) of metacarpal, proximal, intermediate, distal
    "index-finger": [0, 55, 70, 45],
    "middle-finger": [0, 60, 75, 45],
    "ring-finger": [0, 65, 75, 45],
    "pinky-finger": [0, 70, 75, 45],
}
THUMB = [("thumb-metacarpal", 10), ("thumb-phalanx-proximal", 25), ("thumb-phalanx-distal", 30)]


def qmul(a, b):
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz)


def qinv(q):
    return (-q[0], -q[1], -q[2], q[3])


def qrot(q, v):
    p = qmul(qmul(q, (v[0], v[1], v[2], 0.0)), qinv(q))
    return p[:3]


def axis_angle(axis, deg):
    h = math.radians(deg) / 2
    return (axis[0] * math.sin(h), axis[1] * math.sin(h), axis[2] * math.sin(h), math.cos(h))


def euler_xyz_deg(q):
    """Angles (x, y, z) with R = Rz(z) Ry(y) Rx(x), as objects[].pose[].rotate_deg applies them."""
    x, y, z, w = q
    m20 = 2 * (x * z - w * y)
    m21 = 2 * (y * z + w * x)
    m22 = 1 - 2 * (x * x + y * y)
    m10 = 2 * (x * y + w * z)
    m00 = 1 - 2 * (y * y + z * z)
    ry = math.asin(max(-1.0, min(1.0, -m20)))
    return [round(math.degrees(a), 3) for a in (math.atan2(m21, m22), ry, math.atan2(m10, m00))]


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else "generic-hand/right.glb"
    data = open(path, "rb").read()
    length = struct.unpack("<I", data[12:16])[0]
    doc = json.loads(data[20:20 + length])
    nodes = {n.get("name"): n for n in doc["nodes"]}
    chains = []
    for prefix, angles in FINGERS.items():
        names = [prefix + s for s in ("-metacarpal", "-phalanx-proximal", "-phalanx-intermediate",
                                      "-phalanx-distal", "-tip")]
        chains.append(list(zip(names, angles + [0])))
    chains.append(THUMB + [("thumb-tip", 0)])
    pose = []
    for chain in chains:
        delta = (0.0, 0.0, 0.0, 1.0)  # accumulated world rotation of the previous joint
        prev_rest = prev_new = None
        for name, angle in chain:
            n = nodes[name]
            q = tuple(n.get("rotation", [0, 0, 0, 1]))
            t = n.get("translation", [0, 0, 0])
            if prev_rest is None:
                t_new = list(t)
            else:
                d = qrot(delta, [t[i] - prev_rest[i] for i in range(3)])
                t_new = [prev_new[i] + d[i] for i in range(3)]
            flex = axis_angle((1.0, 0.0, 0.0), angle)
            q_new = qmul(qmul(delta, q), flex)
            edit = qmul(qinv(q), q_new)
            entry = {"joint": name}
            rot = euler_xyz_deg(edit)
            if any(abs(a) > 1e-3 for a in rot):
                entry["rotate_deg"] = rot
            tr = [round(t_new[i] - t[i], 6) for i in range(3)]
            if any(abs(a) > 1e-7 for a in tr):
                entry["translate"] = tr
            if len(entry) > 1:
                pose.append(entry)
            delta = qmul(q_new, qinv(q))
            prev_rest, prev_new = t, t_new
    json.dump(pose, sys.stdout, indent=None)
    print()


if __name__ == "__main__":
    main()
