#!/usr/bin/python3
"""`garst serve` end to end, over loopback only (docs/service.md).

Runs every `sh` block of docs/service.md in order against a fresh service and checks the answers
the page shows; then the token, the body limit, the errors (the CLI's one line), and SIGKILL at
random moments while a client posts events: after each restart every acknowledged event must be in
the log and the latest plan must be the one served before the kill. Every loop is bounded.

usage: test_service.py GARST SOURCE_DIR WORK_DIR
"""
import json
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request

GARST, SOURCE, WORK = (os.path.abspath(a) for a in sys.argv[1:4])
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAIL:", what, file=sys.stderr)


class Service:
    """One `garst serve` process on a free port of 127.0.0.1."""

    def __init__(self, db, port=0, extra=()):
        self.log = open(db + ".log", "a")
        self.proc = subprocess.Popen([GARST, "serve", "--db", db, "--port", str(port), *extra],
                                     stderr=subprocess.PIPE, text=True)
        line = self.proc.stderr.readline()  # "serve: listening on http://127.0.0.1:PORT (...)"
        m = re.search(r"http://127\.0\.0\.1:(\d+)", line)
        if not m:
            raise RuntimeError("garst serve did not start: " + line + self.proc.stderr.read())
        self.port = int(m.group(1))
        self.url = f"http://127.0.0.1:{self.port}"
        self.token = open(db + ".token").read().strip()
        threading.Thread(target=self._drain, daemon=True).start()

    def _drain(self):
        for line in self.proc.stderr:
            self.log.write(line)

    def request(self, method, path, body=None, token=True, timeout=30,
                content_type="application/json"):
        """(status, text) of one request."""
        data = body.encode() if isinstance(body, str) else body
        req = urllib.request.Request(self.url + path, data=data, method=method)
        if token:
            req.add_header("Authorization", "Bearer " + (self.token if token is True else token))
        if data is not None:
            req.add_header("Content-Type", content_type)
        try:
            with urllib.request.urlopen(req, timeout=timeout) as r:
                return r.status, r.read().decode()
        except urllib.error.HTTPError as e:
            return e.code, e.read().decode()

    def json(self, method, path, body=None):
        status, text = self.request(method, path, body)
        return status, json.loads(text)

    def kill(self):
        self.proc.send_signal(signal.SIGKILL)
        self.proc.wait(timeout=10)

    def stop(self):
        self.proc.send_signal(signal.SIGINT)
        try:
            self.proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            self.kill()
            check(False, "garst serve did not stop within 20 s of SIGINT")
        return self.proc.returncode


def doc_blocks():
    """(shell text, expected answers or None) for each sh block of docs/service.md, in order."""
    text = open(os.path.join(SOURCE, "docs", "service.md"), encoding="utf-8").read()
    blocks = re.findall(r"```(sh|json)\n(.*?)```", text, re.S)
    out = []
    for kind, body in blocks:
        if kind == "sh":
            out.append([body, None])
        elif out and out[-1][1] is None:
            out[-1][1] = [json.loads(line) for line in body.splitlines() if line.strip()]
    return out


def run_docs(service, folder):
    os.makedirs(folder, exist_ok=True)
    for name in ("data", "build"):
        link = os.path.join(folder, name)
        if not os.path.exists(link):
            os.symlink(os.path.join(SOURCE, name) if name == "data" else os.path.dirname(GARST), link)
    env = dict(os.environ, GARST=service.url, TOKEN=service.token)
    blocks = doc_blocks()
    check(len(blocks) >= 6, f"docs/service.md has {len(blocks)} sh blocks, expected at least 6")
    for shell, expected in blocks:
        if shell.startswith("export GARST="):
            continue  # the variables, set here for the test's own service
        r = subprocess.run(["bash", "-e", "-o", "pipefail", "-c", shell], cwd=folder, env=env,
                           capture_output=True, text=True, timeout=60)
        check(r.returncode == 0, f"docs block failed ({r.returncode}): {shell.strip()}\n{r.stderr}")
        if expected is None:
            continue
        got = [json.loads(line) for line in r.stdout.splitlines() if line.strip()]
        check(got == expected, f"docs block {shell.strip()!r} answered {got}, docs say {expected}")
    # What the blocks made: a replan from the served state plans the fires still burning.
    plan = json.load(open(os.path.join(folder, "replan.json")))
    state = json.load(open(os.path.join(folder, "state.json")))
    burning = sum(f["status"] == "burning" for f in state["fires"])
    check(sum(len(r) for r in plan["routes"]) <= burning and burning > 0,
          f"replan of the served state routes {plan['routes']} for {burning} burning fires")
    check("spot-1" in state["scenario"]["fires"][-1].get("id", ""),
          "the served state lacks the reported fire spot-1")
    check(state["uavs"][1]["status"] == "lost", "uav-1 is not lost in the served state")
    # The map mission: one loiter per fire of the plan in force, which names the spot reported
    # by lon/lat; the WPL has home plus one line per item.
    check(json.load(open(os.path.join(folder, "qgc.json")))["uavs"][0]["plan"]["fileType"] == "Plan",
          "the docs' qgc.json is no QGroundControl plan")
    # Once a plan has seen the event, the export is that plan: a loiter per task it flies.
    deadline = time.time() + 30
    while time.time() < deadline:
        _, plan = service.json("GET", "/missions/m2/plan")
        if plan["adopted_seq"] == 1:
            break
        time.sleep(0.1)
    _, qgc = service.json("GET", "/missions/m2/qgc?altitude_m=40")
    flown = [t for t in plan["schedule"] if t["uav"] == 0 and t["feasible"]]
    check(len(qgc["uavs"]) == 1, f"the map mission exports {len(qgc['uavs'])} UAVs, not 1")
    items = qgc["uavs"][0]["plan"]["mission"]["items"]
    loiters = [i for i in items if i["command"] == 19]
    check([l["params"][0] for l in loiters] == [t["quench_s"] for t in flown],
          f"loiters {[l['params'][0] for l in loiters]} are not the plan's quenches {flown}")
    check(all(i["Altitude"] == 40 for i in items if i["command"] in (16, 19)),
          "altitude_m=40 is not the items' altitude")
    wpl = qgc["uavs"][0]["wpl"].splitlines()
    check(wpl[0] == "QGC WPL 110" and len(wpl) == len(items) + 2, f"WPL of {len(wpl)} lines")
    _, m2 = service.json("GET", "/missions/m2/state")
    spot = m2["scenario"]["fires"][-1]
    check(spot.get("id") == "spot", "the spot reported by lon/lat is not the mission's last fire")


def run_access(service, folder):
    status, _ = service.request("GET", "/missions", token=None)
    check(status == 401, f"GET /missions without a token answered {status}")
    status, _ = service.request("GET", "/missions", token="x" * 64)
    check(status == 401, f"GET /missions with a wrong token answered {status}")
    status, page = service.request("GET", "/", token=None)
    check(status == 200 and "<html" in page, f"GET / without a token answered {status}")
    status, _ = service.request("POST", "/missions/m1/events", body="x" * (33 << 20))
    check(status == 413, f"a 33 MiB body answered {status}")
    status, answer = service.request("POST", "/missions/m1/events", body="{}",
                                     content_type="application/x-www-form-urlencoded")
    check(status == 415 and "Content-Type: application/json" in answer,
          f"a form-encoded body answered {status} {answer}")
    second = subprocess.run([GARST, "serve", "--db", os.path.join(folder, "second.db"), "--port",
                             str(service.port)], capture_output=True, text=True, timeout=30)
    check(second.returncode == 2 and "cannot listen on 127.0.0.1:" in second.stderr,
          f"a second service on the same port exited {second.returncode}: {second.stderr}")
    status, _ = service.request("GET", "/missions/m99/plan")
    check(status == 404, f"an unknown mission answered {status}")

    # A bad scenario gets the CLI's one line, its file name replaced by "scenario".
    doc = json.load(open(os.path.join(SOURCE, "data", "paper-n15.json")))
    doc["fires"][0]["radius"] = -5
    bad = os.path.join(folder, "bad.json")
    json.dump(doc, open(bad, "w"))
    cli = subprocess.run([GARST, "solve", bad, "-o", os.path.join(folder, "x.json")],
                         capture_output=True, text=True, timeout=60)
    check(cli.returncode == 2, f"garst solve of a bad scenario exited {cli.returncode}")
    cli_message = cli.stderr.strip().splitlines()[-1].split(bad + ": ", 1)[-1]
    status, answer = service.json("POST", "/missions", json.dumps(doc))
    check(status == 400 and answer["error"] == "scenario: " + cli_message,
          f"a bad scenario answered {status} {answer}; the CLI says {cli_message!r}")
    for body, what in [("{", "scenario: "), ('{"type": "meteor", "t_s": 1}', "event: type must be"),
                       ('{"type": "uav_lost", "t_s": 99, "uav": "nobody"}', "event: uav is not")]:
        path = "/missions" if what.startswith("scenario") else "/missions/m1/events"
        status, answer = service.json("POST", path, body)
        check(status == 400 and answer["error"].startswith(what), f"{body} answered {status} {answer}")
    status, events = service.json("GET", "/missions/m1/events")
    check(len(events["events"]) == 2, f"refused events were logged: {events}")


def run_crews(service):
    """crews=true: the mission's plans put two UAVs on the fire one cannot take alone, and a
    solver without crews is refused at once."""
    scenario = {"speed": 10, "quench_rate": 20, "spread_rate": 0.07,
                "uavs": [{"x": 0, "y": 0, "id": "north"}, {"x": -600, "y": 0, "id": "south"}],
                "fires": [{"x": 200, "y": 0, "radius": 60, "id": "big"},
                          {"x": 0, "y": 300, "radius": 5, "id": "small"}]}
    status, answer = service.json("POST", "/missions?crews=true&replan_evaluations=5000",
                                  json.dumps(scenario))
    check(status == 201, f"a mission with crews answered {status} {answer}")
    mission = answer["id"]
    for _ in range(100):  # bounded: the background plan takes well under a second
        status, plan = service.json("GET", f"/missions/{mission}/plan")
        if plan.get("version", 0) >= 2:
            break
        time.sleep(0.1)
    check(plan.get("version", 0) >= 2, f"no background plan with crews: {plan}")
    check(all(0 in route for route in plan["routes"]) and plan["metrics"]["infeasible"] == 0,
          f"the plan with crews does not put both UAVs on the big fire: {plan['routes']}")
    status, answer = service.json("POST", "/missions?crews=true&solver=cbba", json.dumps(scenario))
    check(status == 400 and answer["error"].startswith("options: crews is true, but solver cbba"),
          f"cbba with crews answered {status} {answer}")


def run_kills(folder, kills=15, seconds_between=(0.2, 0.7)):
    """SIGKILL during a stream of events; count what is lost (must be 0)."""
    db = os.path.join(folder, "kill.db")
    service = Service(db)
    status, answer = service.json("POST", "/missions?replan_time_limit_s=0.2&seed=3",
                                  open(os.path.join(SOURCE, "data", "paper-n15.json")).read())
    check(status == 201, f"creating the kill test's mission answered {status} {answer}")
    mission = answer["id"]
    acked = {}  # seq -> event
    lock = threading.Lock()
    state = {"service": service, "t": 0, "stop": False, "k": 0}

    def client():
        while not state["stop"]:
            with lock:
                s = state["service"]
                state["k"] += 1
                state["t"] += 1
                k, t = state["k"], state["t"]
            event = {"type": "fires_reported", "t_s": t,
                     "fires": [{"id": f"k{k}", "x": 100 + 7 * k % 800, "y": 100 + 13 * k % 800,
                                "radius": 3}]}
            try:
                status, text = s.request("POST", f"/missions/{mission}/events", json.dumps(event),
                                         timeout=10)
            except (urllib.error.URLError, ConnectionError, OSError):
                time.sleep(0.02)
                continue
            if status == 201:
                with lock:
                    acked[json.loads(text)["seq"]] = event

    thread = threading.Thread(target=client, daemon=True)
    thread.start()
    rng = random.Random(7)
    lost = changed = 0
    for _ in range(kills):
        time.sleep(rng.uniform(*seconds_between))
        try:
            _, before = state["service"].request("GET", f"/missions/{mission}/plan", timeout=10)
        except OSError:
            before = None
        state["service"].kill()
        with lock:
            state["service"] = Service(db)
        s = state["service"]
        with lock:  # what was acknowledged before the log is read (the client goes on posting)
            acknowledged = dict(acked)
        _, log = s.json("GET", f"/missions/{mission}/events")
        logged = {e["seq"]: e["event"] for e in log["events"]}
        lost += sum(1 for seq, e in acknowledged.items() if logged.get(seq) != e)
        seqs = sorted(logged)
        check(seqs == list(range(1, len(seqs) + 1)), "the event log has gaps after a restart")
        if before:
            _, after = s.request("GET", f"/missions/{mission}/plan")
            b, a = json.loads(before), json.loads(after)
            if a["version"] == b["version"]:
                changed += a != b
            check(a["version"] >= b["version"],
                  f"plan version went back from {b['version']} to {a['version']} after a kill")
    state["stop"] = True
    thread.join(timeout=30)
    print(f"kill test: {kills} kills, {len(acked)} acknowledged events, {lost} lost, "
          f"{changed} plans changed", file=sys.stderr)
    check(len(acked) >= kills, f"only {len(acked)} events were acknowledged")
    check(lost == 0, f"{lost} acknowledged events lost to SIGKILL")
    check(changed == 0, f"{changed} plans served before a kill differ after it")
    # The planner catches up after the last restart: a plan that has seen every event.
    deadline = time.time() + 30
    while time.time() < deadline:
        _, plan = state["service"].json("GET", f"/missions/{mission}/plan")
        _, log = state["service"].json("GET", f"/missions/{mission}/events")
        if plan["adopted_seq"] == len(log["events"]):
            break
        time.sleep(0.2)
    check(plan["adopted_seq"] == len(log["events"]),
          f"the plan never caught up with the events: {plan['adopted_seq']} of {len(log['events'])}")
    reported = {f["id"] for f in json.loads(state["service"].request(
        "GET", f"/missions/{mission}/state")[1])["scenario"]["fires"] if "id" in f}
    check(all(e["fires"][0]["id"] in reported for e in logged.values()),
          "a logged fire is missing from the mission's state")
    check(state["service"].stop() == 0, "garst serve did not exit 0 on SIGINT")


def main():
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    folder = os.path.join(WORK, "docs")
    service = Service(os.path.join(WORK, "missions.db"))
    try:
        run_docs(service, folder)
        run_access(service, folder)
        run_crews(service)
    finally:
        check(service.stop() == 0, "garst serve did not exit 0 on SIGINT")
    mode = os.stat(os.path.join(WORK, "missions.db.token")).st_mode & 0o777
    check(mode == 0o600, f"the token file's mode is {oct(mode)}, not 0600")
    run_kills(WORK)
    if failures:
        print(f"{len(failures)} failure(s)", file=sys.stderr)
        return 1
    print("service: all checks passed", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
