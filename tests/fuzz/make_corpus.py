#!/usr/bin/env python3
"""Regenerates the fuzz seed corpora (corpus/<target>/) and the JSON dictionary (dict/json.dict)
from the protocol's test vectors, the scene files and small hand-made inputs. Run from anywhere;
the output is committed, so run.sh and ctest never need this script."""
import base64
import json
import math
import pathlib
import re
import shutil

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent
CORPUS = HERE / "corpus"


def slug(text, limit=48):
    return re.sub(r"[^a-z0-9]+", "-", text.lower()).strip("-")[:limit] or "seed"


def write(target, name, data):
    folder = CORPUS / target
    folder.mkdir(parents=True, exist_ok=True)
    (folder / name).write_bytes(data if isinstance(data, bytes) else data.encode("utf-8"))


def vectors(file):
    return json.loads((ROOT / "protocol" / "vectors" / file).read_text())


def protocol_seeds():
    for target, file in (("FuzzClientMessage", "client.json"), ("FuzzServerMessage", "server.json")):
        for i, v in enumerate(vectors(file)):
            write(target, f"{i:02d}-{slug(v['name'])}.json", v["encoded"])
    for i, v in enumerate(vectors("pose.json")):
        write("FuzzPoseSnapshot", f"{i:02d}-{slug(v['name'])}.bin", base64.b64decode(v["encoded"]))
    for i, v in enumerate(vectors("continuations.json")):
        write("FuzzContinuations", f"{i:02d}-{slug(v['name'])}.bin", base64.b64decode(v["encoded"]))
    for i, v in enumerate(vectors("rockets.json")):
        write("FuzzRockets", f"{i:02d}-{slug(v['name'])}.bin", base64.b64decode(v["encoded"]))
    # Every frame of the predicted pose sequences: key frames decode after the target's own
    # chain, the others try its refusals.
    n = 0
    for sequence in vectors("pose-stream.json"):
        for j, frame in enumerate(sequence["frames"]):
            write("FuzzPoseStream", f"{n:02d}-{slug(sequence['name'])}-{j}.bin",
                  base64.b64decode(frame["encoded"]))
            n += 1


def scene_seeds():
    for path in sorted((ROOT / "scenarios" / "scenes").glob("*.json")):
        if path.name.endswith(".schema.json"):
            continue
        write("FuzzScene", path.name, path.read_text())


def pose(x, y, z, yaw=0.0):
    # Root position, then 16 unit quaternions (w, x, y, z): the pelvis turned by yaw, the
    # other parts at rest.
    half = yaw / 2
    quats = [[round(math.cos(half), 6), 0.0, round(math.sin(half), 6), 0.0]]
    quats += [[1.0, 0.0, 0.0, 0.0] for _ in range(15)]
    return [x, y, z] + [c for q in quats for c in q]


def library(clips, fps=30, blend=2):
    return json.dumps({"format": "feint-motion-library", "version": 1, "fps": fps,
                       "blend_frames": blend, "skeleton": "standard", "clips": clips},
                      separators=(",", ":"))


def motion_seeds():
    walk = [pose(0, 0.95, 0.1 * k) for k in range(4)]
    turn = [pose(0, 0.93, 0.05 * k, 0.2 * k) for k in range(4)]
    write("FuzzMotionLibrary", "two-clips.json", library([
        {"id": 1, "name": "walk", "frames": 4, "next": [1, 2], "preference": 1.0, "poses": walk},
        {"id": 2, "name": "turn", "frames": 4, "next": [1], "preference": 0.5, "poses": turn},
    ]))
    write("FuzzMotionLibrary", "inverse-clip.json", library([
        {"id": 1, "name": "turn left", "frames": 4, "next": [1, 2], "preference": 1.0,
         "poses": turn},
        {"id": 2, "name": "turn right", "frames": 4, "next": [1, 2], "preference": 1.0,
         "inverse_of": 1},
    ], fps=60, blend=1))
    write("FuzzMotionLibrary", "one-clip-loop.json", library([
        {"id": 1, "name": "stand", "frames": 2, "next": [1], "preference": 0.0,
         "source": "hand-made", "poses": [pose(0, 0.95, 0), pose(0, 0.95, 0)]},
    ], blend=1))


def bvh_joint(lines, name, offset, children, depth, root=False):
    pad = "\t" * depth
    lines.append(f"{pad}{'ROOT' if root else 'JOINT'} {name}")
    lines.append(pad + "{")
    lines.append(f"{pad}\tOFFSET {offset[0]} {offset[1]} {offset[2]}")
    if root:
        lines.append(f"{pad}\tCHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation")
    else:
        lines.append(f"{pad}\tCHANNELS 3 Zrotation Yrotation Xrotation")
    if children:
        for child in children:
            bvh_joint(lines, *child, depth + 1)
    else:
        lines.append(f"{pad}\tEnd Site")
        lines.append(pad + "\t{")
        lines.append(f"{pad}\t\tOFFSET 0 {-1 if offset[1] <= 0 else 1} 0")
        lines.append(pad + "\t}")
    lines.append(pad + "}")


def chain(names, step):
    node = None
    for name in reversed(names):
        node = (name, step, [node] if node else [])
    return node


def bvh_seeds():
    # A two-joint file with mixed line ends (the parser's own example shape).
    write("FuzzBvh", "small-crlf.bvh",
          "HIERARCHY\r\nROOT Hips\r\n{\r\n\tOFFSET 0 0 0\r\n"
          "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\r\n"
          "\tJOINT Chest\r\n\t{\r\n\t\tOFFSET 0.0 2.5 -0.25\r\n"
          "\t\tCHANNELS 3 Zrotation Xrotation Yrotation\r\n"
          "\t\tEnd Site\r\n\t\t{\r\n\t\t\tOFFSET 0 1 0\r\n\t\t}\r\n\t}\r\n}\r\n"
          "MOTION\r\nFrames: 2\nFrame Time: .0333333\n"
          "1 2 3 10 20 30 -1 -2 -3\n4 5 6 .5 -.5 +7 0 0 0\n")
    # A hand-made figure with the joints the CMU name map uses, so the importer runs too.
    spine = ("lowerback", (0, 2, 0), [("Chest", (0, 2, 0), [("Chest2", (0, 2, 0), [
        chain(["Neck", "Head"], (0, 1.5, 0)),
        ("LeftShoulder", (1.5, 1, 0), [chain(["LeftElbow", "LeftWrist", "lhand", "LFingers"],
                                             (0, -3, 0))]),
        ("RightShoulder", (-1.5, 1, 0), [chain(["RightElbow", "RightWrist", "rhand", "RFingers"],
                                               (0, -3, 0))]),
    ])])])
    legs = [("LeftHip", (1.7, -1, 0), [chain(["LeftKnee", "LeftAnkle"], (0, -7, 0))]),
            ("RightHip", (-1.7, -1, 0), [chain(["RightKnee", "RightAnkle"], (0, -7, 0))])]
    lines = ["HIERARCHY"]
    bvh_joint(lines, "Hips", (0, 0, 0), [spine] + legs, 0, root=True)
    channels = sum(6 if l.strip().startswith("CHANNELS 6") else 3
                   for l in lines if l.strip().startswith("CHANNELS"))
    frames = 4
    lines += ["MOTION", f"Frames: {frames}", "Frame Time: 0.0083333"]
    for k in range(frames):
        values = [0, 17, 0.2 * k, 0, 0, 0] + [round(2.0 * k, 3)] * (channels - 6)
        lines.append(" ".join(str(v) for v in values))
    write("FuzzBvh", "cmu-shaped.bvh", "\n".join(lines) + "\n")


def room_seeds():
    # FuzzRoom scripts: "<session><json>" a client message, "t<n>" n + 1 ticks, "x<s>" a leave,
    # "r<s>" a resync (FuzzRoom.cpp). Operators' tokens are not checked by the room.
    def hello(role, v=1, **extra):
        return json.dumps({"type": "hello", "v": v, "role": role, "room": "fuzz", **extra})

    op = {"token": "t", "room": "fuzz"}
    cam = json.dumps({"type": "cam", "seq": 1, "p": [0, 1200, -12000], "yaw": 0, "pitch": 0})
    def fire(seq):
        return json.dumps({"type": "fire", "seq": seq, "p": [0, 1200, -12000], "yaw": 0,
                           "pitch": 0})
    scripts = {
        "00-players-of-every-role.txt": [
            "1" + hello("spectator"), "2" + hello("shooter"), "3" + hello("pilot", a=1),
            "t2", "2" + cam, "2" + fire(2), "3" + json.dumps(
                {"type": "cmd", "seq": 1, "c": "forward", "vy": 0}), "t9", "2" + fire(3),
            "3" + json.dumps({"type": "cmd", "seq": 2, "c": "left", "vy": 15708}), "t9"],
        "01-operator-fills-spawns-and-resets.txt": [
            "4" + hello("operator", token="t"), "1" + hello("spectator"),
            "1" + json.dumps({"type": "sub_tree", "a": 0, "hz": 10, "max": 64}),
            "1" + json.dumps({"type": "sub_pose", "hz": 30}),
            "4" + json.dumps({"type": "op_fill", **op, "n": 12}), "t5",
            "4" + json.dumps({"type": "op_spawn", **op, "p": [3000, 2000], "y": 0}), "t3",
            "4" + json.dumps({"type": "op_reset", **op}), "t5"],
        "02-reset-under-fire.txt": [
            "1" + hello("spectator"), "2" + hello("shooter"), "4" + hello("operator", token="t"),
            "4" + json.dumps({"type": "op_fill", **op, "n": 20}), "2" + cam, "t3", "2" + fire(2),
            "t9", "2" + fire(3), "t4", "4" + json.dumps({"type": "op_reset", **op}), "2" + fire(4),
            "t9"],
        "03-leave-resync-and-refusals.txt": [
            "3" + hello("pilot"), "1" + hello("spectator"), "1" + fire(1), "3" + cam,
            "1" + json.dumps({"type": "op_reset", **op}), "r1", "t1", "x3", "3" + hello("pilot"),
            "t1", "r1", "t0"],
        "04-every-version-under-fire.txt": [
            "1" + hello("spectator", v=3), "2" + hello("shooter", v=[1, 2, 3]),
            "3" + hello("pilot", v=2, a=0), "4" + hello("operator", v=3, token="t"),
            "4" + json.dumps({"type": "op_fill", **op, "n": 16}), "2" + cam, "t9", "2" + fire(2),
            "3" + json.dumps({"type": "cmd", "seq": 1, "c": "forward", "vy": 0}), "t9", "r1",
            "t9", "x3", "4" + json.dumps({"type": "op_spawn", **op, "p": [3000, 2000], "y": 0}),
            "t9"],
        "05-rocket-frames-of-version-5.txt": [
            "1" + hello("spectator", v=5), "2" + hello("shooter", v=[1, 2, 3, 4, 5]),
            "4" + hello("operator", v=5, token="t"),
            "4" + json.dumps({"type": "op_fill", **op, "n": 16}), "2" + cam, "t9", "2" + fire(2),
            "t30", "2" + fire(3), "t30", "r1", "t30", "x2", "t30"],
        "06-interest-of-version-6.txt": [
            "1" + hello("pilot", v=6, a=0), "2" + hello("shooter", v=6),
            "4" + hello("operator", v=6, token="t"),
            "4" + json.dumps({"type": "op_fill", **op, "n": 16}), "t20", "2" + cam, "t20",
            "2" + fire(2), "t30", "r2", "t20",
            "4" + json.dumps({"type": "op_reset", **op}), "t20", "r1", "t20"],
        "07-predicted-poses-of-version-7.txt": [
            "1" + hello("spectator", v=7), "2" + hello("pilot", v=7, a=1),
            "3" + hello("spectator", v=6), "4" + hello("operator", v=7, token="t"),
            "1" + json.dumps({"type": "sub_pose", "hz": 30}),
            "2" + json.dumps({"type": "sub_pose", "hz": 10, "a": [1, 0, 3]}),
            "3" + json.dumps({"type": "sub_pose", "hz": 30}),
            "4" + json.dumps({"type": "op_fill", **op, "n": 16}), "t20", "r1", "t20",
            "1" + json.dumps({"type": "sub_pose", "hz": 20}), "t20",
            "4" + json.dumps({"type": "op_spawn", **op, "p": [3000, 2000], "y": 0}), "t20",
            "4" + json.dumps({"type": "op_reset", **op}), "t20", "x2", "t20"],
    }
    for name, lines in scripts.items():
        write("FuzzRoom", name, "\n".join(lines) + "\n")


def json_dictionary():
    words = set()

    def keys(value):
        if isinstance(value, dict):
            for k, v in value.items():
                words.add(k)
                keys(v)
        elif isinstance(value, list):
            for v in value:
                keys(v)
        elif isinstance(value, str) and len(value) <= 24 and re.fullmatch(r"[a-z_]+", value):
            words.add(value)

    for file in ("client.json", "server.json"):
        for v in vectors(file):
            try:
                keys(json.loads(v["encoded"]))
            except ValueError:
                pass
    for path in (ROOT / "scenarios").rglob("*.schema.json"):
        keys(json.loads(path.read_text()).get("properties", {}))
        keys(json.loads(path.read_text()).get("definitions", {}))
    for path in (ROOT / "protocol" / "schemas").glob("*.json"):
        keys(json.loads(path.read_text()).get("properties", {}))
    tokens = ["{", "}", "[", "]", ":", ",", "\"", "\\", "\\\"", "\\u0000", "\\ud800", "true",
              "false", "null", "-0", "1e308", "-1e400", "0.5", "1E-7", "9007199254740993",
              "18446744073709551616", "-2147483649"]
    out = ["# JSON tokens, and every key and enum word of the protocol's messages, the scenes and",
           "# the motion library (make_corpus.py writes this file)."]
    def quoted(text):
        # libFuzzer's dictionary syntax: only \\, \" and \xAB are escapes.
        return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'

    for i, t in enumerate(tokens):
        out.append(f"tok{i}={quoted(t)}")
    for i, w in enumerate(sorted(words)):
        if re.fullmatch(r"[A-Za-z0-9_$]+", w):
            out.append(f"key{i}={quoted(chr(34) + w + chr(34))}")
    (HERE / "dict" / "json.dict").write_text("\n".join(out) + "\n")


if __name__ == "__main__":
    for target in ("FuzzClientMessage", "FuzzServerMessage", "FuzzPoseSnapshot", "FuzzPoseStream",
                   "FuzzScene", "FuzzMotionLibrary", "FuzzBvh", "FuzzRoom"):
        shutil.rmtree(CORPUS / target, ignore_errors=True)
    protocol_seeds()
    scene_seeds()
    motion_seeds()
    bvh_seeds()
    room_seeds()
    json_dictionary()
