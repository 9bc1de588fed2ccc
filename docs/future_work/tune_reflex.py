#!/usr/bin/env python3
"""Chooses the reflex baseline's gains on the training seeds (docs/future_work.md, section 5).

usage: tune_reflex.py SENSEGRAPH WORK_DIR [--jobs N] [--duration S] [--seeds 1,2,3,4,5]
                      [--table FILE.md]

A coordinate search, as the robustness study chose its settings (docs/robustness.md, 4): every
setting is played as `reflex` jobs (`sensegraph run-job`) in each of the paper's five conditions
(flat, friction=0.1, mass=0.5, slope=20, rough), every condition on every training seed (1-5 by
default), and scored by the mean velocity v over the conditions (each condition's mean over its
seeds, the conditions weighing alike; a run that blows up or falls scores 0). v is the
protocol's: the mean of v(t) (T = 4 s windows) from 2T = 8 s to the end of the run, as
`sensegraph paper` measures it in its 60 s quick and 240 s full runs (run-job measures every job
so); the runs are 60 s by default, the quick protocol's length.
First the roll gain over ROLL_KP with no pitch reflex, then the pitch gain over PITCH_KP with the
best roll gain, then the roll damping over KD and the pitch damping over KD (each times the sign
of its axis' chosen kp, + when that kp is 0: + opposes the rate as + kp opposes the angle).
A setting replaces the best only when it scores strictly higher. The best setting is printed as
the parameters to put in chosen_reflex_gains() (torso_reflex_source.cpp): one setting for every
condition. --table writes every setting's row (per condition: mean and sd over the seeds, the
falls) as Markdown.
Seeds 101+ (the paper protocol's) are never run here.

Resumable: each job's spec and result are files under WORK_DIR; a result already there (of the
same spec) is read back. Runs `nice -n 19`.
"""
import argparse
import concurrent.futures
import json
import os
import statistics
import subprocess
import sys

CONDITIONS = ["flat", "friction=0.1", "mass=0.5", "slope=20", "rough"]
# The grid, fixed before any run of it (the first search's +-2 bounds, a finer step near 0).
ROLL_KP = [-2.0, -0.5, 0.0, 0.5, 2.0]
PITCH_KP = [-2.0, -0.5, 0.0, 0.5, 1.0, 2.0]
# rad per rad/s; the crawl's period is 1.53 s (4.1 rad/s), so these weigh a stride's rates as
# kp of about 0.2 and 0.8 weigh its angles.
KD = [0.05, 0.2]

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
    specs = [spec_of(gains, c, s, duration) for c in CONDITIONS for s in seeds]
    results = list(pool.map(lambda sp: run(exe, work, sp), specs))
    per_condition, falls, forward = {}, {}, []
    for sp, r in zip(specs, results):
        per_condition.setdefault(sp["condition"], []).append(score_of(r))
        falls[sp["condition"]] = falls.get(sp["condition"], 0) + (score_of(r) == 0.0)
        forward.append(r["run"].get("forward_progress_m", 0.0) if r["run"].get("ok") else 0.0)
    means = {c: sum(v) / len(v) for c, v in per_condition.items()}
    sds = {c: statistics.stdev(v) if len(v) > 1 else 0.0 for c, v in per_condition.items()}
    objective = sum(means.values()) / len(means)
    row = " ".join(f"{means[c]:6.2f}" for c in CONDITIONS)
    label = " ".join(f"{k.split('.')[1]}={v:g}" for k, v in sorted(gains.items()))
    print(f"{label:60s} {row}  mean {objective:6.3f}  forward {sum(forward) / len(forward):6.3f} m",
          flush=True)
    ROWS.append((gains, means, sds, falls, objective, sum(forward) / len(forward)))
    return objective


ROWS = []  # every setting scored, in order, for --table


def write_table(path, seeds, best_g):
    head = ["roll_kp", "pitch_kp", "roll_kd", "pitch_kd"]
    lines = ["| " + " | ".join(head + CONDITIONS + ["objective", "mean forward, m"]) + " |",
             "|" + "---|" * (len(head) + len(CONDITIONS) + 2)]
    for gains, means, sds, falls, objective, forward in ROWS:
        cells = [f"{gains['reflex.' + h]:g}" for h in head]
        for c in CONDITIONS:
            cell = f"{means[c]:.2f} ± {sds[c]:.2f}"
            if falls[c]:
                cell += f" ({falls[c]} fell)"
            cells.append(cell)
        mark = "**" if gains == best_g else ""
        cells += [f"{mark}{objective:.3f}{mark}", f"{forward:.2f}"]
        lines.append("| " + " | ".join(cells) + " |")
    lines.append(f"\nv, cm/s: mean ± sd (sample, as results.md) over the seeds {','.join(map(str, seeds))} "
                 "(a run that fell or blew up scores 0)")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("sensegraph")
    ap.add_argument("work")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--duration", type=float, default=60.0)
    ap.add_argument("--seeds", default="1,2,3,4,5")
    ap.add_argument("--table", help="write every setting's row here (Markdown)")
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
            if k == 0.0:
                continue  # scored in the roll stage
            s, g = score(roll, k)
            if s > best:
                best, best_g = s, g
        pitch = best_g["reflex.pitch_kp"]
        for kd in KD:
            s, g = score(roll, pitch, roll_kd=kd * (-1 if roll < 0 else 1))
            if s > best:
                best, best_g = s, g
        roll_kd = best_g["reflex.roll_kd"]
        for kd in KD:
            s, g = score(roll, pitch, roll_kd=roll_kd, pitch_kd=kd * (-1 if pitch < 0 else 1))
            if s > best:
                best, best_g = s, g
    print(f"chosen: {json.dumps(best_g, sort_keys=True)}  mean v {best:.3f} cm/s "
          f"over {len(CONDITIONS)} conditions x seeds {a.seeds}")
    if a.table:
        write_table(a.table, seeds, best_g)


if __name__ == "__main__":
    main()
