#!/usr/bin/env python3
"""End-to-end tests of feint-bot against the real feint-server on an ephemeral port.

Usage: bot_integration.py BIN_DIR CASE   (CASE: fire, fire_lead, watch, watch_warps, load,
flood, knockout)
Every wait is on a condition (a line of output, a process exit) with a timeout; no sleeps.
"""
import json
import os
import signal
import subprocess
import sys
import tempfile
import threading
import urllib.parse
import urllib.request


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


class Server:
    """feint-server on --port 0; the URL is read from its first stdout line."""

    def __init__(self, bin_dir, scenario, tmp, extra=()):
        self.summary = os.path.join(tmp, "server-summary.json")
        self.proc = subprocess.Popen(
            [os.path.join(bin_dir, "feint-server"), "--port", "0", "--scenario", scenario,
             "--duration", "170", "--summary", self.summary, *extra],
            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        found = {}

        def read():
            for line in self.proc.stdout:
                # Passed on: a sanitizer report of the server's fails the test (ctest matches it).
                sys.stdout.write("server: " + line)
                if "ws://" in line and "url" not in found:
                    found["url"] = line.split("WebSocket ")[1].strip(" )\n")
                    ready.set()
            ready.set()

        ready = threading.Event()
        threading.Thread(target=read, daemon=True).start()
        if not ready.wait(30) or "url" not in found:
            self.proc.kill()
            fail("server did not print its URL")
        self.url = found["url"]

    def stop(self):
        self.proc.send_signal(signal.SIGINT)
        try:
            code = self.proc.wait(20)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            fail("server did not stop on SIGINT")
        if code != 0:
            fail("server exited with %d" % code)
        with open(self.summary) as f:
            return json.load(f)["rooms"][0]


def bot(bin_dir, mode, url, out, *flags):
    return subprocess.Popen(
        [os.path.join(bin_dir, "feint-bot"), mode, "--url", url, "--out", out, "--progress", "5",
         *flags])


def wait(proc, what, timeout):
    try:
        return proc.wait(timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        fail(what + " did not finish in %d s" % timeout)


def load_report(path):
    with open(path) as f:
        return json.load(f)


def case_fire(bin_dir, tmp, lead=False):
    # Open field, four dodging avatars, no room launchers: only the bot's rockets fly.
    srv = Server(bin_dir, "open_field_dodge", tmp)
    out = os.path.join(tmp, "fire.json")
    extra = ["--lead"] if lead else []
    # 20 s: fires are paced on the server's clock, which a sanitizer build's slower ticks hold
    # back (about 1.7 accepted a second in release, 1.2 under ThreadSanitizer).
    code = wait(bot(bin_dir, "fire", srv.url, out, "--room", "open_field_dodge", "--duration",
                    "20", "--dist", "20", "--pitch", "0", "--seed", "3", *extra), "fire bot", 60)
    room = srv.stop()
    r = load_report(out)
    print(json.dumps({k: r[k] for k in ("requested", "accepted", "rejected", "hit", "obstacle",
                                        "expired", "lost", "hit_rate", "hit_rate_ci95",
                                        "rtt_ms", "event_latency_ms", "fire_to_launch_ms")},
                     indent=1))
    print("server:", json.dumps({k: room[k] for k in ("fire_requested", "fire_accepted",
                                                       "fire_rejected", "player_rockets_ended")}))
    if code != 0:
        fail("fire bot exited with %d: %s" % (code, r["failures"]))
    if r["rocket"]["lead"] != lead:
        fail("the report says lead=%s, asked %s" % (r["rocket"]["lead"], lead))
    if r["protocol_errors"] != 0 or r["lost"] != 0 or r["unseen"] != 0:
        fail("protocol errors, lost or unseen outcomes")
    if r["requested"] != room["fire_requested"] or r["accepted"] != room["fire_accepted"]:
        fail("fire counts differ from the server's")
    if r["rejected"] != room["fire_rejected"]:
        fail("rejections differ from the server's")
    ended = room["player_rockets_ended"]
    for how in ("hit", "obstacle", "expired"):
        if r[how] != ended.get(how, 0):
            fail("%s: bot %d, server %d" % (how, r[how], ended.get(how, 0)))
    # Every accepted rocket has exactly one outcome (duplicates are protocol errors).
    if r["hit"] + r["obstacle"] + r["expired"] != r["accepted"]:
        fail("outcomes do not add up to the accepted rockets")
    if r["accepted"] < 20:
        fail("too few rockets to judge (%d)" % r["accepted"])
    # Every accepted rocket's launch was timed from its fire, and none came before it was sent.
    latency = r["fire_to_launch_ms"]
    if latency["n"] != r["accepted"]:
        fail("fire to launch timed for %d rockets of %d" % (latency["n"], r["accepted"]))
    if not 0.0 < latency["p50"] <= latency["p99"] <= latency["max"]:
        fail("fire to launch figures out of order: %s" % latency)
    # Band: aimed at the chest where the avatar is at launch, the rocket hits unless the avatar
    # moves; at 20 m and 20 m/s the avatars have 1 s to react. Some must hit (else the aim is
    # wrong) and some must miss (else nobody dodges): 1 <= hits <= 90 % of the outcomes.
    outcomes = r["hit"] + r["obstacle"] + r["expired"]
    if not (r["hit"] >= 1 and r["hit"] <= 0.9 * outcomes):
        fail("hit rate %.3f outside the band" % r["hit_rate"])
    print("PASS")


def case_watch(bin_dir, tmp, graph="thesis"):
    srv = Server(bin_dir, "arena_crowd", tmp, ("--motion-graph", graph))
    if graph == "warps":
        # What the avatars play, warped variants and all, as the bot's mirror fetches it.
        host = urllib.parse.urlsplit(srv.url).netloc
        with urllib.request.urlopen("http://%s/motions/graph.json" % host, timeout=10) as f:
            clips = json.load(f)["clips"]
        if len(clips) <= 22 or not any("(stride 115%)" in c["name"] for c in clips):
            fail("graph.json does not hold the warped variants (%d clips)" % len(clips))
    out = os.path.join(tmp, "watch.json")
    code = wait(bot(bin_dir, "watch", srv.url, out, "--duration", "12", "--pose-hz", "10",
                    "--pose-tolerance", "0.02"), "watch bot", 60)
    warped = 0
    if graph == "warps":
        host = urllib.parse.urlsplit(srv.url).netloc
        with urllib.request.urlopen("http://%s/metrics" % host, timeout=10) as f:
            for line in f.read().decode().splitlines():
                if line.startswith("feint_warped_clips_total{"):
                    warped += float(line.rsplit(" ", 1)[1])
        print("warped clips started: %d" % warped)
    srv.stop()
    r = load_report(out)
    print(json.dumps(r["pose_check"], indent=1))
    if code != 0:
        fail("watch bot exited with %d: %s" % (code, r["failures"]))
    pc = r["pose_check"]
    if pc["failures"] != 0 or pc["checks"] < 12 * 50:
        fail("pose checks: %d failures of %d" % (pc["failures"], pc["checks"]))
    # Protocol 7's predicted pose frames: an unbroken chain, and the byte goal (a work counter).
    if pc["breaks"] != 0 or not 0 < pc["bytes_per_avatar"] <= 32:
        fail("predicted pose frames: %d breaks, %.1f bytes an avatar" %
             (pc["breaks"], pc["bytes_per_avatar"]))
    if graph == "warps" and warped == 0:
        fail("no avatar played a warped clip")
    print("PASS")


def case_load(bin_dir, tmp):
    srv = Server(bin_dir, "arena_crowd", tmp)
    out = os.path.join(tmp, "load.json")
    # The drain waits (up to 30 s) until each shooter has read the stream past its rockets'
    # ends: a sanitizer build reads 200 connections seconds late.
    code = wait(bot(bin_dir, "load", srv.url, out, "--connections", "200", "--ramp", "4",
                    "--duration", "20", "--drain-max", "30",
                    "--mix", "watch:0.8,fire:0.05,aim:0.05,pilot:0.1"),
                "load bot", 90)
    room = srv.stop()
    r = load_report(out)
    print(json.dumps({k: r[k] for k in ("connections", "connections_by_mode", "connects",
                                        "disconnects", "protocol_errors", "rtt_ms",
                                        "event_latency_ms", "per_connection", "server")},
                     indent=1))
    print("server tick p50/p99 ms: %.2f / %.2f" % (room["tick_p50_ms"], room["tick_p99_ms"]))
    if code != 0:
        fail("load bot exited with %d: %s" % (code, r["failures"]))
    if r["connects"] != 200 or r["disconnects"] != 0 or r["protocol_errors"] != 0:
        fail("connects %d, disconnects %d, protocol errors %d" %
             (r["connects"], r["disconnects"], r["protocol_errors"]))
    if not room["tick_p99_ms"] > 0:
        fail("no tick p99 in the server summary")
    print("PASS")


def case_flood(bin_dir, tmp):
    srv = Server(bin_dir, "open_field_dodge", tmp)
    polite_out = os.path.join(tmp, "polite.json")
    flood_out = os.path.join(tmp, "flood.json")
    # 10 s of 10 Hz poses on the server's clock (slower in a sanitizer build): 60 frames at
    # least, and no gap over 2 s while the flood is refused.
    polite = bot(bin_dir, "watch", srv.url, polite_out, "--room", "open_field_dodge",
                 "--duration", "10", "--pose-hz", "10")
    flood = bot(bin_dir, "watch", srv.url, flood_out, "--room", "open_field_dodge",
                "--duration", "6", "--unsafe-flood", "--pose-hz", "0")
    flood_code = wait(flood, "flood bot", 40)
    polite_code = wait(polite, "polite bot", 40)
    srv.stop()
    f = load_report(flood_out)
    p = load_report(polite_out)
    print("flood:", json.dumps({k: f[k] for k in ("server_errors", "close_codes", "disconnects")}))
    print("polite:", json.dumps({k: p[k] for k in ("protocol_errors", "disconnects",
                                                   "max_event_gap_ms", "pose_check")}))
    if flood_code == 0 or f["server_errors"].get("rate_limited", 0) < 1:
        fail("the flooding bot was not rate-limited")
    if f["close_codes"].get("1008", 0) != 1:
        fail("the flooding bot was not closed with 1008")
    if polite_code != 0 or p["protocol_errors"] != 0 or p["disconnects"] != 0:
        fail("the polite bot saw errors or was disconnected")
    if p["pose_check"]["frames"] < 60 or p["max_event_gap_ms"] > 2000:
        fail("the polite bot stopped receiving")
    print("PASS")


def case_knockout(bin_dir, tmp):
    # One hit knocks an avatar out (health 10, a hit takes 10); it lies 1.5 s and stands again.
    # A watcher checks the poses through the collapses and respawns; the shooter counts its
    # knockouts, and both agree with the server.
    room_file = os.path.join(tmp, "knockout_field.json")
    with open(room_file, "w") as f:
        json.dump({"format": "feint-room", "version": 1, "name": "knockout_field",
                   "scene": "open_field", "tick_hz": 60,
                   "avatars": {"count": 4, "spacing_m": 4.0, "health": 10},
                   "launcher": {"enabled": False},
                   "budget": {"nodes_per_tick": 120, "adaptive": True},
                   "fire": {"min_interval_s": 0.1, "max_alive_per_shooter": 5,
                            "speed_mps": 20, "lifetime_s": 4, "origin_tolerance_m": 1.0},
                   "game": {"respawn_s": 1.5, "round_s": 6}}, f)
    srv = Server(bin_dir, room_file, tmp)
    watch_out = os.path.join(tmp, "watch.json")
    fire_out = os.path.join(tmp, "fire.json")
    watch = bot(bin_dir, "watch", srv.url, watch_out, "--room", "knockout_field", "--duration",
                "16", "--pose-hz", "10", "--pose-tolerance", "0.02")
    fire = bot(bin_dir, "fire", srv.url, fire_out, "--room", "knockout_field", "--duration",
               "14", "--dist", "8", "--pitch", "0", "--seed", "5")
    fire_code = wait(fire, "fire bot", 90)
    watch_code = wait(watch, "watch bot", 90)
    room = srv.stop()
    f, w = load_report(fire_out), load_report(watch_out)
    print("fire:", json.dumps({k: f[k] for k in ("accepted", "hit", "knockouts",
                                                 "knockouts_seen", "respawns_seen")}))
    print("watch:", json.dumps({k: w[k] for k in ("knockouts_seen", "respawns_seen",
                                                  "pose_check", "protocol_errors")}))
    print("server:", json.dumps({k: room[k] for k in ("knockouts", "respawns")}))
    if fire_code != 0 or watch_code != 0:
        fail("bots exited with %d and %d: %s %s" % (fire_code, watch_code, f["failures"],
                                                     w["failures"]))
    if f["knockouts"] < 1 or f["knockouts"] != room["knockouts"]:
        fail("the shooter's knockouts (%d) are not the server's (%d)" %
             (f["knockouts"], room["knockouts"]))
    if f["knockouts"] > f["hit"]:
        fail("more knockouts than hits")
    if room["respawns"] < 1 or w["respawns_seen"] < 1 or w["knockouts_seen"] < 1:
        fail("no respawn, or the watcher saw none")
    if w["knockouts_seen"] > room["knockouts"] or w["respawns_seen"] > room["respawns"]:
        fail("the watcher saw more than happened")
    if w["pose_check"]["failures"] != 0 or w["pose_check"]["checks"] < 100:
        fail("pose checks through knockouts: %d failures of %d" %
             (w["pose_check"]["failures"], w["pose_check"]["checks"]))
    print("PASS")


def main():
    if len(sys.argv) != 3:
        fail(__doc__)
    cases = {"fire": case_fire, "fire_lead": lambda b, t: case_fire(b, t, lead=True),
             "watch": case_watch, "watch_warps": lambda b, t: case_watch(b, t, "warps"),
             "load": case_load, "flood": case_flood, "knockout": case_knockout}
    with tempfile.TemporaryDirectory() as tmp:
        cases[sys.argv[2]](sys.argv[1], tmp)


if __name__ == "__main__":
    main()
