#!/usr/bin/env python3
"""Load figures (not in CI): feint-server with one room, feint-bot load with N connections of
mixed roles on the same machine, and what it costs: the server's tick p50/p99 (its summary),
bandwidth and event latency per client (the bot's report), the CPU of the server and of the
bots (utime + stime over the run). N = 0 runs the room with no client, for the baseline.
With --bots K the N connections are split over K bot processes (seeds 1..K), whose reports are
merged: counts summed, per-client rates averaged over the connections, p99s the largest of the
processes' (a bound: the p99 of the union is at most that).

Usage: load_figures.py BIN_DIR [--scenario NAME] [--seconds S] [--ramp S] [--bots K]
       [CONNECTIONS ...]  (default: arena_crowd, 30 s, 1 bot process, 50 200 500)
"""
import argparse
import json
import os
import resource
import signal
import subprocess
import sys
import tempfile
import threading
import time


def children_cpu_s():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def merged(reports):
    """One report of several bot processes (see the module's docstring)."""
    def total(key):
        return sum(r[key] for r in reports)

    def per_client(key):
        weights = [r["connects"] for r in reports]
        if sum(weights) == 0:
            return 0.0
        return sum(w * r["per_connection"][key]["mean"]
                   for w, r in zip(weights, reports)) / sum(weights)

    # The mean of each connection's rate over its own time joined counts a late joiner's
    # keyframe over a fraction of a second; the bytes of them all over the run do not.
    connects = total("connects")
    seconds = max(r["duration_s"] for r in reports)
    return {
        "connects": connects,
        "disconnects": total("disconnects"),
        "protocol_errors": total("protocol_errors"),
        "bytes_per_s_per_client": per_client("bytes_per_s"),
        "bytes_per_s_per_client_over_run": (total("bytes_received") / connects / seconds
                                            if connects > 0 and seconds > 0 else 0.0),
        "messages_per_s_per_client": per_client("messages_per_s"),
        "rtt_p99_ms": max(r["rtt_ms"]["p99"] for r in reports),
        "event_latency_p99_ms": max(r["event_latency_ms"]["p99"] for r in reports),
    }


def run(bin_dir, scenario, seconds, ramp, connections, bots, bot_nice, tmp):
    summary = os.path.join(tmp, "summary-%d.json" % connections)
    report = os.path.join(tmp, "report-%d.json" % connections)
    srv = subprocess.Popen([os.path.join(bin_dir, "feint-server"), "--port", "0", "--scenario",
                            scenario, "--summary", summary], stdout=subprocess.PIPE, text=True)
    url = {}
    ready = threading.Event()

    def read():
        for line in srv.stdout:
            if "ws://" in line:
                url["u"] = line.split("WebSocket ")[1].strip(" )\n")
                ready.set()
        ready.set()

    threading.Thread(target=read, daemon=True).start()
    if not ready.wait(60) or "u" not in url:
        srv.kill()
        sys.exit("server did not start")
    tck = os.sysconf("SC_CLK_TCK")

    def server_cpu():
        with open("/proc/%d/stat" % srv.pid) as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / tck

    c0 = server_cpu()
    b0 = children_cpu_s()
    w0 = time.monotonic()
    r = None
    bot_exit = None
    if connections > 0:
        shares = [connections // bots + (1 if k < connections % bots else 0) for k in range(bots)]
        procs = []
        for k, share in enumerate(s for s in shares if s > 0):
            out = "%s.%d" % (report, k)
            procs.append((out, subprocess.Popen(
                [os.path.join(bin_dir, "feint-bot"), "load", "--url", url["u"], "--room",
                 scenario, "--connections", str(share), "--ramp", str(ramp), "--duration",
                 str(seconds), "--seed", str(k + 1), "--name", "load%d-" % k, "--progress", "0",
                 "--out", out], preexec_fn=(lambda: os.nice(bot_nice)) if bot_nice else None)))
        bot_exit = max(p.wait() for _, p in procs)
        r = merged([json.load(open(out)) for out, _ in procs])
    else:
        time.sleep(ramp + seconds)
    wall = time.monotonic() - w0
    c1 = server_cpu()
    b1 = children_cpu_s()
    srv.send_signal(signal.SIGINT)
    srv.wait(60)
    room = json.load(open(summary))["rooms"][0]
    out = {
        "scenario": scenario,
        "connections": connections,
        "avatars": room["avatars"],
        "ticks": room["ticks"],
        "tick_p50_ms": room["tick_p50_ms"],
        "tick_p99_ms": room["tick_p99_ms"],
        "server_cpu_s_per_s": (c1 - c0) / wall,
    }
    if r is not None:
        out.update({"bots": bots, "bot_exit": bot_exit, "bot_cpu_s_per_s": (b1 - b0) / wall})
        out.update(r)
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("bin_dir")
    parser.add_argument("connections", nargs="*", type=int, default=[50, 200, 500])
    parser.add_argument("--scenario", default="arena_crowd")
    parser.add_argument("--seconds", type=float, default=30.0)
    parser.add_argument("--ramp", type=float, default=5.0)
    parser.add_argument("--bots", type=int, default=1,
                        help="bot processes the connections are split over")
    parser.add_argument("--bot-nice", type=int, default=0,
                        help="niceness of the bot processes (19: they take only what the server leaves)")
    a = parser.parse_intermixed_args()
    if a.bots < 1:
        parser.error("--bots must be 1 or more")
    with tempfile.TemporaryDirectory() as tmp:
        for n in a.connections:
            print(json.dumps(run(a.bin_dir, a.scenario, a.seconds, a.ramp, n, a.bots, a.bot_nice, tmp)), flush=True)


if __name__ == "__main__":
    main()
