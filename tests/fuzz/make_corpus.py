#!/usr/bin/env python3
"""Writes the seed corpora of tests/fuzz/corpus/ (docs/fuzzing.md).

Seeds are the real assets plus one small variant per kind of bad input the loaders' tests
check, so that libFuzzer starts from inputs that reach every rejection path rather than having
to rediscover the format from scratch. Regenerate with

    tests/fuzz/make_corpus.py [--graph RECORDED.graph.json]

where RECORDED is a graph file from `sensegraph record`, e.g. `sensegraph record --motion
assets/motions/crawl.json --runs 2 --out crawl.graph.json` (37 KB); it is kept whole if it
fits under the 64 KiB -max_len, and a 10-node cut of it is added. Files named crash-* or regression-* in a corpus
are reproducers of fixed findings: this script never deletes them.
"""

import argparse
import json
import pathlib
import re
import shutil

ROOT = pathlib.Path(__file__).resolve().parents[2]
CORPUS = ROOT / "tests" / "fuzz" / "corpus"
TWO_LINKS = ROOT / "tests" / "core" / "data" / "two_links.urdf"


def clean(target, keep_prefix=None):
    """The target's corpus directory, without the seeds this script writes (those starting
    with keep_prefix stay)."""
    d = CORPUS / target
    d.mkdir(parents=True, exist_ok=True)
    for f in d.iterdir():
        if f.name.startswith("seed-") and not (keep_prefix and f.name.startswith(keep_prefix)):
            f.unlink()
    return d


def write(d, name, text):
    data = text.encode() if isinstance(text, str) else text
    (d / ("seed-" + name)).write_bytes(data)


def replaced(text, old, new):
    assert old in text, old
    return text.replace(old, new, 1)


def motions():
    d = clean("motion")
    for f in sorted((ROOT / "assets" / "motions").glob("*.json")):
        shutil.copy(f, d / ("seed-" + f.name))
    for f in sorted((ROOT / "tests" / "keyframes" / "data").glob("*.json")):
        shutil.copy(f, d / ("seed-test-" + f.name))
    wave = (ROOT / "tests" / "keyframes" / "data" / "wave.json").read_text()
    sit = (ROOT / "assets" / "motions" / "sit_down.json").read_text()
    joints = re.findall(r'<joint name="([a-z_]+)" type="revolute"',
                        (ROOT / "assets" / "robot" / "humanoid22.urdf").read_text())
    pose = "{" + ", ".join('"%s": 0' % j for j in joints) + "}"
    minimal = ('{"format": "sensegraph-motion", "version": 1, "name": "stand",\n'
               ' "keys": [{"time": 0, "pose": %s}]}\n' % pose)
    write(d, "minimal.json", minimal)
    looped = ('{"format": "sensegraph-motion", "version": 1, "name": "loop", "loop": true,\n'
              ' "period": 1.5, "start_orientation_deg": {"roll": 0, "pitch": 80, "yaw": -15},\n'
              ' "keys": [{"time": 0, "interp": "cubic", "pose": %s},\n'
              '          {"time": 0.75, "interp": "step", "pose": %s}]}\n' % (pose, pose))
    write(d, "loop.json", looped)
    # One rejection each, as in tests/keyframes/test_motion_file.cpp.
    write(d, "truncated.json", sit[: len(sit) // 2])
    write(d, "empty.json", "")
    write(d, "not-object.json", "[1, 2, 3]\n")
    write(d, "newer-version.json", replaced(minimal, '"version": 1', '"version": 2'))
    write(d, "huge-version.json", replaced(minimal, '"version": 1', '"version": 18446744073709551617'))
    write(d, "other-format.json", replaced(minimal, "sensegraph-motion", "sensegraph-graph"))
    write(d, "unknown-field.json", replaced(minimal, '"name"', '"nmae": 1, "name"'))
    write(d, "duplicate-key.json", replaced(minimal, '"name"', '"name": "a", "name"'))
    write(d, "out-of-range.json", replaced(minimal, '"l_knee_pitch": 0', '"l_knee_pitch": 1e999'))
    write(d, "outside-limits.json", replaced(minimal, '"l_knee_pitch": 0', '"l_knee_pitch": 170'))
    write(d, "wrong-type.json", replaced(minimal, '"l_knee_pitch": 0', '"l_knee_pitch": "zero"'))
    write(d, "unknown-joint.json", replaced(minimal, '"l_knee_pitch"', '"l_knee_pich"'))
    write(d, "missing-joint.json", replaced(minimal, '"l_knee_pitch": 0, ', ""))
    write(d, "times-decrease.json", replaced(looped, '"time": 0.75', '"time": 0'))
    write(d, "period-too-short.json", replaced(looped, '"period": 1.5', '"period": 0.5'))
    write(d, "loop-no-period.json", replaced(looped, '"period": 1.5,', ""))
    write(d, "bad-interp.json", replaced(looped, '"cubic"', '"cubci"'))
    write(d, "bad-orientation.json", replaced(looped, '{"roll": 0, "pitch": 80, "yaw": -15}', "80"))
    write(d, "bom.json", "\ufeff" + minimal)
    write(d, "deep.json", "[" * 600 + "]" * 600)
    write(d, "nan.json", replaced(minimal, '"time": 0', '"time": NaN'))
    write(d, "escapes.json", replaced(wave, '"name": "wave"', '"name": "w\\u00e4ve\\n\\ud83d\\ude00"')
          if '"name": "wave"' in wave else wave)


def urdfs():
    d = clean("robot_urdf")
    shutil.copy(ROOT / "assets" / "robot" / "humanoid22.urdf", d / "seed-humanoid22.urdf")
    # The general test URDF of tests/core/test_robot_loader.cpp (fixed joints, cylinders, a
    # marker link) is one data file, tests/core/data/two_links.urdf: the fuzz runs take it as
    # a seed where it is (-seed_inputs in tests/fuzz/CMakeLists.txt and run_corpus.sh), and
    # the variants below are made from it.
    two = TWO_LINKS.read_text()
    write(d, "continuous.urdf", replaced(replaced(two, 'type="revolute"', 'type="continuous"'),
                                         '<limit lower="-1" upper="1" effort="3" velocity="4"/>', ""))
    write(d, "sphere-rotated.urdf", replaced(replaced(two, '<cylinder radius="0.02" length="0.2"/>',
                                                      '<sphere radius="0.03"/>'),
                                             '<origin xyz="0 0 0.2"/>',
                                             '<origin xyz="0 0 0.2" rpy="0.1 -1.2 3.1"/>'))
    write(d, "malformed.urdf", replaced(two, '<axis xyz="0 1 0"/>', '<axis xyz="0 1 0>'))
    write(d, "mesh.urdf", replaced(two, '<cylinder radius="0.02" length="0.2"/>',
                                   '<mesh filename="package://arm/tip.stl"/>'))
    write(d, "prismatic.urdf", replaced(two, 'type="revolute"', 'type="prismatic"'))
    write(d, "unknown-link.urdf", replaced(two, '<child link="tip"/>', '<child link="tipp"/>'))
    write(d, "duplicate-joint.urdf", replaced(two, 'name="fix"', 'name="j1"'))
    write(d, "cycle.urdf", replaced(two, "</robot>",
                                    '  <joint name="loop" type="fixed"><parent link="marker"/>'
                                    '<child link="base"/></joint>\n</robot>'))
    write(d, "two-trees.urdf", replaced(two, '<link name="marker"/>',
                                        '<link name="marker"/>\n  <link name="stray"/>'))
    write(d, "inverted-limits.urdf", replaced(two, 'lower="-1" upper="1"', 'lower="1" upper="-1"'))
    write(d, "no-limit.urdf", replaced(two, '<limit lower="-1" upper="1" effort="3" velocity="4"/>', ""))
    write(d, "zero-axis.urdf", replaced(two, '<axis xyz="0 1 0"/>', '<axis xyz="0 0 0"/>'))
    write(d, "nan-mass.urdf", replaced(two, '<mass value="0.5"/>', '<mass value="nan"/>'))
    write(d, "negative-size.urdf", replaced(two, '<box size="0.1 0.1 0.1"/>', '<box size="0.1 -0.1 0.1"/>'))
    write(d, "no-geometry.urdf", replaced(two, "<geometry><box size=\"0.1 0.1 0.1\"/></geometry>", ""))
    write(d, "no-name.urdf", replaced(two, '<robot name="arm">', "<robot>"))
    write(d, "no-joints.urdf", '<robot name="r"><link name="a"/></robot>\n')
    write(d, "truncated.urdf", two[: len(two) // 2])


def side_files():
    d = clean("robot_side_file")
    side = (ROOT / "assets" / "robot" / "humanoid22.json").read_text()
    shutil.copy(ROOT / "assets" / "robot" / "humanoid22.json", d / "seed-humanoid22.json")
    minimal = '{"format": "sensegraph-robot-side", "version": 1}\n'
    write(d, "minimal.json", minimal)
    write(d, "one-servo.json", '{"format": "sensegraph-robot-side", "version": 1,\n'
          ' "servos": {"l_knee_pitch": {"kp": 40, "kd": 0, "friction": 0}},\n'
          ' "sensors": {"noise": true, "encoder_sigma_rad": 0.01}}\n')
    write(d, "unknown-joint.json", replaced(side, '"l_knee_pitch"', '"l_knee_pich"'))
    write(d, "unknown-field.json", replaced(side, '"kd"', '"kdd"'))
    write(d, "negative-kp.json", replaced(side, '"kp": 30.0', '"kp": -30.0'))
    write(d, "kp-string.json", replaced(side, '"kp": 30.0', '"kp": "30"'))
    write(d, "format-number.json", replaced(minimal, '"sensegraph-robot-side"', "7"))
    write(d, "newer-version.json", replaced(minimal, '"version": 1', '"version": 2'))
    write(d, "huge-version.json", replaced(minimal, '"version": 1', '"version": 4294967297'))
    write(d, "noise-number.json", replaced(side, '"noise": false', '"noise": 0'))
    write(d, "sensors-array.json", replaced(minimal, "}", ', "sensors": []}'))
    write(d, "truncated.json", side[: len(side) // 2])


def cut_graph(recorded, nodes):
    """The first `nodes` nodes of a recorded graph and the edges among them, in the file's own
    one-element-per-line layout."""
    g = json.loads(recorded)
    keep = [n for n in g["nodes"] if n["id"] < nodes]
    edges = [e for e in g["edges"] if e["from"] < nodes and e["to"] < nodes]
    out = ['{\n  "format": "sensegraph-graph",\n  "version": 1,\n  "metadata": {']
    out.append(",\n".join("    %s: %s" % (json.dumps(k), json.dumps(v, separators=(",", ":")))
                          for k, v in g["metadata"].items()))
    out.append("\n  },\n")
    for key, items, last in (("nodes", keep, False), ("edges", edges, True)):
        body = ",\n".join("    " + json.dumps(i, separators=(",", ":")) for i in items)
        out.append('  "%s": [\n%s\n  ]%s\n' % (key, body, "" if last else ","))
    out.append("}\n")
    return "".join(out)


def graphs(recorded_path):
    # Without a recorded graph the seeds cut from an earlier one stay.
    # (both seed-crawl.graph.json and seed-crawl-10-nodes.graph.json: "seed-crawl-" lost the first)
    d = clean("graph", None if recorded_path else "seed-crawl")
    # tests/graph/test_graph_file.cpp's small graph: one joint, one FSR, three nodes.
    small = """{
  "format": "sensegraph-graph",
  "version": 1,
  "metadata": {
    "motion": "crawl",
    "robot": "vision4g",
    "joint_names": ["knee"],
    "fsr_names": ["foot"],
    "encoder_sigma": [0.005],
    "fsr_sigma": [0.1],
    "time_scale": 0.05,
    "delta": 2.0,
    "period": 1.0,
    "sample_period": 0.002,
    "dwell_bin_width": 0.002,
    "executions": 0,
    "pruned": false,
    "start_rpy": [0.0,0.0,0.0]
  },
  "nodes": [
    {"id":0,"time":0.0,"angles":[0.1],"forces":[0.0],"created_at":0.0,"execution":0,"origin":"offline","visits":0},
    {"id":1,"time":0.25,"angles":[0.2],"forces":[1.5],"created_at":0.002,"execution":0,"origin":"offline","visits":0},
    {"id":2,"time":0.5,"angles":[0.3],"forces":[0.0],"created_at":0.004,"execution":0,"origin":"offline","visits":0}
  ],
  "edges": [
    {"from":0,"to":1,"weight":2,"origin":"offline","dwell":[[3,1],[5,1]]},
    {"from":1,"to":2,"weight":1,"origin":"online","dwell":[[4,1]]}
  ]
}
"""
    write(d, "small.graph.json", small)
    write(d, "empty-lists.graph.json",
          replaced(small, small[small.index('"nodes": ['):], '"nodes": [],\n  "edges": []\n}\n'))
    write(d, "pruned.graph.json", replaced(replaced(small, '"pruned": false', '"pruned": true'),
                                           '[[3,1],[5,1]]', "[[3,2]]"))
    write(d, "newer-version.graph.json", replaced(small, '"version": 1', '"version": 2'))
    write(d, "other-format.graph.json", replaced(small, "sensegraph-graph", "sensegraph-motion"))
    write(d, "missing-node.graph.json", replaced(small, '"to":2', '"to":7'))
    write(d, "self-loop.graph.json", replaced(small, '"to":2', '"to":1'))
    write(d, "duplicate-edge.graph.json", replaced(small, '{"from":1,"to":2', '{"from":0,"to":1'))
    write(d, "negative-weight.graph.json", replaced(small, '"weight":1', '"weight":-1'))
    write(d, "dwell-mismatch.graph.json", replaced(small, "[[4,1]]", "[[4,2]]"))
    write(d, "dwell-order.graph.json", replaced(small, "[[3,1],[5,1]]", "[[5,1],[3,1]]"))
    write(d, "big-dwell.graph.json", replaced(small, "[[3,1],[5,1]]",
                                              "[[3,9223372036854775807],[5,1]]"))
    write(d, "size-mismatch.graph.json", replaced(small, '"angles":[0.2]', '"angles":[0.2,0.3]'))
    write(d, "bad-sigma.graph.json", replaced(small, '"encoder_sigma": [0.005]', '"encoder_sigma": [0]'))
    write(d, "node-order.graph.json", replaced(small, '{"id":1', '{"id":5'))
    write(d, "time-outside.graph.json", replaced(small, '"time":0.5', '"time":1.5'))
    write(d, "unknown-field.graph.json", replaced(small, '"pruned"', '"prunned": 1, "pruned"'))
    write(d, "huge-number.graph.json", replaced(small, '"created_at":0.002', '"created_at":1e999'))
    write(d, "truncated.graph.json", small[: len(small) // 2])
    if recorded_path:
        recorded = pathlib.Path(recorded_path).read_text()
        if len(recorded) < 60000:
            write(d, "crawl.graph.json", recorded)
        text = cut_graph(recorded, 10)
        assert len(text) < 60000, len(text)
        write(d, "crawl-10-nodes.graph.json", text)


def conditions():
    d = clean("condition")
    good = ["flat", "friction=0.1", "mass=0.5", "slope=20", "slope=-45", "rough", "rough:7",
            "rough=18446744073709551615", "noise", "friction=0.3,slope=10",
            " friction = 2 , mass=10 ,rough:3, noise ", "flat,flat"]
    bad = ["", ",", "friction", "friction=", "friction=abc", "friction=0", "friction=1e999",
           "slope=90", "rough:-1", "rough:1.5", "bogus", "flat=1", "noise:1", "mass=nan",
           "friction=0.1,,slope=2"]
    # Added after the first corpus, numbered after it: the rough recipe's amplitude scale.
    later = ["roughness=0.5,rough:3", "roughness=0", "roughness=3", "roughness"]
    for i, spec in enumerate(good + bad + later):
        write(d, "%02d" % i, spec)


def ui_scripts():
    d = clean("ui_script")
    full = """# edit a key, play, record, replay
load assets/motions/crawl.json

select l_shoulder_pitch 3   # the fourth key
set l_shoulder_pitch -80.5
insert 0.25
delete
undo
redo
save
save /tmp/out.json
condition friction=0.1
play 2
record 5
replay 4.5
wait
frames 3
view graph
screenshot shot.png
"""
    write(d, "every-action.txt", full)
    write(d, "crlf.txt", full.replace("\n", "\r\n"))
    write(d, "graph.txt", "load out/crawl.graph.json\ncondition rough:7,noise\nreplay 60\nwait\n"
          "view both\nframes 10000\nscreenshot a.png\n")
    write(d, "empty.txt", "")
    write(d, "comments.txt", "# only a comment\n\n   \n\t# another\n")
    # One rejection each, as in tests/app/test_ui_script.cpp.
    for i, text in enumerate(["load a\njump 3\n", "select knee\n", "undo now\n", "play\n",
                              "\n\nplay fast\n", "play 1e999\n", "play nan\n", "play -1\n",
                              "record 2.5\n", "record 0\n", "set knee 720\n", "view sideways\n",
                              "save a b\n", "select knee 1e6\n", "insert 0x10\n"]):
        write(d, "bad-%02d.txt" % i, text)
    # The mouse (issue 15): every gesture, targets with points, offsets and quotes.
    write(d, "mouse.txt", MOUSE)
    for i, text in enumerate(["mouse\n", "mouse drag viewport\n", "mouse wheel viewport 0\n",
                              "mouse click viewport@half\n", "mouse click \"button:OK\n",
                              "mouse up viewport\n"]):
        write(d, "bad-mouse-%02d.txt" % i, text)


MOUSE = """mouse move viewport
mouse click key:3:l_hip_pitch right ctrl
mouse double dialog_entry:crawl.json
mouse drag slider:l_knee_pitch@0.5 slider:l_knee_pitch@1.25,0.5 shift
mouse down viewport@0.25,0.75+10,-4 middle
mouse move graph-20,5
mouse up
mouse wheel viewport -2.5
mouse hwheel graph 1
mouse click "button:Save and quit"
mouse leave
"""


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--graph", help="a graph file from `sensegraph record`")
    args = parser.parse_args()
    motions()
    urdfs()
    side_files()
    graphs(args.graph)
    conditions()
    ui_scripts()


if __name__ == "__main__":
    main()
