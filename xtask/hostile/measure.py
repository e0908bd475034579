#!/usr/bin/env python3
"""Hostile scene files against the CLI: each class of issue 14, its exit
code, the error's first line, wall time and peak memory.

    cargo build -p xtask && python3 xtask/hostile/measure.py [target/debug/xtask]

Writes its corpus to a fresh temp folder and prints a Markdown table. The
tests (src/scene/gltf/hostile_tests.rs) assert the error kinds; this
measures what a user of `cargo xtask scene info` sees, and how fast.
"""
import base64, json, os, struct, subprocess, sys, tempfile, zlib

XTASK = sys.argv[1] if len(sys.argv) > 1 else "target/debug/xtask"


def quad_bin(x=0.0):
    corners = [x, 0, 0, x + 1, 0, 0, x, 1, 0, x + 1, 1, 0]
    return struct.pack("<12f", *corners) + struct.pack("<4H", 0, 1, 2, 0)


def doc(uri, length, extra=None, count=3):
    d = {
        "asset": {"version": "2.0"},
        "buffers": [{"byteLength": length, "uri": uri}],
        "bufferViews": [{"buffer": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 6}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5123, "count": count, "type": "SCALAR"},
        ],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "nodes": [{"mesh": 0}],
        "scenes": [{"nodes": [0]}],
    }
    for k, v in (extra or {}).items():
        d[k] = v
    return d


def data_uri(b):
    return "data:application/octet-stream;base64," + base64.b64encode(b).decode()


def png(width, height):
    def chunk(t, d):
        return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xFFFFFFFF)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(b"\0\xc8\x64\x32")) + chunk(b"IEND", b""))


def textured(uri, n=1):
    d = doc(data_uri(quad_bin()), 56)
    d["images"] = [{"uri": uri} for _ in range(n)]
    d["textures"] = [{"source": i} for i in range(n)]
    d["materials"] = [{"pbrMetallicRoughness": {"baseColorTexture": {"index": i}, "metallicFactor": 0}} for i in range(n)]
    d["meshes"][0]["primitives"][0]["material"] = 0
    return d


def glb(json_bytes, declared=None):
    json_bytes += b" " * (-len(json_bytes) % 4)
    body = struct.pack("<II", len(json_bytes), 0x4E4F534A) + json_bytes
    return b"glTF" + struct.pack("<II", 2, declared if declared is not None else 12 + len(body)) + body


def main():
    root = tempfile.mkdtemp(prefix="ddgi-hostile-")
    scene = os.path.join(root, "scene")
    os.makedirs(os.path.join(scene, "sub"))
    secret = os.path.join(root, "secret.bin")
    open(secret, "wb").write(quad_bin(1234.5))
    open(os.path.join(scene, "inside.bin"), "wb").write(quad_bin())
    os.symlink("../secret.bin", os.path.join(scene, "link.bin"))
    os.symlink("/dev/zero", os.path.join(scene, "zero.bin"))
    os.mkfifo(os.path.join(scene, "fifo.bin"))
    huge = os.path.join(scene, "huge.bin")
    with open(huge, "wb") as f:
        f.write(quad_bin())
        f.truncate(100 << 30)
    open(os.path.join(scene, "huge.png"), "wb").write(png(11000, 11000))
    many = struct.pack("<12f", 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0) + struct.pack("<262144I", *([0, 1, 2, 2, 1, 3] * 43690 + [0, 1, 2, 2]))
    shared = doc(data_uri(many), len(many))
    shared["bufferViews"][1] = {"buffer": 0, "byteOffset": 48, "byteLength": len(many) - 48}
    shared["accessors"][1] = {"bufferView": 1, "componentType": 5125, "count": 262144, "type": "SCALAR"}
    shared["meshes"][0]["primitives"] = [{"attributes": {"POSITION": 0}, "indices": 1}] * 1000
    good = data_uri(quad_bin())
    cases = [
        ("legit external .bin beside the .gltf", doc("inside.bin", 56)),
        ("`../` escape", doc("../secret.bin", 56)),
        ("percent-encoded `%2e%2e/`", doc("%2e%2e/secret.bin", 56)),
        ("absolute path", doc(secret, 56)),
        ("`file:` uri", doc("file://" + secret, 56)),
        ("symbolic link out of the folder", doc("link.bin", 56)),
        ("uri to /dev/zero (link)", doc("zero.bin", 56)),
        ("FIFO", doc("fifo.bin", 56)),
        ("directory", doc("sub", 56)),
        ("100 GB sparse file, byteLength 100 GB", doc("huge.bin", 100 << 30)),
        ("1000 primitives on one 1 MiB index accessor", shared),
        ("PNG header claiming 11000 x 11000", textured("huge.png")),
        ("16 images on one uri (11000^2 header)", textured("huge.png", 16)),
        ("asset.version 3.0", {**doc(good, 56), "asset": {"version": "3.0"}}),
        ("non-affine matrix", {**doc(good, 56), "nodes": [{"mesh": 0, "matrix": [1, 0, 0, 1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}]}),
        ("zero quaternion", {**doc(good, 56), "nodes": [{"mesh": 0, "rotation": [0, 0, 0, 0]}]}),
        ("misaligned accessor", None),
        ("outerConeAngle > pi/2", {**doc(good, 56), "extensionsUsed": ["KHR_lights_punctual"],
                                   "extensions": {"KHR_lights_punctual": {"lights": [{"type": "spot", "spot": {"outerConeAngle": 2.0}}]}},
                                   "nodes": [{"mesh": 0, "extensions": {"KHR_lights_punctual": {"light": 0}}}]}),
        ("baseColorFactor 1.5", {**doc(good, 56), "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [1.5, 1, 1, 1]}}]}),
        ("cycle with no root", {**doc(good, 56), "scenes": [], "nodes": [{"mesh": 0, "children": [1]}, {"children": [0]}]}),
    ]
    mis = doc(good, 56)
    mis["accessors"][0] = {"bufferView": 0, "byteOffset": 2, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]}
    cases[[c[0] for c in cases].index("misaligned accessor")] = ("misaligned accessor", mis)
    files = []
    for i, (name, d) in enumerate(cases):
        path = os.path.join(scene, f"case{i}.gltf")
        d = dict(d)
        d.pop("scene", None)
        if "scenes" in d and d["scenes"] == []:
            del d["scenes"]
        open(path, "w").write(json.dumps(d))
        files.append((name, path))
    body = json.dumps(doc(good, 56)).encode()
    for name, data in [("truncated GLB", glb(body)[:40]), ("GLB header length shorter than the file", glb(body, 24))]:
        path = os.path.join(scene, name.replace(" ", "_") + ".glb")
        open(path, "wb").write(data)
        files.append((name, path))
    print("| class | exit | first line of the answer | wall s | peak RSS MiB |")
    print("|---|---|---|---|---|")
    for name, path in files:
        r = subprocess.run(["/usr/bin/time", "-f", "TIME %e %M", XTASK, "scene", "info", path],
                           capture_output=True, text=True, timeout=60)
        lines = [l for l in (r.stdout + r.stderr).splitlines() if not l.startswith("TIME ")]
        first = next((l for l in lines if l.startswith("xtask:")), lines[0] if lines else "")
        first = first.replace(root, "<tmp>").replace("|", "\\|")[:150]
        t = [l for l in r.stderr.splitlines() if l.startswith("TIME ")][-1].split()
        print(f"| {name} | {r.returncode} | {first} | {t[1]} | {int(t[2]) / 1024:.0f} |")
    subprocess.run(["rm", "-rf", root])


if __name__ == "__main__":
    main()
