"""A minimal WebSocket client over a plain socket (RFC 6455, client side, no extensions).

It can misbehave on purpose: send any bytes (half a frame), not read at all (a tiny receive
buffer), send binary or oversized frames. Used by the soak's auditor and fault injectors.
"""
import base64
import json
import os
import socket
import struct

OP_TEXT = 0x1
OP_BINARY = 0x2
OP_CLOSE = 0x8
OP_PING = 0x9
OP_PONG = 0xA


class Closed(Exception):
    """The peer closed: `code` is the close frame's code, or 1006 when the socket just ended."""

    def __init__(self, code):
        super().__init__("closed with %d" % code)
        self.code = code


def frame(opcode, payload, fin=True, mask=b"\x12\x34\x56\x78"):
    """One masked client frame."""
    head = bytes([(0x80 if fin else 0) | opcode])
    n = len(payload)
    if n < 126:
        head += bytes([0x80 | n])
    elif n < 65536:
        head += bytes([0x80 | 126]) + struct.pack("!H", n)
    else:
        head += bytes([0x80 | 127]) + struct.pack("!Q", n)
    body = bytes(b ^ mask[i % 4] for i, b in enumerate(payload))
    return head + mask + body


class RawWs:
    """A client connection. `rcvbuf` shrinks the socket's receive buffer (a slow reader)."""

    def __init__(self, host, port, path="/ws", rcvbuf=None, timeout_s=10.0):
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        if rcvbuf is not None:
            self.sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, rcvbuf)
        self.sock.settimeout(timeout_s)
        self.sock.connect((host, port))
        key = base64.b64encode(os.urandom(16)).decode()
        self.sock.sendall(("GET %s HTTP/1.1\r\nHost: %s:%d\r\nUpgrade: websocket\r\n"
                           "Connection: Upgrade\r\nSec-WebSocket-Key: %s\r\n"
                           "Sec-WebSocket-Version: 13\r\n\r\n" % (path, host, port, key)).encode())
        self.buf = b""
        while b"\r\n\r\n" not in self.buf:
            chunk = self.sock.recv(4096)
            if not chunk:
                raise Closed(1006)
            self.buf += chunk
        head, self.buf = self.buf.split(b"\r\n\r\n", 1)
        if not head.startswith(b"HTTP/1.1 101"):
            raise ConnectionError("handshake refused: " + head.split(b"\r\n")[0].decode())
        self.close_code = None

    def send_raw(self, data):
        self.sock.sendall(data)

    def send_text(self, text):
        self.sock.sendall(frame(OP_TEXT, text.encode()))

    def send_json(self, obj):
        self.send_text(json.dumps(obj, separators=(",", ":")))

    def send_binary(self, data):
        self.sock.sendall(frame(OP_BINARY, data))

    def _need(self, n):
        while len(self.buf) < n:
            try:
                chunk = self.sock.recv(1 << 16)
            except (ConnectionResetError, BrokenPipeError):
                chunk = b""
            if not chunk:
                self.close_code = self.close_code or 1006
                raise Closed(self.close_code)
            self.buf += chunk

    def recv(self):
        """The next data frame as (opcode, payload); answers pings; raises Closed at the end."""
        while True:
            self._need(2)
            b0, b1 = self.buf[0], self.buf[1]
            n = b1 & 0x7F
            at = 2
            if n == 126:
                self._need(4)
                n = struct.unpack("!H", self.buf[2:4])[0]
                at = 4
            elif n == 127:
                self._need(10)
                n = struct.unpack("!Q", self.buf[2:10])[0]
                at = 10
            self._need(at + n)
            payload, self.buf = self.buf[at:at + n], self.buf[at + n:]
            opcode = b0 & 0x0F
            if opcode == OP_PING:
                self.sock.sendall(frame(OP_PONG, payload))
                continue
            if opcode == OP_CLOSE:
                code = struct.unpack("!H", payload[:2])[0] if len(payload) >= 2 else 1005
                self.close_code = code
                try:
                    self.sock.sendall(frame(OP_CLOSE, payload[:2]))
                except OSError:
                    pass
                raise Closed(code)
            if not b0 & 0x80:
                raise ConnectionError("fragmented server frames are not expected")
            return opcode, payload

    def recv_json(self):
        """The next text frame, decoded (binary frames are skipped)."""
        while True:
            opcode, payload = self.recv()
            if opcode == OP_TEXT:
                return json.loads(payload)

    def close(self, code=1000):
        """Sends a close frame and reads until the server's answer (or the end)."""
        try:
            self.sock.sendall(frame(OP_CLOSE, struct.pack("!H", code)))
            while True:
                self.recv()
        except (Closed, OSError):
            pass
        self.sock.close()

    def drop(self):
        """Closes the socket without a close frame."""
        self.sock.close()
