#!/usr/bin/env python3
"""Random search over make_crawl.py's gait parameters, in the simulator (see make_crawl.py).

Each candidate is played open-loop for --duration seconds on flat ground and in each of the
paper's changed conditions (20 degree slope, half mass, 10 % friction, rough terrain). A
candidate is kept only if it never tips over (torso roll under 60 degrees), keeps its torso off
the floor, moves forward in every condition, and is slower in each changed condition than on
flat ground by at least 10 % (the motion is meant to be one that perturbations hurt, as a hand-tuned
feed-forward motion is); among those, the fastest on flat ground wins. Nothing here looks at
the graph-based replay or at the paper's numbers.

Usage: tune_crawl.py --sensegraph build/release/app/sensegraph [--candidates 60] [--long 120] [--jobs 2]
Prints one line per candidate and the best parameter set as make_crawl.py arguments.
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
import make_crawl  # noqa: E402

RANGES = {
    "period": (0.8, 1.6),
    "pitch": (65.0, 85.0),
    "shoulder_swing": (8.0, 25.0),
    "hip_swing": (8.0, 25.0),
    "elbow_base": (-25.0, 0.0),
    "elbow_lift": (10.0, 40.0),
    "knee_offset": (-15.0, 15.0),
    "hip_lift": (0.0, 20.0),
    "arm_abduction": (0.0, 20.0),
    "leg_phase": (-0.15, 0.15),
}


def play(exe, motion_path, condition, duration):
    with tempfile.NamedTemporaryFile(suffix=".json", delete=False) as out:
        out_path = out.name
    try:
        subprocess.run([exe, "play", "--motion", motion_path, "--condition", condition,
                        "--duration", str(duration), "--json", out_path],
                       check=False, capture_output=True)
        with open(out_path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None
    finally:
        if os.path.exists(out_path):
            os.unlink(out_path)


CONDITIONS = ["flat", "slope=20", "mass=0.5", "friction=0.1", "rough"]


def evaluate(exe, params, duration, long_duration):
    """Score: flat-ground velocity, if the candidate passes the robustness criteria."""
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump(make_crawl.make(params), f)
        path = f.name
    try:
        runs = {c: play(exe, path, c, duration) for c in CONDITIONS}
    finally:
        os.unlink(path)
    if any(r is None or not r["ok"] for r in runs.values()):
        return -1.0, runs
    # Forward speed along the crawl direction (the paper's v(t) is a norm: sliding back down
    # the slope would count as speed).
    speed = {c: r["forward_progress_m"] / r["duration_s"] * 100 for c, r in runs.items()}
    flat = runs["flat"]
    safe = (all(r["fall_time_s"] < 0 for r in runs.values())   # never tips over
            and flat["mean_com_height_m"] > 0.08                 # torso off the floor
            and all(speed[c] > 0.1 for c in CONDITIONS)          # moves forward everywhere
            and all(speed[c] < 0.9 * speed["flat"] for c in CONDITIONS[1:]))  # perturbations hurt, visibly
    if safe and long_duration > duration:
        # Survivors climb the slope for longer: a gait that slowly turns across the slope
        # tips over or slides back only after half a minute or more.
        long_path = path_for_long(params)
        try:
            slope = play(exe, long_path, "slope=20", long_duration)
        finally:
            os.unlink(long_path)
        runs["slope=20 (long)"] = slope
        safe = bool(slope and slope["ok"] and slope["fall_time_s"] < 0 and slope["forward_progress_m"] > 0.1)
    return (flat["mean_velocity_cm_s"] if safe else 0.0), runs


def path_for_long(params):
    f = tempfile.NamedTemporaryFile("w", suffix=".json", delete=False)
    json.dump(make_crawl.make(params), f)
    f.close()
    return f.name


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sensegraph", required=True)
    ap.add_argument("--candidates", type=int, default=60)
    ap.add_argument("--duration", type=float, default=20.0)
    ap.add_argument("--long", type=float, default=120.0, help="seconds on the slope for candidates that pass")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    rng = random.Random(args.seed)
    candidates = [{}]  # the hand-written defaults first
    for _ in range(args.candidates - 1):
        candidates.append({k: round(rng.uniform(lo, hi), 3) for k, (lo, hi) in RANGES.items()})
    best = (-2.0, None)
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        futures = {pool.submit(evaluate, args.sensegraph, c, args.duration, args.long): c for c in candidates}
        for fut in concurrent.futures.as_completed(futures):
            c = futures[fut]
            score, runs = fut.result()
            speeds = " ".join("%s %5.2f" % (k, r["forward_progress_m"] / r["duration_s"] * 100 if r and r["ok"] else float("nan"))
                              for k, r in runs.items())
            print("score %6.2f  forward cm/s: %s  %s" % (score, speeds, json.dumps(c)), flush=True)
            if score > best[0]:
                best = (score, c)
    print("best", best[0], " ".join("--param %s=%g" % kv for kv in sorted(best[1].items())))


if __name__ == "__main__":
    main()
