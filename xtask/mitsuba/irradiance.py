"""Irradiance at points by Mitsuba 3, an independent renderer, for checking
`cargo xtask eval --truth` (see README.md next to this file).

usage: python3 irradiance.py scene.json points.json SPP > mitsuba.json

scene.json comes from `cargo xtask scene export`; points.json is a list of
{"p": [x, y, z], "n": [x, y, z]} (eval's output works). Each point gets a
tiny disk facing n with an irradiancemeter on it; the path integrator runs
to unlimited depth with Russian roulette, as ours does. Surfaces are
two-sided diffuse (as our ground truth); area emitters emit from the front.
"""
import json
import os
import struct
import sys
import tempfile

import mitsuba as mi

LLVM = "/usr/lib/x86_64-linux-gnu/libLLVM-15.so.1"
if "DRJIT_LIBLLVM_PATH" not in os.environ and os.path.exists(LLVM):
    os.environ["DRJIT_LIBLLVM_PATH"] = LLVM
try:
    mi.set_variant("llvm_ad_rgb")
except Exception:  # no LLVM: the slower scalar variant gives the same answer
    mi.set_variant("scalar_rgb")

DISK = 1e-4  # metres: radius of each measuring disk and its lift off the surface


def write_ply(path, triangles):
    count = len(triangles) // 9
    with open(path, "wb") as f:
        f.write(
            (
                "ply\nformat binary_little_endian 1.0\n"
                f"element vertex {3 * count}\nproperty float x\nproperty float y\nproperty float z\n"
                f"element face {count}\nproperty list uchar int vertex_indices\nend_header\n"
            ).encode()
        )
        f.write(struct.pack(f"<{len(triangles)}f", *triangles))
        for t in range(count):
            f.write(struct.pack("<B3i", 3, 3 * t, 3 * t + 1, 3 * t + 2))


def rgb(v):
    return {"type": "rgb", "value": [float(c) for c in v]}


def scene_dict(scene, points, spp, workdir):
    d = {"type": "scene", "integrator": {"type": "path", "max_depth": -1, "rr_depth": 5}}
    for i, m in enumerate(scene["materials"]):
        if not m["triangles"]:
            continue
        path = os.path.join(workdir, f"m{i}.ply")
        write_ply(path, m["triangles"])
        shape = {
            "type": "ply",
            "filename": path,
            "face_normals": True,
            "bsdf": {"type": "twosided", "bsdf": {"type": "diffuse", "reflectance": rgb(m["albedo"])}},
        }
        if any(c > 0 for c in m["emission"]):
            shape["emitter"] = {"type": "area", "radiance": rgb(m["emission"])}
        d[f"material_{i:05}"] = shape
    sky = scene["sky"]
    if "uniform" not in sky:
        sys.exit("only a uniform sky is supported here")
    if any(c > 0 for c in sky["uniform"]):
        d["sky"] = {"type": "constant", "radiance": rgb(sky["uniform"])}
    for i, light in enumerate(scene["lights"]):
        if light["type"] == "sun":
            d[f"light_{i}"] = {"type": "directional", "direction": light["direction"], "irradiance": rgb(light["irradiance"])}
        elif light["type"] == "point" and light["range"] is None:
            d[f"light_{i}"] = {"type": "point", "position": light["position"], "intensity": rgb(light["intensity"])}
        else:
            sys.exit(f"light {i}: only suns and unbounded point lights map onto Mitsuba exactly")
    T = mi.ScalarTransform4f
    for i, pt in enumerate(points):
        p, n = pt["p"], pt["n"]
        origin = [p[k] + DISK * n[k] for k in range(3)]
        target = [origin[k] + n[k] for k in range(3)]
        up = [0, 1, 0] if abs(n[1]) < 0.9 else [1, 0, 0]
        d[f"point_{i:06}"] = {
            "type": "disk",
            "to_world": T.look_at(origin=origin, target=target, up=up) @ T.scale([DISK, DISK, 1]),
            "sensor": {
                "type": "irradiancemeter",
                "film": {"type": "hdrfilm", "width": 1, "height": 1, "pixel_format": "rgb", "rfilter": {"type": "box"}},
                "sampler": {"type": "independent", "sample_count": spp},
            },
        }
    return d


def main():
    scene = json.load(open(sys.argv[1]))
    points = json.load(open(sys.argv[2]))
    spp = int(sys.argv[3])
    with tempfile.TemporaryDirectory() as workdir:
        loaded = mi.load_dict(scene_dict(scene, points, spp, workdir))
        out = []
        for i, pt in enumerate(points):
            image = mi.render(loaded, sensor=i, spp=spp, seed=i)
            e = [float(c) for c in mi.TensorXf(image).numpy().reshape(-1)[:3]]
            out.append({"p": pt["p"], "n": pt["n"], "E": e})
    print(json.dumps(out))


main()
