#!/usr/bin/env python3
"""Writes cornell_box.gltf and cornell_box.bin beside this script from the
measured Cornell box data (shared/data/cornell_box.md): millimetre
vertices under a root node that scales them to metres, the RGB materials
in common use, and the light as an emissive quad (emissiveFactor x
KHR_materials_emissive_strength = radiance 17, 12, 4 W/(m^2 sr)), 0.5 mm
below the ceiling and facing down. Each block's sides drop from its top
corners to the floor; the front is open.

    python3 xtask/assets/cornell_box/make.py
"""
import json, os, struct

HERE = os.path.dirname(os.path.abspath(__file__))

WHITE, RED, GREEN, LIGHT = 0, 1, 2, 3
# (name, material, quads): each quad counter-clockwise from inside the box.
SURFACES = [
    ("floor", WHITE, [[(552.8, 0, 0), (0, 0, 0), (0, 0, 559.2), (549.6, 0, 559.2)]]),
    ("ceiling", WHITE, [[(556, 548.8, 0), (556, 548.8, 559.2), (0, 548.8, 559.2), (0, 548.8, 0)]]),
    ("back_wall", WHITE, [[(549.6, 0, 559.2), (0, 0, 559.2), (0, 548.8, 559.2), (556, 548.8, 559.2)]]),
    ("right_wall", GREEN, [[(0, 0, 559.2), (0, 0, 0), (0, 548.8, 0), (0, 548.8, 559.2)]]),
    ("left_wall", RED, [[(552.8, 0, 0), (549.6, 0, 559.2), (556, 548.8, 559.2), (556, 548.8, 0)]]),
    ("light", LIGHT, [[(343, 548.3, 227), (343, 548.3, 332), (213, 548.3, 332), (213, 548.3, 227)]]),
]


def block(name, top):
    quads = [top]
    for i in range(4):
        a, b = top[i], top[(i + 1) % 4]
        quads.append([a, (a[0], 0, a[2]), (b[0], 0, b[2]), b])
    return (name, WHITE, quads)


SURFACES.append(block("short_block", [(130, 165, 65), (82, 165, 225), (240, 165, 272), (290, 165, 114)]))
SURFACES.append(block("tall_block", [(423, 330, 247), (265, 330, 296), (314, 330, 456), (472, 330, 406)]))

MATERIALS = [
    {"name": "white", "pbrMetallicRoughness": {"baseColorFactor": [0.725, 0.71, 0.68, 1], "metallicFactor": 0}},
    {"name": "red", "pbrMetallicRoughness": {"baseColorFactor": [0.63, 0.065, 0.05, 1], "metallicFactor": 0}},
    {"name": "green", "pbrMetallicRoughness": {"baseColorFactor": [0.14, 0.45, 0.091, 1], "metallicFactor": 0}},
    {"name": "light", "pbrMetallicRoughness": {"baseColorFactor": [0, 0, 0, 1], "metallicFactor": 0},
     "emissiveFactor": [1, 12 / 17, 4 / 17],
     "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 17}}},
]


def main():
    blob, views, accessors, meshes = b"", [], [], []
    for name, material, quads in SURFACES:
        positions = [p for q in quads for p in q]
        indices = [k for i in range(len(quads)) for k in (4 * i, 4 * i + 1, 4 * i + 2, 4 * i, 4 * i + 2, 4 * i + 3)]
        pos = b"".join(struct.pack("<3f", *p) for p in positions)
        idx = struct.pack(f"<{len(indices)}H", *indices)
        idx += b"\0" * (-len(idx) % 4)
        lo = [min(p[k] for p in positions) for k in range(3)]
        hi = [max(p[k] for p in positions) for k in range(3)]
        views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(pos)})
        accessors.append({"bufferView": len(views) - 1, "componentType": 5126, "count": len(positions),
                          "type": "VEC3", "min": lo, "max": hi})
        blob += pos
        views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": 2 * len(indices)})
        accessors.append({"bufferView": len(views) - 1, "componentType": 5123, "count": len(indices), "type": "SCALAR"})
        blob += idx
        meshes.append({"name": name, "primitives": [{"attributes": {"POSITION": len(accessors) - 2},
                                                     "indices": len(accessors) - 1, "material": material}]})
    doc = {
        "asset": {"version": "2.0", "generator": "ddgi xtask/assets/cornell_box/make.py"},
        "extensionsUsed": ["KHR_materials_emissive_strength"],
        "buffers": [{"byteLength": len(blob), "uri": "cornell_box.bin"}],
        "bufferViews": views,
        "accessors": accessors,
        "materials": MATERIALS,
        "meshes": meshes,
        "nodes": [{"name": "millimetres", "scale": [0.001, 0.001, 0.001],
                   "children": list(range(1, len(meshes) + 1))}]
                 + [{"name": m["name"], "mesh": i} for i, m in enumerate(meshes)],
        "scenes": [{"nodes": [0]}],
        "scene": 0,
    }
    open(os.path.join(HERE, "cornell_box.bin"), "wb").write(blob)
    with open(os.path.join(HERE, "cornell_box.gltf"), "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
