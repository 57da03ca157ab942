#!/usr/bin/env python3
"""events_test.py LGT SCENARIOS_DIR OUT: scripted events (lgt run --events, docs/formats.md).

1. A hard brake on the straight road (one lane, a car every 10 s at 20 m/s): cv.5 brakes at
   7.5 m/s^2 to a stop at t = 80 s, stands 10 s and is given back to SUMO. The constant-
   velocity forecasts around it are exact before (MR6 0), degrade while it brakes, stands
   and starts again, and recover once it (and the car that queued behind it) drive at
   constant speed again. Expected recovery, from the physics of the scenario: 20/7.5 =
   2.7 s to stop + 10 s standing + 20/2.6 = 7.7 s back to 20 m/s = 20.4 s for cv.5, the
   follower a few seconds later; the test allows 15-32 s.
2. The same run twice gives the same events section (determinism); --snapshot-events 1
   pictures the braking car's own forecast at the tick the brake starts, and nothing else,
   in a pipelined and in a serial (driving) loop alike.
3. The bundled example for the default scenario runs (brake, lane closure, signals off).
4. Bad events files: exit 2 and one line naming file:line and the id or key.
"""
import json
import os
import shutil
import subprocess
import sys

lgt, scn, out = sys.argv[1:4]
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
env = dict(os.environ, SUMO_HOME=os.environ.get("SUMO_HOME", "/usr/share/sumo"))


def run(args, code=0):
    p = subprocess.run([lgt, *args], env=env, capture_output=True, text=True)
    if p.returncode != code:
        sys.exit(f"FAIL: lgt {' '.join(args)}: exit {p.returncode}, expected {code}\n"
                 f"{p.stdout}\n{p.stderr}")
    return p


def write(name, text):
    path = os.path.join(out, name)
    with open(path, "w") as f:
        f.write(text)
    return path


road = os.path.join(scn, "straight_road", "straight_road.sumocfg")
brake = write("brake.json", json.dumps({"radius_m": 250, "window_s": 30, "events": [
    {"type": "brake", "vehicle": "cv.5", "at_s": 80, "decel_mps2": 7.5, "duration_s": 10}]},
    indent=1))
runs = []
for i in range(2):
    d = os.path.join(out, f"brake{i}")
    pictures = ["--snapshot-events", "1"] if i == 0 else []
    p = run(["run", road, "-p", "cv", "--end", "170", "--events", brake, "-q", "-o", d, *pictures])
    runs.append(json.load(open(os.path.join(d, "metrics.json")))["events"])
ev = runs[0]["list"][0]
print(f"brake: start {ev['start_s']} end {ev['end_s']} before {ev['before']} "
      f"affected {ev['affected']} after {ev['after']} recovery_s {ev['recovery_s']}")
assert ev["fired"], ev
assert abs(ev["start_s"] - 80.0) < 0.15, ev["start_s"]
# Stopped after ~2.7 s, then held 10 s.
assert 12.0 < ev["end_s"] - ev["start_s"] < 14.0, ev["end_s"]
assert ev["before"]["count"] > 5 and ev["before"]["mr6"] == 0.0, ev["before"]
assert ev["affected"]["min_fde6"] > 5.0 * max(ev["before"]["min_fde6"], 0.1), ev["affected"]
assert ev["affected"]["mr6"] > 0.3, ev["affected"]
assert ev["recovery_s"] is not None and 15.0 <= ev["recovery_s"] <= 32.0, ev["recovery_s"]
png = [f for f in os.listdir(os.path.join(out, "brake0", "events")) if f.endswith(".png")]
assert png == ["1-brake_cv_5.png"], png
assert "events (forecasts within 250 m" in p.stdout and "brake cv.5" in p.stdout, p.stdout
assert runs[0] == runs[1], "the same run twice gave different events sections"
shots = sorted(os.listdir(os.path.join(out, "brake0", "snapshots")))
assert shots == ["cv.5_80.0.png", "index.html", "index.json", "index.md"], shots
assert not os.path.exists(os.path.join(out, "brake1", "snapshots"))
# A loop that drives a vehicle runs serially: the picture is taken at the same tick (the
# events act before the forecasts of their state are seen, in both modes).
d = os.path.join(out, "brake-serial")
run(["run", road, "-p", "cv", "--end", "100", "--events", brake, "--drive", "cv.1", "-q",
     "-o", d, "--snapshot-events", "1"])
shots = sorted(f for f in os.listdir(os.path.join(d, "snapshots")) if f.endswith(".png"))
assert shots == ["cv.5_80.0.png"], shots
p = run(["run", road, "-p", "cv", "--end", "20", "--snapshot-events", "2", "-q", "-o",
         os.path.join(out, "no-events")], code=2)
assert "--snapshot-events: pictures at scripted events need --events FILE" in p.stderr, p.stderr

# The bundled example on the default scenario.
default_events = os.path.join(scn, "default", "events.json")
p = run(["run", os.path.join(scn, "default", "default.sumocfg"), "-p", "cv", "--end", "260",
         "--events", default_events, "-q", "-o", os.path.join(out, "default")])
lst = json.load(open(os.path.join(out, "default", "metrics.json")))["events"]["list"]
assert [e["fired"] for e in lst] == [True] * len(lst), lst
assert all(e["affected"]["count"] > 0 for e in lst), [e["affected"] for e in lst]

# Bad files: one line, file:line and what.
bad = {
    "unknown_lane.json": ('{"events": [\n  {"type": "brake", "vehicle": "cv.1", "at_s": 5},\n'
                          '  {"type": "close_lane", "lane": "nope_0", "at_s": 10}\n]}\n',
                          "unknown_lane.json:3: close_lane: unknown lane 'nope_0'"),
    "unknown_edge.json": ('{"events": [\n  {"type": "brake", "vehicle": "cv.1",\n'
                          '   "on_edge": "nowhere"}\n]}\n',
                          "unknown_edge.json:2: brake: unknown edge 'nowhere' (on_edge)"),
    "typo.json": ('{"events": [\n  {"type": "brake", "vehicle": "cv.1", "at_s": 5,\n'
                  '   "decel": 3}\n]}\n',
                  "typo.json:3: key 'events[0].decel': unknown key"),
    "two_triggers.json": ('{"events": [{"type": "surge", "factor": 2, "at_s": 5,\n'
                          ' "on_edge": "road", "vehicle": "cv.1"}]}\n',
                          "two_triggers.json:1: key 'events[0]': give exactly one trigger"),
    "syntax.json": ('{"events": [\n  {"type": "brake",, "vehicle": "cv.1"}\n]}\n',
                    "syntax.json:2: key 'type': JSON syntax error"),
    "range.json": ('{"window_s": 1e9, "events": [{"type": "surge", "factor": 2, "at_s": 5}]}',
                   "range.json:1: key 'window_s': 1000000000.0 is outside (0, 3600]"),
    "type.json": ('{"events": [{"type": "breake", "vehicle": "cv.1", "at_s": 5}]}',
                  "type.json:1: key 'events[0].type': unknown event type 'breake' (did you "
                  "mean 'brake'?)"),
}
for name, (text, want) in bad.items():
    path = write(name, text)
    d = os.path.join(out, "bad-" + name)
    p = run(["run", road, "-p", "cv", "--end", "20", "--events", path, "-q", "-o", d], code=2)
    lines = [l for l in p.stderr.splitlines() if l.strip()]
    assert len(lines) == 1 and want in lines[0], (name, p.stderr)
    assert not os.path.exists(d), f"{name}: a failed run left {d}"
print("events ok")
