"""The soak's client faults, each with what the server must count for it.

- mid_frame_kill: a process with N joined connections, each in the middle of a frame (header
  sent, payload not), killed with SIGKILL: N abrupt disconnects.
- SlowReader: a spectator with a tiny receive buffer that subscribes to sampled poses and never
  reads: the server skips its updates, then cuts it (one slow_client_closed).
- malformed_frames: a client sends frames of every malformed kind, each answered by an error
  and the connection carries on; a second floods malformed frames until it is closed with 1008
  (one flood_closed); a third sends a frame over the size limit and is closed with 1009. Every
  frame that was decoded and refused, and the oversized one, is one malformed fault.

Run as a script (`faults.py mid-frame HOST PORT ROOM N`) it is the process that gets killed.
"""
import json
import os
import signal
import subprocess
import sys
import threading

from rawws import Closed, RawWs, frame, OP_TEXT

# (frame, the error code it must get), in the order of the protocol's decoder checks.
MALFORMED = [
    (b"{not json", "malformed_json"),
    (b"[1,2]", "not_an_object"),
    (b'{"type":"warp"}', "unknown_type"),
    (b'{"type":"cam","seq":1,"yaw":0,"pitch":0}', "missing_field"),
    (b'{"type":"cam","seq":2,"p":[0,"high",0],"yaw":0,"pitch":0}', "wrong_type"),
    (b'{"type":"cam","seq":3,"p":[0,1e300,0],"yaw":0,"pitch":0}', "out_of_range"),
    (b'{"type":"ping","id":1,"ct":1,"zz":0}', "unknown_field"),
    (b'{"type":"hello","v":1,"role":"king","room":"x"}', "bad_value"),
    (b"[" * 20 + b"]" * 20, "too_deep"),
    (None, "binary_not_expected"),  # a binary frame
]
ROUNDS = 5  # of the list above: 50 frames, under the server's burst of 120
FLOOD_FRAMES = 1000


def _hello(room, name):
    return {"type": "hello", "v": 1, "role": "spectator", "room": room, "name": name}


def _joined(ws, room, name):
    ws.send_json(_hello(room, name))
    while ws.recv_json().get("type") != "keyframe":
        pass


def mid_frame_child(host, port, room, n):
    """The process to be killed: N joined connections, each with a frame half sent."""
    conns = []
    for i in range(n):
        ws = RawWs(host, port)
        _joined(ws, room, "mid-frame %d" % i)
        conns.append(ws)
    for ws in conns:
        whole = frame(OP_TEXT, json.dumps({"type": "ping", "id": 1, "ct": 1,
                                           "pad": "x" * 200}).encode())
        ws.send_raw(whole[:len(whole) // 2])
    print("ready", flush=True)
    sys.stdin.read()  # until killed


def mid_frame_kill(host, port, room, n, timeout_s=60.0):
    """Starts the child, waits until its N connections are joined and mid-frame, kills it."""
    child = subprocess.Popen([sys.executable, os.path.abspath(__file__), "mid-frame", host,
                              str(port), room, str(n)], stdin=subprocess.PIPE,
                             stdout=subprocess.PIPE, text=True)
    line = {}
    reader = threading.Thread(target=lambda: line.setdefault("l", child.stdout.readline()),
                              daemon=True)
    reader.start()
    reader.join(timeout_s)
    ready = line.get("l", "").strip() == "ready"
    os.kill(child.pid, signal.SIGKILL)
    child.wait(timeout_s)
    if not ready:
        raise RuntimeError("the mid-frame client did not get ready")
    return n


class SlowReader:
    """A joined spectator that subscribes to poses at 30 Hz and reads nothing."""

    def __init__(self, host, port, room):
        self.ws = RawWs(host, port, rcvbuf=2048)
        self.ws.send_json(_hello(room, "slow reader"))
        self.ws.send_json({"type": "sub_pose", "hz": 30, "a": list(range(256))})

    def drop(self):
        self.ws.drop()


def malformed_frames(host, port):
    """Runs the three malformed-frame clients; returns (malformed faults caused, details)."""
    details = {}
    # Polite: every kind, each answered with its code; the connection carries on.
    ws = RawWs(host, port)
    expected = []
    for _ in range(ROUNDS):
        for data, code in MALFORMED:
            if data is None:
                ws.send_binary(b"\x01\x02\x03")
            else:
                ws.send_raw(frame(OP_TEXT, data))
            expected.append(code)
    got = []
    while len(got) < len(expected):
        m = ws.recv_json()
        if m.get("type") == "error":
            got.append(m["code"])
    ws.send_json({"type": "ping", "id": 7, "ct": 1})
    while True:
        m = ws.recv_json()
        if m.get("type") == "pong" and m.get("id") == 7:
            break
    ws.close()
    details["answered"] = got == expected
    if got != expected:
        details["codes"] = got
    caused = len(expected)
    # Flood: far past the rate limit; closed with 1008. Errors answer the frames decoded.
    ws = RawWs(host, port)
    ws.send_raw(frame(OP_TEXT, b"{bad") * FLOOD_FRAMES)
    decoded = 0
    try:
        while True:
            m = ws.recv_json()
            if m.get("type") == "error" and m.get("code") == "malformed_json":
                decoded += 1
    except Closed as c:
        details["flood_close_code"] = c.code
    ws.drop()
    details["flood_decoded"] = decoded
    caused += decoded
    # Oversized: over the 4096-byte frame limit; closed with 1009.
    ws = RawWs(host, port)
    ws.send_raw(frame(OP_TEXT, b'{"type":"ping","pad":"' + b"x" * 5000 + b'"}'))
    try:
        while True:
            ws.recv()
    except Closed as c:
        details["oversize_close_code"] = c.code
    ws.drop()
    caused += 1
    return caused, details


if __name__ == "__main__":
    if len(sys.argv) == 6 and sys.argv[1] == "mid-frame":
        mid_frame_child(sys.argv[2], int(sys.argv[3]), sys.argv[4], int(sys.argv[5]))
    else:
        sys.exit("usage: faults.py mid-frame HOST PORT ROOM N")
