#!/usr/bin/env python3
"""Writes the whole-command speed scene set (README "Speed", issue 14) into OUT_DIR.

- scenes.csv: 200 two-agent scenes, 10 s sampled every 0.02 s, no meta file (types, roles
  and PoR are inferred): 100 rear-ends into a stopped car, 100 straight crossings, each
  with its own speeds and distances (a fixed-seed generator, so reruns write the same bytes).
- model.yaml: a passenger model of 20 HRT x 5 jerk x 10 deceleration values, fixed timing;
  on these scenes nearly every combination reaches a different first contact (time, speed),
  so no two rollouts share an outcome.
- model1.yaml: the same scenes' one-point model (one rollout per conflict).

Usage: scripts/make_speed_scenes.py OUT_DIR [SCENES_PER_FAMILY]
"""
import math
import os
import random
import sys

DT, DURATION = 0.02, 10.0
STEPS = int(round(DURATION / DT)) + 1
LENGTH, WIDTH = 4.5, 1.8


def fmt(v):
    return repr(round(v, 9) + 0.0)


def rows(scene, aid, states):
    return [f"{scene},{aid},passenger,{fmt(t)},{fmt(x)},{fmt(y)},{fmt(h)},{fmt(v)},"
            f"{fmt(LENGTH)},{fmt(WIDTH)}" for (t, x, y, h, v) in states]


def straight(x0, y0, heading, speed):
    """Constant speed along a straight line."""
    c, s = math.cos(heading), math.sin(heading)
    return [(k * DT, x0 + speed * k * DT * c, y0 + speed * k * DT * s, heading, speed)
            for k in range(STEPS)]


def rear_end(rng, i):
    """A follower at 14-25 m/s that does not brake in its log, 90-160 m behind a stopped car."""
    speed = rng.uniform(14.0, 25.0)
    gap = rng.uniform(90.0, 160.0)
    heading = rng.uniform(-math.pi, math.pi)
    x0, y0 = rng.uniform(-500, 500), rng.uniform(-500, 500)
    c, s = math.cos(heading), math.sin(heading)
    centre = gap + LENGTH
    sid = f"rear_end_{i:03d}"
    return (rows(sid, "lead", straight(x0 + centre * c, y0 + centre * s, heading, 0.0)) +
            rows(sid, "follower", straight(x0, y0, heading, speed)))


def crossing(rng, i):
    """Two cars on straight paths crossing at 80-100 degrees: the initiator creeps across at
    1.2-2 m/s, and the responder (11-18 m/s) reaches it 2.5-3.5 s after it entered the
    responder's lane, while it still blocks the lane."""
    v_r = rng.uniform(11.0, 18.0)
    v_i = rng.uniform(1.2, 2.0)
    angle = math.radians(rng.uniform(80.0, 100.0))
    t_i = rng.uniform(4.5, 6.0)          # initiator's centre reaches the crossing point [s]
    t_entry = t_i - (WIDTH / 2 + LENGTH / 2) / v_i
    t_r = t_entry + rng.uniform(2.5, 3.5)  # responder's centre reaches it [s]
    heading = rng.uniform(-math.pi, math.pi)
    px, py = rng.uniform(-500, 500), rng.uniform(-500, 500)
    hi = heading + angle
    sid = f"crossing_{i:03d}"
    responder = straight(px - v_r * t_r * math.cos(heading), py - v_r * t_r * math.sin(heading),
                         heading, v_r)
    initiator = straight(px - v_i * t_i * math.cos(hi), py - v_i * t_i * math.sin(hi), hi, v_i)
    return rows(sid, "initiator", initiator) + rows(sid, "responder", responder)


def pmf(values):
    probs = [1.0 / len(values)] * len(values)
    probs[-1] = 1.0 - sum(probs[:-1])
    return "{values: [" + ", ".join(fmt(v) for v in values) + "], probs: [" + \
        ", ".join(repr(p) for p in probs) + "]}"


def model(hrt, jerk, decel):
    return ("# Speed-set model (scripts/make_speed_scenes.py): fixed timing, explicit PMFs.\n"
            "responders:\n  passenger:\n    default:\n"
            f"      hrt:   {pmf(hrt)}\n      jerk:  {pmf(jerk)}\n      decel: {pmf(decel)}\n")


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    per_family = int(sys.argv[2]) if len(sys.argv) > 2 else 100
    os.makedirs(out, exist_ok=True)
    rng = random.Random(14)
    lines = []
    for i in range(per_family):
        lines += rear_end(rng, i)
    for i in range(per_family):
        lines += crossing(rng, i)
    with open(os.path.join(out, "scenes.csv"), "w", newline="") as f:
        f.write("scene_id,agent_id,agent_type,t,x,y,heading,speed,length,width\n")
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(out, "model.yaml"), "w") as f:
        f.write(model([0.3 + 0.1 * k for k in range(20)], [3.0, 6.0, 10.0, 15.0, 22.0],
                      [0.6 + 0.3 * k for k in range(10)]))
    with open(os.path.join(out, "model1.yaml"), "w") as f:
        f.write(model([1.0], [10.0], [2.0]))


if __name__ == "__main__":
    main()
