#!/usr/bin/env python3
"""Adds a "cheeks puffed" morph target and a "puff" animation to the Lee Perry-Smith head.

No head among dermis's assets has a morph target, so this writes one: a copy of the GLB
whose mesh gets one POSITION target that pushes each cheek out along its normal by up to
`--amount` scene units (a Gaussian bump of radius `--radius` around each cheek's centre),
default weight 0, and an animation "puff" whose weight goes 0 -> 1 -> 0 over 2 s (LINEAR).
The cheek centres are found from the mesh (for each side, the most forward vertex facing
forward (normal z > 0.5) with |x| in [0.7, 1.1] and y in [0.6, 1.2], in the head's units;
the bust is 8.6 units wide at the shoulders, the face about 2.5).

usage: tools/add-cheek-morph.py IN.glb OUT.glb [--amount 0.3] [--radius 0.45]
The output is derived from the asset (Lee Perry-Smith's licence, CC BY 3.0, applies):
keep it out of the repository, e.g. under build/assets/ with DERMIS_ASSET_PATH naming it.
"""
import argparse
import json
import math
import os
import struct


def read_glb(path):
    data = open(path, "rb").read()
    assert data[:4] == b"glTF", "not a GLB"
    jlen = struct.unpack("<I", data[12:16])[0]
    doc = json.loads(data[20:20 + jlen])
    off = 20 + jlen
    blen = struct.unpack("<I", data[off:off + 4])[0]
    return doc, bytearray(data[off + 8:off + 8 + blen])


def write_glb(path, doc, binary):
    while len(binary) % 4:
        binary.append(0)
    doc["buffers"][0]["byteLength"] = len(binary)
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * ((4 - len(text) % 4) % 4)
    total = 12 + 8 + len(text) + 8 + len(binary)
    with open(path, "wb") as f:
        f.write(struct.pack("<III", 0x46546C67, 2, total))
        f.write(struct.pack("<II", len(text), 0x4E4F534A) + text)
        f.write(struct.pack("<II", len(binary), 0x004E4942) + bytes(binary))


def read_vec3(doc, binary, index):
    acc = doc["accessors"][index]
    view = doc["bufferViews"][acc["bufferView"]]
    assert acc["componentType"] == 5126 and acc["type"] == "VEC3"
    stride = view.get("byteStride", 12)
    base = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
    return [struct.unpack_from("<3f", binary, base + i * stride) for i in range(acc["count"])]


def append_accessor(doc, binary, values, type_, count):
    while len(binary) % 4:
        binary.append(0)
    offset = len(binary)
    binary += struct.pack("<%df" % len(values), *values)
    doc["bufferViews"].append({"buffer": 0, "byteOffset": offset, "byteLength": 4 * len(values)})
    n = {"SCALAR": 1, "VEC3": 3}[type_]
    acc = {"bufferView": len(doc["bufferViews"]) - 1, "componentType": 5126, "count": count,
           "type": type_,
           "min": [min(values[i::n]) for i in range(n)],
           "max": [max(values[i::n]) for i in range(n)]}
    doc["accessors"].append(acc)
    return len(doc["accessors"]) - 1


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("input")
    ap.add_argument("output")
    ap.add_argument("--amount", type=float, default=0.3)
    ap.add_argument("--radius", type=float, default=0.45)
    a = ap.parse_args()
    doc, binary = read_glb(a.input)
    mesh_index = next(i for i, n in enumerate(doc["nodes"]) if "mesh" in n)
    prim = doc["meshes"][doc["nodes"][mesh_index]["mesh"]]["primitives"][0]
    pos = read_vec3(doc, binary, prim["attributes"]["POSITION"])
    nrm = read_vec3(doc, binary, prim["attributes"]["NORMAL"])
    centres = []
    for side in (-1, 1):
        cands = [p for p, n in zip(pos, nrm)
                 if 0.7 <= side * p[0] <= 1.1 and 0.6 <= p[1] <= 1.2 and n[2] > 0.5]
        centres.append(max(cands, key=lambda p: p[2]))
    deltas = []
    for p, n in zip(pos, nrm):
        w = sum(math.exp(-sum((p[i] - c[i]) ** 2 for i in range(3)) / (2 * a.radius ** 2))
                for c in centres)
        deltas += [a.amount * w * n[i] for i in range(3)]
    target = append_accessor(doc, binary, deltas, "VEC3", len(pos))
    prim["targets"] = [{"POSITION": target}]
    mesh = doc["meshes"][doc["nodes"][mesh_index]["mesh"]]
    mesh["weights"] = [0.0]
    mesh.setdefault("extras", {})["targetNames"] = ["cheeks-puffed"]
    times = append_accessor(doc, binary, [0.0, 1.0, 2.0], "SCALAR", 3)
    weights = append_accessor(doc, binary, [0.0, 1.0, 0.0], "SCALAR", 3)
    doc["animations"] = [{"name": "puff",
                          "samplers": [{"input": times, "output": weights,
                                        "interpolation": "LINEAR"}],
                          "channels": [{"sampler": 0,
                                        "target": {"node": mesh_index, "path": "weights"}}]}]
    folder = os.path.dirname(os.path.abspath(a.output))
    os.makedirs(folder, exist_ok=True)  # the README writes into build/assets/, new on a fresh build
    write_glb(a.output, doc, binary)
    print("%s: cheek centres %s, %s; wrote %s" % (a.input, centres[0], centres[1], a.output))


if __name__ == "__main__":
    main()
