#!/usr/bin/env python3
"""Copy a .glb without its KHR_lights_punctual lights (the nodes stay, empty), so a scene
file can bring its own lights: `parallax scene export-default` writes the default scene's
sun into the glTF, and replays/scenes/*.json replace it with a shadow-casting one.
Usage: strip_gltf_lights.py IN.glb OUT.glb"""
import json
import struct
import sys


def main():
    data = open(sys.argv[1], "rb").read()
    magic, version, _ = struct.unpack_from("<4sII", data, 0)
    assert magic == b"glTF" and version == 2, "not a glTF 2.0 binary"
    json_length, json_type = struct.unpack_from("<II", data, 12)
    assert json_type == 0x4E4F534A, "first chunk is not JSON"
    gltf = json.loads(data[20:20 + json_length])
    rest = data[20 + json_length:]
    gltf.get("extensions", {}).pop("KHR_lights_punctual", None)
    if not gltf.get("extensions"):
        gltf.pop("extensions", None)
    for key in ("extensionsUsed", "extensionsRequired"):
        if key in gltf:
            gltf[key] = [e for e in gltf[key] if e != "KHR_lights_punctual"]
            if not gltf[key]:
                del gltf[key]
    for node in gltf.get("nodes", []):
        node.get("extensions", {}).pop("KHR_lights_punctual", None)
        if "extensions" in node and not node["extensions"]:
            del node["extensions"]
    text = json.dumps(gltf, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)  # chunks are 4-byte aligned; JSON pads with spaces
    body = struct.pack("<II", len(text), 0x4E4F534A) + text + rest
    open(sys.argv[2], "wb").write(struct.pack("<4sII", b"glTF", 2, 12 + len(body)) + body)


if __name__ == "__main__":
    main()
