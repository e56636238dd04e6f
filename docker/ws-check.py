#!/usr/bin/env python3
"""A minimal WebSocket client check (standard library only): upgrades GET /ws by hand, sends a
spectator hello for ROOM, and passes when the server answers welcome and then a keyframe.
Usage: ws-check.py PORT ROOM"""
import base64
import json
import os
import socket
import struct
import sys


def frame(text):
    data = text.encode()
    mask = os.urandom(4)
    head = bytes([0x81])
    n = len(data)
    if n < 126:
        head += bytes([0x80 | n])
    else:
        head += bytes([0x80 | 126]) + struct.pack("!H", n)
    return head + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(data))


def read_exact(sock, n):
    out = b""
    while len(out) < n:
        chunk = sock.recv(n - len(out))
        if not chunk:
            raise RuntimeError("connection closed")
        out += chunk
    return out


def read_frame(sock):
    b0, b1 = read_exact(sock, 2)
    n = b1 & 0x7F
    if n == 126:
        n = struct.unpack("!H", read_exact(sock, 2))[0]
    elif n == 127:
        n = struct.unpack("!Q", read_exact(sock, 8))[0]
    return b0 & 0x0F, read_exact(sock, n)


def main():
    port, room = int(sys.argv[1]), sys.argv[2]
    sock = socket.create_connection(("127.0.0.1", port), timeout=10)
    key = base64.b64encode(os.urandom(16)).decode()
    sock.sendall((f"GET /ws HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nUpgrade: websocket\r\n"
                  f"Connection: Upgrade\r\nSec-WebSocket-Key: {key}\r\n"
                  "Sec-WebSocket-Version: 13\r\n\r\n").encode())
    head = b""
    while b"\r\n\r\n" not in head:
        head += read_exact(sock, 1)
    if b" 101 " not in head.split(b"\r\n")[0]:
        raise RuntimeError("no upgrade: " + head.split(b"\r\n")[0].decode())
    sock.sendall(frame(json.dumps({"type": "hello", "v": 1, "role": "spectator", "room": room})))
    seen = []
    for _ in range(200):
        opcode, payload = read_frame(sock)
        if opcode == 1:
            seen.append(json.loads(payload).get("type"))
        if seen[:2] == ["welcome", "keyframe"]:
            print(f"ws-check: {room}: welcome then keyframe")
            sock.sendall(bytes([0x88, 0x80]) + os.urandom(4))
            return 0
        if "error" in seen:
            break
    raise RuntimeError(f"expected welcome then keyframe, got {seen[:5]}")


if __name__ == "__main__":
    sys.exit(main())
