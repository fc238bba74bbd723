#!/usr/bin/env python3
"""Writes the glTF 2.0 test scene of cxform-bake's tests, in three forms: scene.gltf + scene.bin,
scene.glb, and quantized.gltf (+ quantized.bin). Made for these tests (no third-party data).

scene: root node "base" (TRS: scale 2, a quarter turn about y, translation (1, 2, 3)) with the
mesh "quad" (float positions, normals, unsigned-short normalized uvs, unsigned-short indices);
its child "arm" (a column-major matrix: scale (1, 1, 0.5) then translation (0, 4, 0)) with the
mesh "tri" (float positions and normals, no indices); and a line primitive (skipped).
quantized: one node with normalized signed-short positions, normalized-byte normals and
normalized-unsigned-byte uvs, unsigned-byte indices. Usage: make_scene.py OUTDIR"""
import json
import math
import struct
import sys

out = sys.argv[1] if len(sys.argv) > 1 else "."


def pad4(b):
    return b + b"\0" * (-len(b) % 4)


def scene():
    blob = b""
    views, accessors = [], []

    def add(data, fmt, count, ctype, atype, normalized=False, target=None):
        nonlocal blob
        blob = pad4(blob)
        view = {"buffer": 0, "byteOffset": len(blob), "byteLength": len(data)}
        if target:
            view["target"] = target
        blob += data
        views.append(view)
        acc = {"bufferView": len(views) - 1, "componentType": ctype, "count": count, "type": atype}
        if normalized:
            acc["normalized"] = True
        accessors.append(acc)
        return len(accessors) - 1

    quad_p = [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)]
    quad_n = [(0, 0, 1)] * 4
    quad_uv = [(0, 0), (65535, 0), (65535, 65535), (0, 32768)]
    p = add(b"".join(struct.pack("<3f", *v) for v in quad_p), "", 4, 5126, "VEC3", target=34962)
    accessors[p]["min"], accessors[p]["max"] = [-1, -1, 0], [1, 1, 0]
    n = add(b"".join(struct.pack("<3f", *v) for v in quad_n), "", 4, 5126, "VEC3", target=34962)
    t = add(b"".join(struct.pack("<2H", *v) for v in quad_uv), "", 4, 5123, "VEC2", normalized=True, target=34962)
    i = add(struct.pack("<6H", 0, 1, 2, 0, 2, 3), "", 6, 5123, "SCALAR", target=34963)
    tri_p = [(0, 0, 0), (0.5, 0, 0), (0, 0.25, 0.1)]
    s = 1 / math.sqrt(1 + 0.16)
    tri_n = [(0, -0.4 * s, s)] * 3
    tp = add(b"".join(struct.pack("<3f", *v) for v in tri_p), "", 3, 5126, "VEC3")
    accessors[tp]["min"], accessors[tp]["max"] = [0, 0, 0], [0.5, 0.25, 0.1]
    tn = add(b"".join(struct.pack("<3f", *v) for v in tri_n), "", 3, 5126, "VEC3")
    h = math.sqrt(0.5)
    doc = {
        "asset": {"version": "2.0", "generator": "cxform-bake tests/inputs/gltf/make_scene.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [
            {"name": "base", "mesh": 0, "children": [1], "scale": [2, 2, 2], "rotation": [0, h, 0, h],
             "translation": [1, 2, 3]},
            {"name": "arm", "mesh": 1, "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0.5, 0, 0, 4, 0, 1]},
        ],
        "meshes": [
            {"name": "quad", "primitives": [{"attributes": {"POSITION": p, "NORMAL": n, "TEXCOORD_0": t}, "indices": i}]},
            {"name": "tri", "primitives": [{"attributes": {"POSITION": tp, "NORMAL": tn}},
                                           {"attributes": {"POSITION": tp}, "mode": 1}]},
        ],
        "accessors": accessors,
        "bufferViews": views,
    }
    return doc, pad4(blob)


def quantized():
    blob = b""
    views, accessors = [], []

    def add(data, count, ctype, atype, normalized):
        nonlocal blob
        blob = pad4(blob)
        views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data)})
        blob += data
        acc = {"bufferView": len(views) - 1, "componentType": ctype, "count": count, "type": atype}
        if normalized:
            acc["normalized"] = True
        accessors.append(acc)
        return len(accessors) - 1

    pos = [(-32767, 0, 0), (32767, 0, 0), (0, 16384, -32768)]
    p = add(b"".join(struct.pack("<3h", *v) + b"\0\0" for v in pos), 3, 5122, "VEC3", True)
    views[-1]["byteStride"] = 8  # 3 shorts + 2 bytes of padding per element
    accessors[p]["min"], accessors[p]["max"] = [-1, 0, -1], [1, 0.5, 0]
    nor = add(b"".join(struct.pack("<3b", 0, 0, 127) + b"\0" for _ in pos), 3, 5120, "VEC3", True)
    views[-1]["byteStride"] = 4
    uv = add(struct.pack("<6B", 0, 0, 255, 0, 128, 255), 3, 5121, "VEC2", True)
    idx = add(struct.pack("<3B", 0, 1, 2), 3, 5121, "SCALAR", False)
    doc = {
        "asset": {"version": "2.0", "generator": "cxform-bake tests/inputs/gltf/make_scene.py"},
        "extensionsUsed": ["KHR_mesh_quantization"],
        "extensionsRequired": ["KHR_mesh_quantization"],
        "nodes": [{"name": "q", "mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": p, "NORMAL": nor, "TEXCOORD_0": uv}, "indices": idx}]}],
        "accessors": accessors,
        "bufferViews": views,
    }
    return doc, pad4(blob)


for name, (doc, blob) in (("scene", scene()), ("quantized", quantized())):
    gltf = dict(doc, buffers=[{"byteLength": len(blob), "uri": name + ".bin"}])
    with open(f"{out}/{name}.gltf", "w") as f:
        json.dump(gltf, f, indent=1)
        f.write("\n")
    with open(f"{out}/{name}.bin", "wb") as f:
        f.write(blob)
    if name == "scene":
        js = json.dumps(dict(doc, buffers=[{"byteLength": len(blob)}])).encode()
        js += b" " * (-len(js) % 4)
        body = struct.pack("<II", len(js), 0x4E4F534A) + js + struct.pack("<II", len(blob), 0x004E4942) + blob
        with open(f"{out}/scene.glb", "wb") as f:
            f.write(struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body)
