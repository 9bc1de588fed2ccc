#!/usr/bin/env python3
"""Random search for a turning-over motion, in the simulator (see make_turn_over.py).

The family: from make_turn_over's kneeling posture, three key-frames after a 0.5 s hold —
K1 changes six joints of the right side, K2 nine of the left side and the waist, K3 eight
joints of the "throw" — then K3 is held 1.5 s. Each target is drawn uniformly within the
joint's limits and each key interval in [0.3, 1.0] s (K1) or [0.3, 1.2] s (K2, K3). A
candidate is played open-loop (seed 1) until 1 s after its last key; it is printed when it ends
with the chest up (torso front z > 0.5). Nothing here looks at the graph replay.

turn_over.json came from `--seed 1 --candidates 40` (candidate 14), simplified by hand as
docs/motions.md describes.

Usage: tune_turn_over.py --sensegraph build/hm/app/sensegraph [--seed 1] [--candidates 40]
"""

import argparse
import concurrent.futures
import json
import os
import random
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_turn_over  # noqa: E402

LIMITS = {  # deg, as in assets/robot/humanoid22.urdf
    "neck_yaw": (-90, 90), "waist_yaw": (-45, 45),
    "l_hip_yaw": (-45, 30), "l_hip_roll": (-30, 60), "l_hip_pitch": (-120, 45),
    "l_knee_pitch": (0, 150), "l_ankle_pitch": (-90, 90), "l_ankle_roll": (-45, 45),
    "r_hip_yaw": (-30, 45), "r_hip_roll": (-60, 30), "r_hip_pitch": (-120, 45),
    "r_knee_pitch": (0, 150), "r_ankle_pitch": (-90, 90), "r_ankle_roll": (-45, 45),
    "l_shoulder_pitch": (-180, 90), "l_shoulder_roll": (-10, 100), "l_arm_yaw": (-90, 90),
    "l_elbow_pitch": (-150, 0),
    "r_shoulder_pitch": (-180, 90), "r_shoulder_roll": (-100, 10), "r_arm_yaw": (-90, 90),
    "r_elbow_pitch": (-150, 0),
}
K1 = ["r_shoulder_pitch", "r_shoulder_roll", "r_elbow_pitch", "r_hip_pitch", "r_hip_roll",
      "r_knee_pitch"]
K2 = ["l_shoulder_pitch", "l_shoulder_roll", "l_arm_yaw", "l_elbow_pitch", "l_hip_pitch",
      "l_hip_roll", "l_hip_yaw", "l_knee_pitch", "waist_yaw"]
K3 = ["l_shoulder_pitch", "l_shoulder_roll", "l_elbow_pitch", "l_hip_pitch", "l_hip_roll",
      "l_knee_pitch", "r_shoulder_pitch", "r_hip_pitch"]


def sample(rng):
    c = {"d1": rng.uniform(0.3, 1.0), "d2": rng.uniform(0.3, 1.2), "d3": rng.uniform(0.3, 1.2)}
    for prefix, joints in (("k1_", K1), ("k2_", K2), ("k3_", K3)):
        for j in joints:
            c[prefix + j] = rng.uniform(*LIMITS[j])
    return c


def inside(q):
    # half a degree inside the limits: the motion reader rejects an angle beyond them
    return {j: max(LIMITS[j][0] + 0.5, min(LIMITS[j][1] - 0.5, v)) for j, v in q.items()}


def motion(c):
    """The candidate as a motion, and the time of its last key."""
    kneel = {j: 0.0 for j in make_turn_over.JOINTS}
    kneel.update({j: float(v) for j, v in make_turn_over.KNEEL.items()})
    poses = [kneel]
    for prefix, joints in (("k1_", K1), ("k2_", K2), ("k3_", K3)):
        q = dict(poses[-1])
        q.update({j: c[prefix + j] for j in joints})
        poses.append(q)
    t1 = 0.5 + c["d1"]
    t2 = t1 + c["d2"]
    t3 = t2 + c["d3"]
    times = [0.0, 0.5, t1, t2, t3, t3 + 1.5]
    poses = [kneel] + poses + [poses[-1]]
    keys = [{"time": t, "interp": "cubic", "pose": {j: round(v, 4) for j, v in inside(q).items()}}
            for t, q in zip(times, poses)]
    m = {"format": "sensegraph-motion", "version": 1, "name": "turn_over_candidate",
         "loop": False, "start_orientation_deg": {"roll": 0, "pitch": make_turn_over.PITCH, "yaw": 0},
         "keys": keys}
    return m, times[-1]


def front_z(exe, c):
    m, end = motion(c)
    with tempfile.TemporaryDirectory() as d:
        path, out = os.path.join(d, "m.json"), os.path.join(d, "out.json")
        with open(path, "w") as f:
            json.dump(m, f)
        subprocess.run([exe, "play", "--motion", path, "--duration", str(end + 1.0), "--json", out],
                       check=False, capture_output=True)
        try:
            with open(out) as f:
                r = json.load(f)
        except (OSError, ValueError):
            return None
    return r["final_torso_front_z"] if r["ok"] else None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sensegraph", required=True)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--candidates", type=int, default=40)
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    rng = random.Random(a.seed)
    cands = [sample(rng) for _ in range(a.candidates)]
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as ex:
        for i, (c, z) in enumerate(zip(cands, ex.map(lambda c: front_z(a.sensegraph, c), cands))):
            if z is not None and z > 0.5:
                print(i, "front_z %.2f" % z, json.dumps({k: round(v, 3) for k, v in c.items()}),
                      flush=True)


if __name__ == "__main__":
    main()
