#!/usr/bin/env python3
"""Chooses the reflex baseline's gains on the training seeds (docs/future_work.md, section 5).

usage: tune_reflex.py SENSEGRAPH WORK_DIR [--jobs N] [--duration S] [--seeds 1,2,3]

A coordinate search, as the robustness study chose its settings (docs/robustness.md, 4): every
setting is played as `reflex` jobs (`sensegraph run-job`, 20 s runs: v from 8 s on) in each of
the paper's five conditions (flat, friction=0.1, mass=0.5, slope=20, rough) on training seeds
(by default 1-3 of the training seeds 1-5, for time; flat, friction and mass on the first only:
see SEED_MATTERS), and scored by the mean velocity v over the
conditions (each condition's mean over its seeds, the conditions weighing alike; a run that
blows up or falls scores 0). First the roll gain over ROLL_KP with no pitch reflex, then the
pitch gain over PITCH_KP with the best roll gain (then damping over KD, when KD is not empty). The best setting is
printed as the parameters to put in chosen_reflex_gains() (torso_reflex_source.cpp): one
setting for every condition.
Seeds 101+ (the paper protocol's) are never run here.

Resumable: each job's spec and result are files under WORK_DIR; a result already there (of the
same spec) is read back. Runs `nice -n 19`.
"""
import argparse
import concurrent.futures
import json
import os
import subprocess
import sys

CONDITIONS = ["flat", "friction=0.1", "mass=0.5", "slope=20", "rough"]
ROLL_KP = [-2.0, 0.0, 2.0]
PITCH_KP = [-2.0, 0.5, 1.0, 2.0]
KD = []  # times the sign of the chosen kp; none searched (time), the law keeps its kd terms
# Where the seed changes the run: the ODE constraint order alone leaves flat ground, 10 %
# friction and half weight the same to 0.01 cm/s over seeds (open-loop sd 0.00 in the full
# protocol), so those are run on the first training seed only; slope and rough terrain (their
# own terrain per seed) on all of them.
SEED_MATTERS = {"slope=20", "rough"}

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
ROBOT = os.path.join(ROOT, "assets", "robot", "humanoid22.urdf")
MOTION = os.path.join(ROOT, "assets", "motions", "crawl.json")


def job_id(gains, condition, seed):
    g = "_".join(f"{k.split('.')[1]}={v:g}" for k, v in sorted(gains.items()))
    c = "".join(ch if ch.isalnum() or ch in ".-_" else "_" for ch in condition)
    return f"reflex__{g}__{c}__seed{seed}"


def spec_of(gains, condition, seed, duration):
    return {"format": "sensegraph-job", "version": 1, "id": job_id(gains, condition, seed),
            "kind": "reflex", "robot": ROBOT, "motion": MOTION, "condition": condition,
            "seed": seed, "duration": duration, "parameters": gains,
            "velocity_series": False}


def run(exe, work, spec):
    """The run's mean velocity (0 when it blew up or fell), and the result."""
    spec_path = os.path.join(work, "specs", spec["id"] + ".json")
    out_path = os.path.join(work, "results", spec["id"] + ".json")
    if os.path.exists(out_path):
        with open(out_path) as f:
            result = json.load(f)
        if result.get("spec") == spec:
            return result
    with open(spec_path, "w") as f:
        json.dump(spec, f, indent=1)
    subprocess.run(["nice", "-n", "19", exe, "run-job", spec_path, "--out", out_path],
                   check=True, capture_output=True)
    with open(out_path) as f:
        return json.load(f)


def score_of(result):
    r = result["run"]
    if not r.get("ok", False) or r.get("fall_time_s", -1) >= 0:
        return 0.0
    return r["mean_velocity_cm_s"]


def evaluate(exe, work, pool, gains, seeds, duration):
    specs = [spec_of(gains, c, s, duration) for c in CONDITIONS
             for s in (seeds if c in SEED_MATTERS else seeds[:1])]
    results = list(pool.map(lambda sp: run(exe, work, sp), specs))
    per_condition, forward = {}, []
    for sp, r in zip(specs, results):
        per_condition.setdefault(sp["condition"], []).append(score_of(r))
        forward.append(r["run"].get("forward_progress_m", 0.0) if r["run"].get("ok") else 0.0)
    means = {c: sum(v) / len(v) for c, v in per_condition.items()}
    objective = sum(means.values()) / len(means)
    row = " ".join(f"{means[c]:6.2f}" for c in CONDITIONS)
    label = " ".join(f"{k.split('.')[1]}={v:g}" for k, v in sorted(gains.items()))
    print(f"{label:60s} {row}  mean {objective:6.3f}  forward {sum(forward) / len(forward):6.3f} m",
          flush=True)
    return objective


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("sensegraph")
    ap.add_argument("work")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--duration", type=float, default=20.0)
    ap.add_argument("--seeds", default="1,2,3")
    a = ap.parse_args()
    seeds = [int(s) for s in a.seeds.split(",")]
    if any(s > 100 for s in seeds):
        sys.exit("tune_reflex.py: seeds above 100 are the report's, never tuned on")
    for sub in ("specs", "results"):
        os.makedirs(os.path.join(a.work, sub), exist_ok=True)
    exe = os.path.abspath(a.sensegraph)
    print(f"{'gains':60s} " + " ".join(f"{c[:6]:>6s}" for c in CONDITIONS))
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        def score(roll_kp, pitch_kp, roll_kd=0.0, pitch_kd=0.0):
            g = {"reflex.roll_kp": roll_kp, "reflex.pitch_kp": pitch_kp,
                 "reflex.roll_kd": roll_kd, "reflex.pitch_kd": pitch_kd}
            return evaluate(exe, a.work, pool, g, seeds, a.duration), g

        best, best_g = max((score(k, 0.0) for k in ROLL_KP), key=lambda x: x[0])
        roll = best_g["reflex.roll_kp"]
        for k in PITCH_KP:
            s, g = score(roll, k)
            if s > best:
                best, best_g = s, g
        pitch = best_g["reflex.pitch_kp"]
        for kd in KD:
            if roll != 0:
                s, g = score(roll, pitch, roll_kd=kd * (1 if roll > 0 else -1))
                if s > best:
                    best, best_g = s, g
            if pitch != 0:
                s, g = score(roll, pitch, pitch_kd=kd * (1 if pitch > 0 else -1),
                             roll_kd=best_g["reflex.roll_kd"])
                if s > best:
                    best, best_g = s, g
    print(f"chosen: {json.dumps(best_g, sort_keys=True)}  mean v {best:.3f} cm/s "
          f"over {len(CONDITIONS)} conditions x seeds {a.seeds}")


if __name__ == "__main__":
    main()
