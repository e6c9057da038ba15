#!/usr/bin/python3
"""Load on `garst serve` over loopback (docs/service.md#load): a mission of FIRES fires and UAVS
UAVs, RATE events/s for SECONDS s (UAV position reports, and a satellite pass of one new fire in
every PASS_EVERY events: 200 by default, one a second at 200/s, so the mission stays about
FIRES fires), while a reader reads the plan every 50 ms. Reports the p50/p99 latency of
posting an event and of reading the plan, and the re-plan lag: from an event's acknowledgement
to the first plan served that was planned from it (planned_seq >= its seq).

usage: service_load.py --garst build/garst [--fires 500] [--uavs 20] [--rate 200] [--seconds 60]

Bounded: at most RATE * SECONDS events, and the run stops SECONDS + 30 s after it began.
"""
import argparse
import http.client
import json
import os
import re
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time


def percentile(values, p):
    if not values:
        return float("nan")
    values = sorted(values)
    return values[min(len(values) - 1, int(p / 100 * len(values)))]


class Client:
    def __init__(self, port, token):
        self.conn = http.client.HTTPConnection("127.0.0.1", port, timeout=30)
        self.conn.connect()
        # http.client sends a request's headers and body in two writes: without TCP_NODELAY the
        # second waits for the server's delayed ACK, and every post would measure that 40 ms.
        self.conn.sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        self.headers = {"Authorization": "Bearer " + token, "Content-Type": "application/json"}

    def call(self, method, path, body=None):
        self.conn.request(method, path, body=body, headers=self.headers)
        r = self.conn.getresponse()
        return r.status, r.read()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--garst", default="build/garst")
    ap.add_argument("--fires", type=int, default=500)
    ap.add_argument("--uavs", type=int, default=20)
    ap.add_argument("--rate", type=float, default=200)
    ap.add_argument("--seconds", type=float, default=60)
    ap.add_argument("--replan-time-limit", type=float, default=2)
    ap.add_argument("--pass-every", type=int, default=200)
    args = ap.parse_args()

    work = tempfile.mkdtemp(prefix="garst-load-")
    scenario = os.path.join(work, "s.json")
    subprocess.run([args.garst, "generate", "--fires", str(args.fires), "--uavs", str(args.uavs),
                    "--seed", "5", "-o", scenario], check=True, capture_output=True)
    db = os.path.join(work, "load.db")
    proc = subprocess.Popen([args.garst, "serve", "--db", db, "--port", "0", "--threads", "8"],
                            stderr=subprocess.PIPE, text=True)
    port = int(re.search(r":(\d+) ", proc.stderr.readline()).group(1))
    threading.Thread(target=lambda: [None for _ in proc.stderr], daemon=True).start()
    token = open(db + ".token").read().strip()
    c = Client(port, token)
    t0 = time.time()
    status, body = c.call("POST", f"/missions?replan_time_limit_s={args.replan_time_limit}",
                          open(scenario).read())
    assert status == 201, body
    mission = json.loads(body)["id"]
    print(f"mission of {args.fires} fires, {args.uavs} UAVs created in {time.time() - t0:.2f} s",
          file=sys.stderr)
    uavs = [u.get("id", f"uav-{i}") for i, u in enumerate(json.load(open(scenario))["uavs"])]
    width = json.load(open(scenario)).get("area", {}).get("width", 1000)

    acked = {}  # seq -> wall time of its acknowledgement
    post_ms, read_ms, plans_seen = [], [], {}
    statuses = {}
    done = threading.Event()
    deadline = time.time() + args.seconds + 30

    def reader():
        r = Client(port, token)
        while not done.is_set() and time.time() < deadline:
            t = time.time()
            status, body = r.call("GET", f"/missions/{mission}/plan")
            read_ms.append((time.time() - t) * 1e3)
            plan = json.loads(body)
            plans_seen.setdefault(plan["version"], (time.time(), plan["planned_seq"]))
            time.sleep(0.05)

    rt = threading.Thread(target=reader, daemon=True)
    rt.start()
    start = time.time()
    total = int(args.rate * args.seconds)
    for k in range(total):
        due = start + k / args.rate
        now = time.time()
        if due > now:
            time.sleep(due - now)
        if now > deadline:
            break
        t_s = round(time.time() - start, 3)
        if k % args.pass_every == args.pass_every - 1:
            event = {"type": "fires_reported", "t_s": t_s,
                     "fires": [{"id": f"pass-{k}", "x": (37 * k) % width, "y": (91 * k) % width,
                                "radius": 3}]}
        else:
            event = {"type": "uav_position", "t_s": t_s, "uav": uavs[k % len(uavs)],
                     "x": (13 * k) % width, "y": (29 * k) % width}
        t = time.time()
        status, body = c.call("POST", f"/missions/{mission}/events", json.dumps(event))
        post_ms.append((time.time() - t) * 1e3)
        statuses[status] = statuses.get(status, 0) + 1
        if status == 201:
            acked[json.loads(body)["seq"]] = time.time()
    sent_for = time.time() - start
    time.sleep(min(10, args.replan_time_limit * 4))
    done.set()
    rt.join(timeout=10)
    proc.send_signal(2)
    proc.wait(timeout=30)

    # Lag of each acknowledged event: the first plan served (seen by the reader) planned from it.
    plans = sorted((seen, planned) for seen, planned in plans_seen.values())
    lags = []
    for seq, t in acked.items():
        first = next((seen for seen, planned in plans if planned >= seq and seen >= t), None)
        if first is not None:
            lags.append(first - t)
    print(f"events: {len(post_ms)} sent in {sent_for:.1f} s ({len(post_ms) / sent_for:.0f}/s), "
          f"answers {statuses}")
    print(f"post event: p50 {percentile(post_ms, 50):.2f} ms, p99 {percentile(post_ms, 99):.2f} ms")
    print(f"read plan:  p50 {percentile(read_ms, 50):.2f} ms, p99 {percentile(read_ms, 99):.2f} ms"
          f" ({len(read_ms)} reads)")
    print(f"re-plan lag: p50 {percentile(lags, 50):.2f} s, p99 {percentile(lags, 99):.2f} s, "
          f"max {max(lags) if lags else float('nan'):.2f} s ({len(lags)} of {len(acked)} events "
          f"reached a plan; {len(plans_seen)} plans)")


if __name__ == "__main__":
    main()
