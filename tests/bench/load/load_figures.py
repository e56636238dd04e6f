#!/usr/bin/env python3
"""Load figures (not in CI): feint-server with a room, feint-bot load with N connections, and
what it costs: server tick p50/p99 (summary), bandwidth per client (bot report), server CPU
(utime + stime from /proc/PID/stat over the run).

Usage: load_figures.py BIN_DIR [CONNECTIONS ...]   (default: 50 200 500)
"""
import json
import os
import signal
import subprocess
import sys
import tempfile
import threading


def run(bin_dir, connections, tmp):
    summary = os.path.join(tmp, "summary-%d.json" % connections)
    report = os.path.join(tmp, "report-%d.json" % connections)
    srv = subprocess.Popen([os.path.join(bin_dir, "feint-server"), "--port", "0", "--summary",
                            summary], stdout=subprocess.PIPE, text=True)
    url = {}
    ready = threading.Event()

    def read():
        for line in srv.stdout:
            if "ws://" in line:
                url["u"] = line.split("WebSocket ")[1].strip(" )\n")
                ready.set()
        ready.set()

    threading.Thread(target=read, daemon=True).start()
    if not ready.wait(30) or "u" not in url:
        srv.kill()
        sys.exit("server did not start")
    tck = os.sysconf("SC_CLK_TCK")

    def cpu():
        with open("/proc/%d/stat" % srv.pid) as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / tck

    c0 = cpu()
    bot = subprocess.run([os.path.join(bin_dir, "feint-bot"), "load", "--url", url["u"],
                          "--connections", str(connections), "--ramp", "5", "--duration", "30",
                          "--progress", "0", "--out", report])
    c1 = cpu()
    srv.send_signal(signal.SIGINT)
    srv.wait(30)
    room = json.load(open(summary))["rooms"][0]
    r = json.load(open(report))
    return {
        "connections": connections,
        "bot_exit": bot.returncode,
        "connects": r["connects"],
        "disconnects": r["disconnects"],
        "protocol_errors": r["protocol_errors"],
        "avatars": room["avatars"],
        "tick_p50_ms": room["tick_p50_ms"],
        "tick_p99_ms": room["tick_p99_ms"],
        "bytes_per_s_per_client": r["per_connection"]["bytes_per_s"]["mean"],
        "messages_per_s_per_client": r["per_connection"]["messages_per_s"]["mean"],
        "rtt_p99_ms": r["rtt_ms"]["p99"],
        "event_latency_p99_ms": r["event_latency_ms"]["p99"],
        "server_cpu_s_per_s": (c1 - c0) / r["wall_s"],
    }


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    counts = [int(a) for a in sys.argv[2:]] or [50, 200, 500]
    with tempfile.TemporaryDirectory() as tmp:
        for n in counts:
            print(json.dumps(run(sys.argv[1], n, tmp)), flush=True)


if __name__ == "__main__":
    main()
