#!/usr/bin/env python3
"""How a recorded graph's transitions are spent (docs/future_work.md, section 4).

usage: graph_transitions.py GRAPH.json [GRAPH.json ...]

For each graph file written by `sensegraph record` (unpruned), prints: nodes, edges, the
recorded transitions per second of recording (the sum of the edge weights over executions x
period), the share of that weight on edges whose reverse edge exists too (the state going back
and forth between two nodes), and the channels that separate the two nodes of each transition,
weighted by the edge's weight: the coordinate of the normalised state (angles / 3 sigma,
forces / 3 sigma, time / time_scale around the cycle) where the two nodes' centres differ most.
A graph whose transitions are mostly one channel's back and forth records that channel's
chatter, not the motion. Standard library only.
"""
import collections
import json
import sys


def centre(node, meta):
    out = [a / (3 * s) for a, s in zip(node["angles"], meta["encoder_sigma"])]
    out += [f / (3 * s) for f, s in zip(node["forces"], meta["fsr_sigma"])]
    out.append(node["time"] / meta["time_scale"])
    return out


def report(path):
    graph = json.load(open(path))
    meta = graph["metadata"]
    names = meta["joint_names"] + meta["fsr_names"] + ["time"]
    cycle = meta["period"] / meta["time_scale"] if meta["period"] > 0 else None
    centres = {n["id"]: centre(n, meta) for n in graph["nodes"]}
    weights = {(e["from"], e["to"]): e["weight"] for e in graph["edges"]}
    total = sum(weights.values())
    back_and_forth = sum(w for (a, b), w in weights.items() if (b, a) in weights)
    by_channel = collections.Counter()
    for (a, b), w in weights.items():
        d = [abs(x - y) for x, y in zip(centres[a], centres[b])]
        if cycle:
            d[-1] = min(d[-1], cycle - d[-1])
        by_channel[names[max(range(len(d)), key=d.__getitem__)]] += w
    seconds = meta["executions"] * meta["period"] if meta["period"] > 0 else None
    print(f"{path}: {len(graph['nodes'])} nodes, {len(graph['edges'])} edges")
    if seconds:
        print(f"  {total / seconds:.1f} transitions per second of recording")
    print(f"  {100 * back_and_forth / total:.0f} % of the transitions on edges whose reverse exists")
    top = ", ".join(f"{k} {100 * v / total:.0f} %" for k, v in by_channel.most_common(5))
    print(f"  channel separating the nodes of a transition: {top}")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for p in sys.argv[1:]:
        report(p)
