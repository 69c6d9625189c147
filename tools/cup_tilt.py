#!/usr/bin/env python3
"""Summarises Drinking traces: how far the cup tilts and when the water reaches the mouth.

Reads the JSON lines of `distill_pipeline trace RUN --policy NAME --seed S` or of
`assistive_sim_rollout --task drinking ... --trace` (files or stdin) and prints one line per
episode: the largest tilt of the cup from upright, the tilt when the first particle reached the
mouth (- if none did), the last step's tilt, how far the Jaco's joint 6 (the wrist hinge that
tilts the cup; limits 1.134-5.149 rad) is then from its nearer limit, and the counters. The tilt comes from the observation:
its entries 3-6 are the cup's orientation (x, y, z, w) in the robot's base frame, whose z axis is
vertical, and the cup's axis (bottom to rim) is the tool frame's +y (drinking.py's cup frame).

Usage: tools/cup_tilt.py TRACE.jsonl... (or - for stdin)
"""
import json
import math
import sys


def rotate(q, v):
    """v rotated by the unit quaternion q = (x, y, z, w)."""
    x, y, z, w = q
    t = (2 * (y * v[2] - z * v[1]), 2 * (z * v[0] - x * v[2]), 2 * (x * v[1] - y * v[0]))
    return (v[0] + w * t[0] + (y * t[2] - z * t[1]),
            v[1] + w * t[1] + (z * t[0] - x * t[2]),
            v[2] + w * t[2] + (x * t[1] - y * t[0]))


def tilt_degrees(observation):
    axis = rotate(observation[3:7], (0.0, 1.0, 0.0))
    return math.degrees(math.acos(max(-1.0, min(1.0, axis[2]))))


JOINT_6_LIMITS = (1.134464, 5.148721)  # rad, the Jaco URDF's


def joint_6_margin(observation):
    """Radians from joint 6 (observation entry 15, wrapped to [-pi, pi]) to its nearer limit."""
    angle = observation[15] % (2 * math.pi)
    return min(angle - JOINT_6_LIMITS[0], JOINT_6_LIMITS[1] - angle)


def summarise(name, steps):
    tilts = [tilt_degrees(s["observation"]) for s in steps]
    first_in_mouth = next((t for s, t in zip(steps, tilts) if s["counters"]["water_in_mouth"] > 0),
                          None)
    counters = ", ".join(f"{k} {v:g}" for k, v in sorted(steps[-1]["counters"].items()))
    print(f"{name}: {len(steps)} steps, max tilt {max(tilts):.0f} deg, first water in the mouth at "
          f"{'-' if first_in_mouth is None else f'{first_in_mouth:.0f} deg'}, final tilt "
          f"{tilts[-1]:.0f} deg, joint 6 {joint_6_margin(steps[-1]['observation']):.2f} rad from a "
          f"limit, success {steps[-1]['success']}; {counters}")


def main(paths):
    if not paths:
        sys.exit(__doc__)
    for path in paths:
        episodes = {}
        with (sys.stdin if path == "-" else open(path)) as lines:
            for line in lines:
                row = json.loads(line)
                if "action" in row and "observation" in row:
                    episodes.setdefault(row.get("episode", 0), []).append(row)
        if not episodes:
            sys.exit(f"{path}: no steps (expected trace lines with action and observation)")
        for episode, steps in sorted(episodes.items()):
            summarise(f"{path} episode {episode}", steps)


if __name__ == "__main__":
    main(sys.argv[1:])
