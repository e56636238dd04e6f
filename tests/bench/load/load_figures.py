#!/usr/bin/env python3
"""Load figures (not in CI): feint-server with one room, feint-bot load with N connections of
mixed roles on the same machine, and what it costs: the server's tick p50/p99 (its summary),
bandwidth and event latency per client (the bot's report), the CPU of the server and of the
bots (utime + stime over the run). N = 0 runs the room with no client, for the baseline.

Usage: load_figures.py BIN_DIR [--scenario NAME] [--seconds S] [--ramp S] [CONNECTIONS ...]
       (default: arena_crowd, 30 s, 50 200 500)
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


def run(bin_dir, scenario, seconds, ramp, connections, tmp):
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
        bot = subprocess.run([os.path.join(bin_dir, "feint-bot"), "load", "--url", url["u"],
                              "--room", scenario, "--connections", str(connections), "--ramp",
                              str(ramp), "--duration", str(seconds), "--progress", "0", "--out",
                              report])
        bot_exit = bot.returncode
        r = json.load(open(report))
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
        out.update({
            "bot_exit": bot_exit,
            "bot_cpu_s_per_s": (b1 - b0) / wall,
            "connects": r["connects"],
            "disconnects": r["disconnects"],
            "protocol_errors": r["protocol_errors"],
            "bytes_per_s_per_client": r["per_connection"]["bytes_per_s"]["mean"],
            "messages_per_s_per_client": r["per_connection"]["messages_per_s"]["mean"],
            "rtt_p99_ms": r["rtt_ms"]["p99"],
            "event_latency_p99_ms": r["event_latency_ms"]["p99"],
        })
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("bin_dir")
    parser.add_argument("connections", nargs="*", type=int, default=[50, 200, 500])
    parser.add_argument("--scenario", default="arena_crowd")
    parser.add_argument("--seconds", type=float, default=30.0)
    parser.add_argument("--ramp", type=float, default=5.0)
    a = parser.parse_intermixed_args()
    with tempfile.TemporaryDirectory() as tmp:
        for n in a.connections:
            print(json.dumps(run(a.bin_dir, a.scenario, a.seconds, a.ramp, n, tmp)), flush=True)


if __name__ == "__main__":
    main()
