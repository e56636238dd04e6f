"""The rocket ledger as a client sees it: a spectator that records every rocket of the room.

It joins before any player fires, so it hears every player rocket's launch; rockets already
flying at its join come in its keyframe. Every `end` must name a rocket it knows and come at most
once; at the end, a rocket without an outcome must still be flying (its lifetime not over by the
last tick heard of), else it had none.
"""
import threading

from rawws import Closed, RawWs

# A rocket's end comes in the tick that contains its expiry: one tick, and the wire's rounding.
EXPIRY_SLACK_MS = 100


class Auditor:
    def __init__(self, host, port, room):
        self.room = room
        self.ws = RawWs(host, port, timeout_s=60.0)
        self.lock = threading.Lock()
        self.joined = threading.Event()
        self.done = threading.Event()
        self.rockets = {}  # id -> [shooter, expiry_ms, outcome or None]
        self.launched = 0
        self.player_launched = 0
        self.ended = {}
        self.player_ended = {}
        self.unknown_end = 0
        self.double_end = 0
        self.double_launch = 0
        self.keyframes = 0
        self.errors = []
        self.last_t = 0
        self.close_code = None
        self.failure = None
        self.thread = threading.Thread(target=self._run, daemon=True)
        self.thread.start()

    def _launch(self, r, t):
        if r["r"] in self.rockets:
            self.double_launch += 1
            return
        self.rockets[r["r"]] = [r["pl"], t + r["life"], None]

    def _run(self):
        try:
            self.ws.send_json({"type": "hello", "v": 1, "role": "spectator", "room": self.room,
                               "name": "soak auditor"})
            while True:
                m = self.ws.recv_json()
                with self.lock:
                    self._handle(m)
        except Closed as c:
            with self.lock:
                self.close_code = c.code
        except Exception as e:  # noqa: BLE001 - any failure of the auditor fails the soak
            with self.lock:
                self.failure = "auditor: %s: %s" % (type(e).__name__, e)
        finally:
            self.joined.set()
            self.done.set()

    def _handle(self, m):
        kind = m.get("type")
        if kind == "welcome":
            return
        if kind == "error":
            self.errors.append(m)
            return
        if kind == "keyframe":
            self.keyframes += 1
            self.last_t = m["t"]
            if self.keyframes == 1:
                for r in m.get("rockets", []):
                    self._launch(r, m["t"])
                self.joined.set()
            # A second keyframe means updates were skipped (we were slow): the ledger has a hole.
            return
        if kind != "events":
            return
        t = m["t"]
        self.last_t = t
        for r in m.get("launch", []):
            self.launched += 1
            if r["pl"] != 0:
                self.player_launched += 1
            self._launch(r, t)
        for e in m.get("end", []):
            rec = self.rockets.get(e["r"])
            if rec is None:
                self.unknown_end += 1
                continue
            if rec[2] is not None:
                self.double_end += 1
                continue
            rec[2] = e["how"]
            self.ended[e["how"]] = self.ended.get(e["how"], 0) + 1
            if rec[0] != 0:
                self.player_ended[e["how"]] = self.player_ended.get(e["how"], 0) + 1

    def ledger(self):
        """The ledger so far (final once the server closed)."""
        with self.lock:
            unresolved = [rec for rec in self.rockets.values() if rec[2] is None]
            none = [rec for rec in unresolved if rec[1] + EXPIRY_SLACK_MS < self.last_t]
            return {
                "rockets_seen": len(self.rockets),
                "launched": self.launched,
                "player_launched": self.player_launched,
                "ended": dict(self.ended),
                "player_ended": dict(self.player_ended),
                "in_flight": len(unresolved) - len(none),
                "player_in_flight": sum(1 for rec in unresolved if rec[0] != 0) -
                                    sum(1 for rec in none if rec[0] != 0),
                "zero_outcomes": len(none),
                "two_outcomes": self.double_end,
                "outcome_without_launch": self.unknown_end,
                "launched_twice": self.double_launch,
                "resyncs": max(0, self.keyframes - 1),
                "errors": len(self.errors),
                "last_t_ms": self.last_t,
                "close_code": self.close_code,
                "failure": self.failure,
            }
