#include "core/experiment/sweep_parameters.h"

#include <limits>

namespace sg {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A servo parameter set on every joint alike; read from the first joint.
SweepParameter servo(std::string name, std::string unit, std::string help,
                     double ServoParams::*field, double min) {
  return {std::move(name),
          std::move(unit),
          std::move(help),
          SweepAffects::Robot,
          min,
          kInf,
          false,
          [field](const StudySettings& s) {
            return s.robot.joints.empty() ? 0.0 : s.robot.joints.front().servo.*field;
          },
          [field](StudySettings& s, double v) {
            for (RobotJoint& j : s.robot.joints) j.servo.*field = v;
          }};
}

SweepParameter flag(std::string name, std::string help, bool PlayerParams::*field) {
  return {std::move(name),
          "0/1",
          std::move(help),
          SweepAffects::Replay,
          0,
          1,
          true,
          [field](const StudySettings& s) { return s.replay.player.*field ? 1.0 : 0.0; },
          [field](StudySettings& s, double v) { s.replay.player.*field = v != 0.0; }};
}

std::vector<SweepParameter> make_parameters() {
  std::vector<SweepParameter> p;
  p.push_back(
      servo("servo.kp", "N m/rad", "proportional gain of every servo", &ServoParams::kp, 1e-6));
  p.push_back(servo("servo.ki", "N m/(rad s)",
                    "integral gain of every servo (PID, with anti-windup); 0: P servo",
                    &ServoParams::ki, 0));
  p.push_back(servo("servo.kd", "N m s/rad", "extra damping of every servo beyond back-EMF",
                    &ServoParams::kd, 0));
  p.push_back(
      servo("servo.friction", "N m", "gearbox friction of every servo", &ServoParams::friction, 0));
  p.push_back(servo("servo.max_torque", "N m", "stall torque of every servo",
                    &ServoParams::max_torque, 1e-6));
  p.push_back({"sensor.fsr_time_constant", "s", "FSR low-pass time constant (0: raw forces)",
               SweepAffects::Robot, 0, 1, false,
               [](const StudySettings& s) { return s.robot.sensors.fsr_time_constant; },
               [](StudySettings& s, double v) { s.robot.sensors.fsr_time_constant = v; }});
  p.push_back({"state.Delta", "", "the node threshold Delta (normalised units)",
               SweepAffects::Graph, 0.01, 100, false,
               [](const StudySettings& s) { return s.record.Delta; },
               [](StudySettings& s, double v) { s.record.Delta = v; }});
  p.push_back({"state.force_sigma_scale", "",
               "multiplies the FSR sigma of the state normalisation (3 sigma, Sec. II-A); 1e6 "
               "leaves the forces out",
               SweepAffects::Graph, 1e-3, 1e9, false,
               [](const StudySettings& s) { return s.record.fsr_sigma_scale; },
               [](StudySettings& s, double v) { s.record.fsr_sigma_scale = v; }});
  p.push_back({"state.time_scale", "s",
               "seconds per normalised time unit (the paper's 50 ms): a node spans +-Delta "
               "times it",
               SweepAffects::Graph, 1e-4, 100, false,
               [](const StudySettings& s) { return s.record.time_scale; },
               [](StudySettings& s, double v) { s.record.time_scale = v; }});
  p.push_back({"state.sample_period", "s", "sensor sampling period (a whole number of steps)",
               SweepAffects::Graph, 1e-4, 1, false,
               [](const StudySettings& s) { return s.record.sample_period; },
               [](StudySettings& s, double v) { s.record.sample_period = v; }});
  p.push_back({"record.executions", "", "periods recorded into the graph", SweepAffects::Graph, 1,
               10000, true,
               [](const StudySettings& s) { return static_cast<double>(s.record.executions); },
               [](StudySettings& s, double v) { s.record.executions = static_cast<int>(v); }});
  p.push_back({"record.continuous", "0/1",
               "record a periodic motion as one long run (1) or one run from rest per period (0)",
               SweepAffects::Graph, 0, 1, true,
               [](const StudySettings& s) { return s.record.continuous_periodic ? 1.0 : 0.0; },
               [](StudySettings& s, double v) { s.record.continuous_periodic = v != 0.0; }});
  p.push_back({"record.warmup_periods", "",
               "periods of a continuous recording played before the recorder sees them",
               SweepAffects::Graph, 0, 100, true,
               [](const StudySettings& s) { return static_cast<double>(s.record.warmup_periods); },
               [](StudySettings& s, double v) { s.record.warmup_periods = static_cast<int>(v); }});
  p.push_back({"record.under_condition", "0/1",
               "record each condition's graph under that condition (1) or on flat ground (0, the "
               "paper)",
               SweepAffects::Graph, 0, 1, true,
               [](const StudySettings& s) { return s.record_under_condition ? 1.0 : 0.0; },
               [](StudySettings& s, double v) { s.record_under_condition = v != 0.0; }});
  p.push_back({"player.T_C", "s", "duration of the commands issued outside Delta",
               SweepAffects::Replay, 1e-3, 10, false,
               [](const StudySettings& s) { return s.replay.player.T_C; },
               [](StudySettings& s, double v) { s.replay.player.T_C = v; }});
  p.push_back({"player.Theta", "s", "the restart threshold Theta; -1: 90 % of the period",
               SweepAffects::Replay, -1, 1e6, false,
               [](const StudySettings& s) { return s.replay.player.Theta; },
               [](StudySettings& s, double v) { s.replay.player.Theta = v; }});
  p.push_back(flag("player.reach_from_targets",
                   "reach commands start from the last targets (1) or the sensed angles (0)",
                   &PlayerParams::reach_from_targets));
  p.push_back(
      flag("player.command_recorded_targets",
           "commands go to the targets recorded with each node (1) or its encoder angles (0)",
           &PlayerParams::command_recorded_targets));
  p.push_back(flag("player.reach_takes_time_ahead",
                   "a reach lasts its target's time ahead of t* when shorter than T_C (1) or "
                   "T_C always (0)",
                   &PlayerParams::reach_takes_time_ahead));
  p.push_back(flag("player.edge_shape",
                   "edge commands follow the recorded targets' shape (1) or a straight line "
                   "between the nodes' targets (0)",
                   &PlayerParams::edge_shape));
  p.push_back(flag("player.advancing_state_time",
                   "the state's time is t* + time since the command (1) or t* frozen (0)",
                   &PlayerParams::advancing_state_time));
  p.push_back({"player.pruned", "0/1", "replay the pruned graph (1) or the full graph (0)",
               SweepAffects::Replay, 0, 1, true,
               [](const StudySettings& s) { return s.pruned ? 1.0 : 0.0; },
               [](StudySettings& s, double v) { s.pruned = v != 0.0; }});
  p.push_back({"open_loop.tempo", "", "the open-loop baseline plays q(K t) (play --tempo)",
               SweepAffects::OpenLoop, 0.05, 20, false,
               [](const StudySettings& s) { return s.open_loop_tempo; },
               [](StudySettings& s, double v) { s.open_loop_tempo = v; }});
  // eta(v) of the servo noise (Sec. III-C), the genes of `sensegraph tune-noise`.
  const auto eta_gene = [&](const char* name, const char* unit, const char* help, double max,
                            double EtaParams::*field) {
    p.push_back({name, unit, help, SweepAffects::Runs, 0, max, false,
                 [field](const StudySettings& s) { return s.eta.*field; },
                 [field](StudySettings& s, double v) { s.eta.*field = v; }});
  };
  eta_gene("noise.alpha", "rad", "servo noise sigma at and below v_alpha (eta(v), Sec. III-C)", 1,
           &EtaParams::alpha);
  eta_gene("noise.beta", "rad", "servo noise sigma at v_beta", 1, &EtaParams::beta);
  eta_gene("noise.gamma", "rad", "servo noise sigma at and above v_gamma", 1, &EtaParams::gamma);
  eta_gene("noise.v_alpha", "cm/s", "velocity up to which the noise is alpha", 100,
           &EtaParams::v_alpha);
  eta_gene("noise.v_beta", "cm/s", "velocity where the noise is beta", 100, &EtaParams::v_beta);
  eta_gene("noise.v_gamma", "cm/s", "velocity from which the noise is gamma", 100,
           &EtaParams::v_gamma);
  // The reflex baseline's gains (torso_reflex_source.h), tuned by
  // docs/future_work/tune_reflex.py.
  const auto reflex = [&](const char* name, const char* unit, const char* help, double min,
                          double max, double ReflexGains::*field) {
    p.push_back({name, unit, help, SweepAffects::Reflex, min, max, false,
                 [field](const StudySettings& s) { return s.reflex.*field; },
                 [field](StudySettings& s, double v) { s.reflex.*field = v; }});
  };
  reflex("reflex.roll_kp", "rad/rad",
         "reflex baseline: hip and shoulder roll command per rad of torso roll", -100, 100,
         &ReflexGains::roll_kp);
  reflex("reflex.roll_kd", "rad s/rad", "reflex baseline: roll command per rad/s of torso roll",
         -100, 100, &ReflexGains::roll_kd);
  reflex("reflex.pitch_kp", "rad/rad",
         "reflex baseline: hip and shoulder pitch command per rad of torso pitch error", -100, 100,
         &ReflexGains::pitch_kp);
  reflex("reflex.pitch_kd", "rad s/rad",
         "reflex baseline: pitch command per rad/s of torso elevation", -100, 100,
         &ReflexGains::pitch_kd);
  reflex("reflex.pitch_time_constant", "s",
         "reflex baseline: the slow mean of the torso elevation the pitch error is taken from",
         1e-3, 1e3, &ReflexGains::pitch_time_constant);
  p.push_back({"sim.friction", "", "reference Coulomb friction robot/ground (conditions scale it)",
               SweepAffects::Robot, 1e-3, 100, false,
               [](const StudySettings& s) { return s.config.friction; },
               [](StudySettings& s, double v) { s.config.friction = v; }});
  return p;
}

}  // namespace

const std::vector<SweepParameter>& sweep_parameters() {
  static const std::vector<SweepParameter> parameters = make_parameters();
  return parameters;
}

const SweepParameter* find_sweep_parameter(const std::string& name) {
  for (const SweepParameter& p : sweep_parameters())
    if (p.name == name) return &p;
  return nullptr;
}

}  // namespace sg
