#!/usr/bin/env python3
"""Writes a crawling key-frame motion for humanoid22 from a handful of gait parameters.

How the built-in crawl (crawl.json) was made: the gait's shape was designed by hand — a trot
on hands and knees, diagonal limbs (left arm + right knee, right arm + left knee) swinging
together half a period apart, each swing lifting its limb (elbow flexion for a hand, hip
abduction for a knee) and moving it forward while the other diagonal pushes back — and the
few numbers below were then tuned by trying candidates in the simulator
(`sensegraph play --motion ... --duration 20`) and keeping the fastest one that neither tips
over nor drags the torso (tune_crawl.py). The result is written as ordinary key-frames (KEYS
per period, cubic interpolation) that the editor can open and change like any other motion.

Usage: make_crawl.py [--name NAME] [--param name=value ...] > crawl.json
The turning crawls: crawl_left.json and crawl_right.json are crawl.json's parameters with
--param hip_yaw_sweep=13 / hip_yaw_sweep=-13 (see docs/motions.md). The older mechanism,
--param turn (a stride asymmetry), barely turns with the back-EMF servos.
"""

import json
import math
import sys

JOINTS = ["neck_yaw", "waist_yaw",
          "l_hip_yaw", "l_hip_roll", "l_hip_pitch", "l_knee_pitch", "l_ankle_pitch", "l_ankle_roll",
          "r_hip_yaw", "r_hip_roll", "r_hip_pitch", "r_knee_pitch", "r_ankle_pitch", "r_ankle_roll",
          "l_shoulder_pitch", "l_shoulder_roll", "l_arm_yaw", "l_elbow_pitch",
          "r_shoulder_pitch", "r_shoulder_roll", "r_arm_yaw", "r_elbow_pitch"]

DEFAULTS = {
    "period": 1.2,        # s
    "keys": 12,           # key-frames per period
    "pitch": 75.0,        # deg: torso pitch of the crawl posture (90 = horizontal)
    "shoulder_swing": 15.0,  # deg amplitude of the arm's fore-aft swing
    "hip_swing": 15.0,    # deg amplitude of the thigh's fore-aft swing
    "elbow_base": -10.0,  # deg
    "elbow_lift": 25.0,   # deg of extra elbow flexion at mid-swing (lifts the hand)
    "knee_offset": 0.0,   # deg added to the knee angle that keeps the shin flat
    "hip_lift": 10.0,     # deg of hip abduction at mid-swing (unloads and lifts the knee)
    "arm_abduction": 5.0, # deg shoulder roll outward (wider, steadier hand base)
    "leg_phase": 0.0,     # fraction of a period the knee lags its diagonal arm
    "lean": 0.0,          # deg of waist yaw toward the stance side
    "ankle": 80.0,        # deg: foot pointed back along the shin
    "turn": 0.0,          # > 0 turns left: the right limbs stride (1 + turn) times, the left (1 - turn)
    # deg: > 0 turns left. Each leg's hip yaw goes from -hip_yaw_sweep to +hip_yaw_sweep while
    # its knee is on the floor (and back during the swing): prone, the hip yaw axis is the
    # body's long axis, so the supporting knee sweeps toward the robot's left and pushes the
    # hips to the right, yawing the body counter-clockwise, every step, with either leg.
    "hip_yaw_sweep": 0.0,
}


def limb_phase(t, period, offset):
    return (t / period + offset) % 1.0


def pose_at(t, p):
    """Joint angles (deg) at time t: swing while the phase is in [0, 0.5), stance after."""
    q = {j: 0.0 for j in JOINTS}
    T = p["period"]
    for side, s in (("l", 1.0), ("r", -1.0)):
        stride = 1.0 - s * p["turn"]
        arm_off = 0.0 if side == "l" else 0.5
        leg_off = (0.5 if side == "l" else 0.0) + p["leg_phase"]
        pa = limb_phase(t, T, arm_off)
        pl = limb_phase(t, T, leg_off)
        arm_c, arm_lift = math.cos(2 * math.pi * pa), max(0.0, math.sin(2 * math.pi * pa))
        leg_c, leg_lift = math.cos(2 * math.pi * pl), max(0.0, math.sin(2 * math.pi * pl))
        q[side + "_shoulder_pitch"] = -p["pitch"] + stride * p["shoulder_swing"] * arm_c
        q[side + "_shoulder_roll"] = s * p["arm_abduction"]
        q[side + "_elbow_pitch"] = p["elbow_base"] - p["elbow_lift"] * arm_lift
        q[side + "_hip_pitch"] = -p["pitch"] + stride * p["hip_swing"] * leg_c
        # the knee compensates the thigh's swing so the shin stays along the floor
        q[side + "_knee_pitch"] = p["pitch"] + p["knee_offset"] - stride * p["hip_swing"] * leg_c
        q[side + "_hip_roll"] = s * p["hip_lift"] * leg_lift
        q[side + "_ankle_pitch"] = p["ankle"]
        # leg_c is -1 at touch-down (phase 0.5) and +1 at lift-off (phase 1). Added to the 0.0
        # already there, so that a zero sweep writes 0.0, not -0.0, as crawl.json has it.
        q[side + "_hip_yaw"] += p["hip_yaw_sweep"] * leg_c
    q["waist_yaw"] = p["lean"] * math.cos(2 * math.pi * t / T)
    return q


def make(params, name="crawl"):
    p = dict(DEFAULTS)
    p.update(params)
    n = int(p["keys"])
    keys = []
    for i in range(n):
        t = p["period"] * i / n
        q = pose_at(t, p)
        keys.append({"time": round(t, 6), "interp": "cubic", "pose": {j: round(q[j], 4) for j in JOINTS}})
    return {
        "format": "sensegraph-motion",
        "version": 1,
        "name": name,
        "description": "Trot on hands and knees (diagonal pairs), generated by make_crawl.py with " +
                       ", ".join("%s=%g" % (k, v) for k, v in sorted(params.items())),
        "loop": True,
        "period": p["period"],
        "start_orientation_deg": {"roll": 0, "pitch": p["pitch"], "yaw": 0},
        "keys": keys,
    }


if __name__ == "__main__":
    params = {}
    name = "crawl"
    args = sys.argv[1:]
    for i, a in enumerate(args):
        if a == "--name":
            name = args[i + 1]
        if a == "--param":
            k, v = args[i + 1].split("=")
            if k not in DEFAULTS:
                sys.exit("unknown parameter " + k)
            params[k] = float(v)
    print(json.dumps(make(params, name), indent=2))
