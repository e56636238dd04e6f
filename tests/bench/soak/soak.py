#!/usr/bin/env python3
"""Soak: the real feint-server with 1000 dodging avatars and a few hundred feint-bot connections
of mixed roles, for --minutes, on loopback, with faults injected in rounds and a SIGTERM at the
end. Reports server RSS, tick p50/p99 and the rocket ledger over time; fails when

- any rocket has no outcome or two (the auditor's per-rocket ledger, the server's counts, the
  surviving bots' own rockets), or the counts of the server, the auditor and the bots disagree;
- RSS at the end is 5 % or more above the warm-up's high-water mark (start-up and the first
  fault round);
- a fault is not counted by /metrics exactly as injected (by kind), or a healthy client saw an
  error, a disconnect before the SIGTERM, or an update skipped;
- the tick stalled (an interval of a second or more without a tick, /metrics not answering);
- on SIGTERM a client did not get 1001, the summary is missing, the exit code is not 0 or the
  exit took 2 s or more.

Usage: soak.py BIN_DIR [--minutes M] [--out DIR] [--seed N]
Every wait is on a condition (a line of output, a counter, a process exit) with a timeout; the
schedule itself is paced by the clock.
"""
import argparse
import json
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time

import faults
import metrics
from auditor import Auditor

HOST = "127.0.0.1"
ROOM = "soak_crowd"
AVATARS = 1000
ROUND_PERIOD_S = 300.0  # a fault round every 5 minutes after the start-up
SHORT_RUN_S = 300.0  # up to this: start-up 20 s, fault rounds at 20 s and 60 s
MID_FRAME_CONNECTIONS = 5
RSS_GROWTH_LIMIT = 0.05

# The bot processes: (name, connections, mix, ramp seconds, extra flags). The shooters fire one
# rocket at a time, at most every half second, so the crowd is under a steady stream.
HEALTHY = [
    ("mixed", 80, "watch:0.4,fire:0.15,aim:0.15,pilot:0.3", 10.0,
     ["--max-alive", "1", "--interval", "0.5"]),
    ("watchers", 60, "watch:0.8,pilot:0.2", 10.0, []),
]
STORM = ("storm", 100, "watch:0.8,pilot:0.2", 0.0, [])
VICTIMS = ("victims", 20, "fire:0.25,aim:0.25,pilot:0.25,watch:0.25", 2.0,
           ["--max-alive", "1", "--interval", "0.5"])


def scaled(spec, scale):
    """A bot process's spec with its connections times scale (at least 1)."""
    name, connections, mix, ramp, extra = spec
    return (name, max(1, int(round(connections * scale))), mix, ramp, extra)


def log(msg):
    print("soak: " + msg, flush=True)


class Failures(list):
    def check(self, ok, what):
        if not ok:
            self.append(what)
            log("FAIL: " + what)
        return ok


class Server:
    """feint-server on --port 0; the port is read from its first stdout line."""

    def __init__(self, bin_dir, out_dir):
        self.summary_path = os.path.join(out_dir, "server-summary.json")
        self.stderr = open(os.path.join(out_dir, "server.log"), "w")
        self.proc = subprocess.Popen(
            [os.path.join(bin_dir, "feint-server"), "--host", HOST, "--port", "0", "--scenario",
             ROOM, "--summary", self.summary_path],
            stdout=subprocess.PIPE, stderr=self.stderr, text=True)
        self.pid = self.proc.pid
        found = {}
        ready = threading.Event()

        def read():
            for line in self.proc.stdout:
                if "url" not in found and "http://" in line:
                    found["url"] = line
                    ready.set()
            ready.set()

        threading.Thread(target=read, daemon=True).start()
        if not ready.wait(120) or "url" not in found:
            self.proc.kill()
            raise RuntimeError("the server did not print its URL")
        self.port = int(found["url"].split("http://%s:" % HOST, 1)[1].split("/", 1)[0])
        self.url = "ws://%s:%d/ws" % (HOST, self.port)

    def wait_ready(self, timeout_s=120.0):
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            try:
                if metrics.value(metrics.scrape(self.port), 'feint_ticks_total{room="%s"}' %
                                 ROOM) > 0:
                    return True
            except OSError:
                pass
            if self.proc.poll() is not None:
                return False
            time.sleep(0.2)  # polling the first tick
        return False

    def terminate(self):
        """SIGTERM; (exit code, seconds to exit)."""
        start = time.monotonic()
        self.proc.send_signal(signal.SIGTERM)
        try:
            code = self.proc.wait(30)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            code = self.proc.wait()
        return code, time.monotonic() - start


class Bot:
    """One feint-bot load process."""

    def __init__(self, bin_dir, out_dir, url, spec, seed, index, duration_s, cpus=None):
        name, connections, mix, ramp, extra = spec
        self.name = "%s-%d" % (name, index)
        self.connections = connections
        self.report_path = os.path.join(out_dir, "bot-%s.json" % self.name)
        self.err = open(os.path.join(out_dir, "bot-%s.log" % self.name), "w")
        pin = ["taskset", "-c", cpus] if cpus else []
        self.proc = subprocess.Popen(
            pin + [os.path.join(bin_dir, "feint-bot"), "load", "--url", url, "--room", ROOM,
             "--connections", str(connections), "--mix", mix, "--ramp", str(ramp),
             "--duration", str(duration_s), "--seed", str(seed), "--name", self.name,
             "--progress", "30", "--drain-max", "30", "--out", self.report_path, *extra],
            stdout=subprocess.DEVNULL, stderr=self.err)
        self.killed = False

    def kill(self):
        os.kill(self.proc.pid, signal.SIGKILL)
        self.proc.wait(30)
        self.killed = True

    def interrupt(self):
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)

    def wait_report(self, timeout_s=120.0):
        try:
            code = self.proc.wait(timeout_s)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            return None, "did not stop on SIGINT"
        if code == 2:
            return None, "could not run (exit 2)"
        try:
            with open(self.report_path) as f:
                return json.load(f), None
        except (OSError, ValueError) as e:
            return None, "no report: %s" % e


class Sampler:
    """RSS and /metrics every `period_s`, and at every phase change, each sample labelled with
    the phase of the interval it closes."""

    def __init__(self, server, period_s):
        self.server = server
        self.period_s = period_s
        self.lock = threading.Lock()
        self.samples = []
        self.phase = "startup"
        self.errors = []
        self.stop = threading.Event()
        self.t0 = time.monotonic()
        self.sample()
        self.thread = threading.Thread(target=self._run, daemon=True)
        self.thread.start()

    def sample(self, next_phase=None):
        """A sample now (and the phase from now on); after a failed scrape, the last one."""
        with self.lock:
            t = time.monotonic()
            try:
                scraped = metrics.scrape(self.server.port)
            except OSError as e:
                self.errors.append("t=%.0f s: /metrics: %s" % (t - self.t0, e))
                if next_phase is not None:
                    self.phase = next_phase
                return self.samples[-1]
            s = {"t": t - self.t0, "phase": self.phase, "rss_kb": metrics.rss_kb(self.server.pid),
                 "cpu_s": metrics.cpu_s(self.server.pid), "m": scraped}
            self.samples.append(s)
            if next_phase is not None:
                self.phase = next_phase
            return s

    def _run(self):
        while not self.stop.wait(self.period_s):
            self.sample()

    def finish(self):
        self.stop.set()
        self.thread.join()
        return self.sample()


def wait_metric(server, what, done, timeout_s):
    """Polls /metrics until done(samples) holds; the last samples, and whether it held."""
    deadline = time.monotonic() + timeout_s
    while True:
        s = metrics.scrape(server.port)
        if done(s):
            return s, True
        if time.monotonic() > deadline:
            log("timed out waiting for " + what)
            return s, False
        time.sleep(0.1)  # polling a counter


def fault_round(k, server, sampler, bots, ctx, failures):
    """One round of every fault; returns its record. Each step injects, waits (bounded) for
    /metrics to count what it caused, and checks the count is exact."""
    rec = {"round": k, "t_start_s": time.monotonic() - sampler.t0, "steps": {}}
    first = len(sampler.samples)
    expected = ctx["expected"]

    def step(name, action, extra_done=None, timeout_s=90.0):
        """action() injects and returns ({fault kind: how many it caused}, details)."""
        before = sampler.sample("fault:" + name)["m"]
        t0 = time.monotonic()
        deltas, info = action()
        want = {kind: metrics.fault(before, kind) + d for kind, d in deltas.items()}

        def done(s):
            return all(metrics.fault(s, kind) >= n for kind, n in want.items()) and \
                (extra_done is None or extra_done(before, s))

        after, ok = wait_metric(server, name, done, timeout_s)
        got = {kind: metrics.fault(after, kind) - metrics.fault(before, kind) for kind in deltas}
        for kind, d in deltas.items():
            expected[kind] = expected.get(kind, 0) + d
            failures.check(ok and got[kind] == d, "round %d %s: %s counted %d, injected %d" %
                           (k, name, kind, got[kind], d))
        rec["steps"][name] = {"injected": deltas, "counted": got,
                              "seconds": round(time.monotonic() - t0, 2), **info}
        sampler.sample("steady")

    # 1. Bots killed with SIGKILL: a feint-bot process in the middle of its traffic, and a
    #    process whose connections are each half-way through a frame. A fresh victim follows.
    def kill():
        victim = ctx["victims"]
        victim.kill()
        faults.mid_frame_kill(HOST, server.port, ROOM, MID_FRAME_CONNECTIONS)
        ctx["victims"] = bots.spawn(VICTIMS)
        return ({"abrupt_disconnect": victim.connections + MID_FRAME_CONNECTIONS},
                {"bot_connections": victim.connections, "mid_frame": MID_FRAME_CONNECTIONS})

    step("kill", kill)

    # 2. Reconnect storm: the storm process's clients are cut and all come back at once.
    opened = "feint_connections_opened_total"

    def storm():
        cut = ctx["storm"]
        cut.kill()
        ctx["storm"] = bots.spawn(STORM)
        return {"abrupt_disconnect": cut.connections}, {"clients": cut.connections}

    step("storm", storm,
         extra_done=lambda b, s: metrics.value(s, opened) - metrics.value(b, opened) >= STORM[1])

    # 3. A client that stops reading: skipped, then cut; memory must not follow its backlog.
    slow = {}

    def stop_reading():
        slow["r"] = faults.SlowReader(HOST, server.port, ROOM)
        return {"slow_client_closed": 1}, {"rss_kb_before": metrics.rss_kb(server.pid)}

    # The loopback's autotuned socket buffers take megabytes first: slow on a busy machine.
    step("slow_reader", stop_reading, timeout_s=150.0)
    rec["steps"]["slow_reader"]["rss_kb_after"] = metrics.rss_kb(server.pid)
    slow["r"].drop()

    # 4. Malformed frames: every kind answered with its code, a flood closed with 1008, an
    #    oversized frame closed with 1009.
    def malformed():
        caused, details = faults.malformed_frames(HOST, server.port)
        failures.check(details["answered"], "round %d: malformed frames not answered each with "
                       "its code: %s" % (k, details.get("codes")))
        failures.check(details.get("flood_close_code") == 1008, "round %d: flood closed with "
                       "%s, not 1008" % (k, details.get("flood_close_code")))
        failures.check(details.get("oversize_close_code") == 1009, "round %d: oversized frame "
                       "closed with %s, not 1009" % (k, details.get("oversize_close_code")))
        return {"malformed": caused, "flood_closed": 1}, details

    step("malformed", malformed, timeout_s=60.0)
    rec["t_end_s"] = time.monotonic() - sampler.t0
    pairs = [(a["m"], b["m"]) for a, b in zip(sampler.samples[first:], sampler.samples[first + 1:])]
    rec["tick_p50_ms"] = rnd(metrics.merge_windows(pairs, 0.50))
    rec["tick_p99_ms"] = rnd(metrics.merge_windows(pairs, 0.99))
    return rec


class Bots:
    def __init__(self, bin_dir, out_dir, url, seed, duration_s, cpus=None):
        self.args = (bin_dir, out_dir, url)
        self.seed = seed
        self.duration_s = duration_s
        self.cpus = cpus
        self.all = []

    def spawn(self, spec):
        b = Bot(*self.args, spec, self.seed * 1000 + len(self.all), len(self.all),
                self.duration_s, self.cpus)
        self.all.append(b)
        return b


def phase_figures(samples):
    """Per phase kind: tick p50/p99 (ms), ticks per second, seconds covered."""
    by = {}
    for a, b in zip(samples, samples[1:]):
        for key in {b["phase"], b["phase"].split(":")[0]}:  # fault:kill counts to fault too
            d = by.setdefault(key, {"pairs": [], "seconds": 0.0, "ticks": 0.0})
            d["pairs"].append((a["m"], b["m"]))
            d["seconds"] += b["t"] - a["t"]
            d["ticks"] += ticks(b["m"]) - ticks(a["m"])
    out = {}
    for key, d in by.items():
        out[key] = {"seconds": round(d["seconds"], 1),
                    "ticks_per_s": round(d["ticks"] / d["seconds"], 1) if d["seconds"] else 0,
                    "tick_p50_ms": rnd(metrics.merge_windows(d["pairs"], 0.50)),
                    "tick_p99_ms": rnd(metrics.merge_windows(d["pairs"], 0.99))}
    return out


def ticks(m):
    return metrics.value(m, 'feint_ticks_total{room="%s"}' % ROOM)


def tree_kb(sample):
    """What the room's trees' node pools hold, in KB (/metrics)."""
    return metrics.value(sample["m"], 'feint_planner_tree_bytes{room="%s"}' % ROOM) / 1024.0


def rest_kb(sample):
    """The server's RSS less its trees' node pools, in KB."""
    return sample["rss_kb"] - tree_kb(sample)


def rnd(x):
    if x is None:
        return None
    return round(x, 2) if x != float("inf") else ">2500"  # past the last finite bucket


def over_time(samples, every_s):
    """Rows of (t, phase, RSS MB, ticks/s, tick p50, tick p99, clients) at about every_s."""
    rows = []
    last = samples[0]
    for s in samples[1:]:
        if s["t"] - last["t"] < every_s and s is not samples[-1]:
            continue
        dt = s["t"] - last["t"]
        rows.append({"t_s": round(s["t"]), "phase": s["phase"],
                     "rss_mb": round(s["rss_kb"] / 1024.0, 1),
                     "ticks_per_s": round((ticks(s["m"]) - ticks(last["m"])) / dt, 1),
                     "tick_p50_ms": rnd(metrics.window_quantile(last["m"], s["m"], 0.5)),
                     "tick_p99_ms": rnd(metrics.window_quantile(last["m"], s["m"], 0.99)),
                     "clients": int(metrics.value(s["m"], "feint_clients")),
                     "server_cpu": round((s["cpu_s"] - last["cpu_s"]) / dt, 2)})
        last = s
    return rows


def check_bot(name, r, expect_connections, failures):
    """A healthy bot that was connected at the SIGTERM: no error, every connection closed once,
    with 1001; its own rockets: each exactly one outcome, or in flight at the exit."""
    check = failures.check
    check(r["protocol_errors"] == 0, "%s: %d protocol errors: %s" %
          (name, r["protocol_errors"], r["error_samples"][:3]))
    check(not r["server_errors"], "%s: server errors %s" % (name, r["server_errors"]))
    check(r["connects"] == expect_connections, "%s: %d joins for %d connections (a reconnect "
          "before the SIGTERM)" % (name, r["connects"], expect_connections))
    check(r["close_codes"] == {"1001": expect_connections} and
          r["disconnects"] == expect_connections,
          "%s: closes %s, disconnects %d; wanted 1001 for each of %d" %
          (name, r["close_codes"], r["disconnects"], expect_connections))
    check(r["unseen"] == 0, "%s: %d own rockets ended unseen (updates skipped)" %
          (name, r["unseen"]))
    check(r["pose_check"]["failures"] == 0, "%s: pose check failures" % name)
    outcomes = r["hit"] + r["obstacle"] + r["expired"]
    check(r["accepted"] == outcomes + r["lost"] + r["unseen"],
          "%s: accepted %d != outcomes %d + no outcome %d" %
          (name, r["accepted"], outcomes, r["lost"]))
    bad = [f for f in r["failures"] if "accepted rockets without an outcome" not in f]
    check(not bad, "%s: %s" % (name, bad))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("bin_dir")
    ap.add_argument("--minutes", type=float, default=2.0)
    ap.add_argument("--out", help="directory for the logs, reports and soak-report.json")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--bot-scale", type=float, default=1.0,
                    help="the bot processes' connections times this (0 < scale <= 1): each "
                    "bot is one thread, and one that falls seconds behind its stream cannot "
                    "answer the server's close at the SIGTERM in time")
    ap.add_argument("--bot-cpus", help="hold the bot processes to these CPUs (taskset -c LIST), "
                    "so that the server's tick rate is not the bots' to decide")
    args = ap.parse_args()
    if not 0.0 < args.bot_scale <= 1.0:
        sys.exit("soak: --bot-scale must be in (0, 1], not %s" % args.bot_scale)
    global HEALTHY, STORM, VICTIMS
    HEALTHY = [scaled(spec, args.bot_scale) for spec in HEALTHY]
    STORM = scaled(STORM, args.bot_scale)
    VICTIMS = scaled(VICTIMS, args.bot_scale)
    out_dir = args.out or tempfile.mkdtemp(prefix="soak-")
    os.makedirs(out_dir, exist_ok=True)
    total_s = args.minutes * 60.0
    # The warm-up is the start-up and the first round of faults: its high-water marks (the
    # storm's keyframes, the allocator's arenas) are reached once, then RSS must stay.
    if total_s <= SHORT_RUN_S:
        startup_s, rounds = 20.0, [20.0, 60.0]
    else:
        startup_s, rounds = ROUND_PERIOD_S, []
        while startup_s + len(rounds) * ROUND_PERIOD_S <= total_s - 90.0 or not rounds:
            rounds.append(startup_s + len(rounds) * ROUND_PERIOD_S)
    period_s = 2.0 if total_s <= SHORT_RUN_S else 5.0
    failures = Failures()
    log("%.0f min, start-up %.0f s, fault rounds at %s s, output in %s" %
        (args.minutes, startup_s, [int(r) for r in rounds], out_dir))

    server = Server(args.bin_dir, out_dir)
    if not server.wait_ready():
        sys.exit("soak: the server did not start ticking")
    log("server pid %d on port %d, %d avatars in room %s" % (server.pid, server.port, AVATARS,
                                                               ROOM))
    auditor = Auditor(HOST, server.port, ROOM)
    if not auditor.joined.wait(60) or auditor.failure:
        sys.exit("soak: the auditor did not join: %s" % auditor.failure)
    bots = Bots(args.bin_dir, out_dir, server.url, args.seed, total_s + 3600.0, args.bot_cpus)
    for spec in HEALTHY:
        bots.spawn(spec)
    ctx = {"expected": {}, "storm": bots.spawn(STORM), "victims": bots.spawn(VICTIMS)}
    sampler = Sampler(server, period_s)
    start = sampler.t0
    pace = threading.Event()  # never set: waits on it pace the schedule

    def until(t_s):
        pace.wait(max(0.0, start + t_s - time.monotonic()))

    until(startup_s)
    started = sampler.sample("steady")
    log("started: RSS %.1f MB" % (started["rss_kb"] / 1024.0))
    round_records = []
    warm = None
    for k, t_round in enumerate(rounds, 1):
        until(t_round)
        log("fault round %d at %.0f s" % (k, time.monotonic() - start))
        round_records.append(fault_round(k, server, sampler, bots, ctx, failures))
        log("fault round %d done: %s" % (k, json.dumps(
            {n: s["counted"] for n, s in round_records[-1]["steps"].items()})))
        if warm is None:
            warm = sampler.samples[-1]
            log("warm: RSS %.1f MB" % (warm["rss_kb"] / 1024.0))
    until(total_s)

    # The end: every counter exactly as injected, then SIGTERM while everybody is connected.
    end = sampler.finish()
    for kind in ("malformed", "flood_closed", "slow_client_closed", "abrupt_disconnect"):
        n = metrics.fault(end["m"], kind)
        failures.check(n == ctx["expected"].get(kind, 0), "over the run %s counted %d, "
                       "injected %d" % (kind, n, ctx["expected"].get(kind, 0)))
    code, took = server.terminate()
    log("SIGTERM: exit %d after %.2f s" % (code, took))
    failures.check(code == 0, "server exit code %d after SIGTERM" % code)
    failures.check(took < 2.0, "server took %.2f s to exit after SIGTERM" % took)
    auditor.done.wait(30)
    ledger = auditor.ledger()
    for b in bots.all:
        b.interrupt()
    reports = {}
    for b in bots.all:
        if b.killed:
            continue
        r, err = b.wait_report()
        if failures.check(r is not None, "%s: %s" % (b.name, err)):
            reports[b.name] = r
            check_bot(b.name, r, b.connections, failures)
    try:
        with open(server.summary_path) as f:
            room = json.load(f)["rooms"][0]
    except (OSError, ValueError, KeyError, IndexError) as e:
        failures.check(False, "no server summary: %s" % e)
        room = None

    # The rocket ledger.
    check = failures.check
    check(ledger["close_code"] == 1001, "auditor closed with %s, not 1001" % ledger["close_code"])
    check(ledger["failure"] is None, str(ledger["failure"]))
    check(ledger["zero_outcomes"] == 0, "%d rockets without an outcome" % ledger["zero_outcomes"])
    check(ledger["two_outcomes"] == 0, "%d rockets with two outcomes" % ledger["two_outcomes"])
    check(ledger["outcome_without_launch"] == 0,
          "%d outcomes of unknown rockets" % ledger["outcome_without_launch"])
    check(ledger["launched_twice"] == 0, "%d rockets launched twice" % ledger["launched_twice"])
    check(ledger["resyncs"] == 0, "the auditor fell behind (%d resyncs)" % ledger["resyncs"])
    check(ledger["errors"] == 0, "the auditor got %d errors" % ledger["errors"])
    bots_lost = sum(r["lost"] for r in reports.values())
    if room is not None:
        ended = sum(room["rockets_ended"].values())
        player_ended = sum(room["player_rockets_ended"].values())
        check(room["rockets_launched"] == ended + room["rockets_in_flight"],
              "server: launched %d != ended %d + in flight %d" %
              (room["rockets_launched"], ended, room["rockets_in_flight"]))
        check(room["fire_accepted"] == player_ended + room["player_rockets_in_flight"],
              "server: accepted %d != ended %d + in flight %d" %
              (room["fire_accepted"], player_ended, room["player_rockets_in_flight"]))
        check(ledger["player_launched"] == room["fire_accepted"],
              "auditor saw %d player rockets, the server accepted %d" %
              (ledger["player_launched"], room["fire_accepted"]))
        check(ledger["player_ended"] == room["player_rockets_ended"],
              "player outcomes: auditor %s, server %s" %
              (ledger["player_ended"], room["player_rockets_ended"]))
        check(ledger["in_flight"] == room["rockets_in_flight"] and
              ledger["player_in_flight"] == room["player_rockets_in_flight"],
              "in flight at exit: auditor %d (%d players'), server %d (%d)" %
              (ledger["in_flight"], ledger["player_in_flight"], room["rockets_in_flight"],
               room["player_rockets_in_flight"]))
        check(bots_lost == room["player_rockets_in_flight"],
              "bots' rockets without an outcome %d != the server's in flight at exit %d" %
              (bots_lost, room["player_rockets_in_flight"]))
        check(room["avatars"] == AVATARS, "avatars at the end: %d" % room["avatars"])

    # Memory and the tick.
    samples = sampler.samples
    # Against the warm-up's high-water mark, not its last sample: at some 45 MB a slow reader's
    # backlog and a worker's arena move RSS by a few MB either way, and a leak must show as
    # growth beyond everything the warm-up already needed.
    # The trees' node pools are left out: their memory follows the adaptive budget (a quicker
    # tick buys larger trees, up to the room's bound on tree nodes), which may rise after the
    # warm-up; /metrics tells what they hold. A leak shows in the rest.
    warm_peak = max(rest_kb(s) for s in samples if s["t"] <= warm["t"])
    growth = (rest_kb(end) - warm_peak) / warm_peak
    check(growth < RSS_GROWTH_LIMIT,
          "RSS less the trees' pools grew %.1f %% past the warm-up's peak (%.1f -> %.1f MB)" %
          (100 * growth, warm_peak / 1024.0, rest_kb(end) / 1024.0))
    check(not sampler.errors, "/metrics did not answer: %s" % sampler.errors[:3])
    stalls = [(round(a["t"]), round(b["t"])) for a, b in zip(samples, samples[1:])
              if b["t"] - a["t"] >= 1.0 and ticks(b["m"]) <= ticks(a["m"])]
    check(not stalls, "the tick stalled in %s" % stalls)

    phases = phase_figures(samples)
    report = {
        "format": "feint-soak-report",
        "minutes": args.minutes,
        "warm_up_s": round(warm["t"], 1),
        "avatars": AVATARS,
        "bot_processes": {b.name: {"connections": b.connections, "killed": b.killed}
                          for b in bots.all},
        "rss_mb": {"start": round(samples[0]["rss_kb"] / 1024.0, 1),
                   "after_start_up": round(started["rss_kb"] / 1024.0, 1),
                   "warm": round(warm["rss_kb"] / 1024.0, 1),
                   "end": round(end["rss_kb"] / 1024.0, 1),
                   "trees_warm": round(tree_kb(warm) / 1024.0, 1),
                   "trees_end": round(tree_kb(end) / 1024.0, 1),
                   "without_trees_warm_up_peak": round(warm_peak / 1024.0, 1),
                   "without_trees_end": round(rest_kb(end) / 1024.0, 1),
                   "max": round(max(s["rss_kb"] for s in samples) / 1024.0, 1),
                   "growth_past_warm_up_peak_pct": round(100 * growth, 2)},
        "tick_by_phase": phases,
        "server_summary": None if room is None else {
            k: room[k] for k in ("ticks", "time_s", "tick_p50_ms", "tick_p99_ms", "plan_p99_ms",
                                 "world_p99_ms", "min_budget_scale", "fire_requested",
                                 "fire_accepted", "fire_rejected", "rockets_launched",
                                 "rockets_ended", "player_rockets_ended", "rockets_in_flight",
                                 "player_rockets_in_flight")},
        "wall_s": round(time.monotonic() - start, 1),
        "sigterm": {"exit_code": code, "seconds": round(took, 3)},
        "ledger": ledger,
        "bots_lost_at_exit": bots_lost,
        "faults_expected": ctx["expected"],
        "faults_counted": {k: metrics.fault(end["m"], k) for k in ctx["expected"]},
        "connections_opened": metrics.value(end["m"], "feint_connections_opened_total"),
        "slow_skipped": metrics.value(end["m"], 'feint_slow_client_total{action="skipped"}'),
        "rounds": round_records,
        "bots": {n: {k: r[k] for k in ("connections", "connections_by_mode", "connects",
                                        "disconnects", "close_codes", "protocol_errors",
                                        "accepted", "hit", "obstacle", "expired", "lost",
                                        "unseen", "rtt_ms", "max_event_gap_ms")}
                 for n, r in reports.items()},
        "over_time": over_time(samples, max(period_s, total_s / 30.0)),
        "samples": [{"t_s": round(x["t"], 2), "phase": x["phase"], "rss_kb": x["rss_kb"],
                     "ticks": ticks(x["m"]), "clients": metrics.value(x["m"], "feint_clients")}
                    for x in samples],
        "failures": list(failures),
    }
    with open(os.path.join(out_dir, "soak-report.json"), "w") as f:
        json.dump(report, f, indent=1)
    print_summary(report)
    if failures:
        log("FAILED: %d checks (report: %s)" % (len(failures), out_dir))
        sys.exit(1)
    log("PASS (report: %s)" % os.path.join(out_dir, "soak-report.json"))


def print_summary(r):
    print("%6s %-16s %8s %8s %9s %9s %7s %6s" % ("t_s", "phase", "rss_MB", "ticks/s",
                                                "p50_ms", "p99_ms", "clients", "cpu"))
    for row in r["over_time"]:
        print("%6d %-16s %8.1f %8.1f %9s %9s %7d %6.2f" % (
            row["t_s"], row["phase"], row["rss_mb"], row["ticks_per_s"], row["tick_p50_ms"],
            row["tick_p99_ms"], row["clients"], row["server_cpu"]))
    print("RSS MB:", json.dumps(r["rss_mb"]))
    print("tick by phase:", json.dumps(r["tick_by_phase"]))
    print("ledger:", json.dumps({k: r["ledger"][k] for k in (
        "launched", "player_launched", "ended", "in_flight", "zero_outcomes", "two_outcomes",
        "outcome_without_launch", "resyncs", "close_code")}))
    print("server:", json.dumps(r["server_summary"]))
    print("faults injected:", json.dumps(r["faults_expected"]), "counted:",
          json.dumps(r["faults_counted"]))
    print("SIGTERM:", json.dumps(r["sigterm"]))


if __name__ == "__main__":
    main()
