#!/usr/bin/env python3
"""Where in the crawl's cycle a run turns, and how long it spends there.

usage: phase_turn.py PERIOD RUN.json[:DECISIONS.csv] ...

RUN.json is `sensegraph play|replay --series --json RUN.json`; for a replay, give its
`--decisions` CSV after a colon. Each 10 ms sample's heading change is put in the twelfth of
the cycle the run was in: the motion time for open-loop, the virtual time t* (interpolated
over each command's duration, from t* before to t* after) for a replay. Prints per twelfth the
turn (mrad) and the time spent (s), and the two halves' sums (docs/robustness.md, f).
"""
import bisect
import csv
import json
import sys

BINS = 12


def phase_of(t, period, decisions):
    if decisions is None:
        return (t % period) / period
    clock, before, after, duration = decisions
    k = max(0, bisect.bisect_right(clock, t) - 1)
    a, b = before[k], after[k]
    if b < a:
        b += period  # the command crosses the cycle's end
    frac = min(1.0, (t - clock[k]) / duration[k]) if duration[k] > 0 else 1.0
    return ((a + (b - a) * frac) % period) / period


def analyse(period, run_path, decisions_path):
    run = json.load(open(run_path))
    heading, dt = run["torso_heading_rad"], run["sample_period_s"]
    decisions = None
    if decisions_path:
        rows = list(csv.DictReader(open(decisions_path)))
        decisions = tuple([float(r[c]) for r in rows]
                          for c in ("clock_s", "t_star_before_s", "t_star_after_s", "duration_s"))
    turn, time = [0.0] * BINS, [0.0] * BINS
    for i in range(1, len(heading)):
        b = int(phase_of(i * dt, period, decisions) * BINS) % BINS
        turn[b] += heading[i] - heading[i - 1]
        time[b] += dt
    half = BINS // 2
    print(f"{run_path}: turned {heading[-1] - heading[0]:+.3f} rad")
    print("  turn per twelfth, mrad:", " ".join(f"{1000 * x:+6.0f}" for x in turn))
    print("  time per twelfth, s:   ", " ".join(f"{x:6.1f}" for x in time))
    print(f"  first half {sum(turn[:half]):+.3f} rad in {sum(time[:half]):.1f} s, "
          f"second half {sum(turn[half:]):+.3f} rad in {sum(time[half:]):.1f} s")


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    period = float(sys.argv[1])
    for arg in sys.argv[2:]:
        run, _, decisions = arg.partition(":")
        analyse(period, run, decisions or None)


if __name__ == "__main__":
    main()
