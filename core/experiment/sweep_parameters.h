// The named parameters of `sensegraph sweep` (and of the robustness study, docs/robustness.md):
// every recorder, player, servo and state setting a run depends on, each with its unit, its
// default and how it is applied to a StudySettings. `sensegraph sweep --list` prints them.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/experiment/graph_runs.h"
#include "core/experiment/torso_reflex_source.h"
#include "core/robot/robot_model.h"
#include "core/sim/simulation.h"

namespace sg {

// Everything one cell of a sweep runs with: the robot (its servos and sensors), the solver, the
// recording of the graph and the replay through it.
struct StudySettings {
  RobotModel robot;  // servo parameters are read from its first joint
  SimConfig config;
  RecordOptions record;
  ReplayOptions replay;
  bool pruned = true;            // replay the pruned graph (the paper's suggestion) or the full one
  double open_loop_tempo = 1.0;  // the open-loop baseline plays q(K t) (RunOptions::tempo)
  EtaParams eta = EtaParams::paper();  // servo noise eta(v), both modes (RunOptions::eta)
  // Record each condition's graph under that condition (a diagnostic of the robustness study:
  // is a row lost for want of knowledge of it?) instead of on flat ground, as the paper does.
  bool record_under_condition = false;
  // The gains of the sensory-feedback baseline (reflex jobs only; torso_reflex_source.h).
  ReflexGains reflex = chosen_reflex_gains();
};

// What a parameter changes: the robot or the solver (every run: open-loop, the recording and
// the replay), only the open-loop baseline, the recording (so the graph and its replays), or
// only the replay. A sweep records one graph per combination of the Robot and Graph kinds and
// runs open-loop once per combination of the Robot and OpenLoop kinds.
// Runs: every open-loop run and replay, not the recording (the servo noise's eta(v)).
// Reflex: only the sensory-feedback baseline (reflex jobs), which a sweep does not run.
enum class SweepAffects { Robot, OpenLoop, Graph, Replay, Runs, Reflex };

struct SweepParameter {
  std::string name;  // "servo.ki"
  std::string unit;  // "N m/(rad s)", "" for a count, "0/1" for a switch
  std::string help;
  SweepAffects affects;
  double min, max;     // accepted values (inclusive)
  bool whole = false;  // only whole numbers (counts and switches)
  std::function<double(const StudySettings&)> get;
  std::function<void(StudySettings&, double)> set;
};

const std::vector<SweepParameter>& sweep_parameters();
// nullptr when there is no parameter of that name.
const SweepParameter* find_sweep_parameter(const std::string& name);

}  // namespace sg
