// A sensory-feedback baseline that needs no graph (the paper's Sec. IV: "a comparison with such
// controllers could be interesting"): the open-loop key-frame targets q(t) plus torso attitude
// reflexes in the manner of the "vestibulospinal reflex" of legged robots (Kimura, Fukuoka and
// Cohen, IJRR 26(5), 2007: the quadruped Tekken corrects its body roll through its hips):
// a PD law on the torso's tilt, read by a torso IMU, added to the key-frames' hip and
// shoulder joints. The key-frame clock runs as in
// open-loop (no phase resetting), so only the posture is corrected.
//
// The IMU is an extra sensor: the graph uses only encoders and FSRs. It is an ideal one here
// (the simulation's torso roll and elevation, without noise or drift); its rates are the
// angles' differences over one step.
//
//   roll error    e_r = torso_roll                       (0: level sideways)
//   pitch error   e_p = torso_elevation - slow mean of it (a first-order low-pass of
//                       pitch_time_constant: the gait's own mean pitch, and a slope's, is not an
//                       error, a pitch that changes within a stride is)
//   u_r = -(roll_kp e_r + roll_kd de_r/dt)     added to the four hip and shoulder roll joints
//                                              (+: the left limbs abduct, the right adduct)
//   u_p = -(pitch_kp e_p + pitch_kd de_p/dt)   added to both shoulder and hip pitch joints,
//                                              subtracted from the knees (the shin stays as the
//                                              key-frames put it, as make_crawl.py does)
//
// Joints the robot does not have (another robot's names) get no reflex. With every gain zero
// the targets are the key-frames' exactly (bit for bit), so the baseline is open-loop then.
#pragma once

#include <vector>

#include "core/experiment/keyframe_source.h"
#include "core/experiment/run_loop.h"
#include "keyframes/motion.h"

namespace sg {

// Rad of joint target per rad of torso tilt (kp) and per rad/s (kd). All zero by default: the
// key-frames unchanged; chosen_reflex_gains() is the setting the baseline plays.
struct ReflexGains {
  double roll_kp = 0;
  double roll_kd = 0;
  double pitch_kp = 0;
  double pitch_kd = 0;
  double pitch_time_constant = 2.0;  // s, the slow mean the pitch error is measured from

  bool zero() const { return roll_kp == 0 && roll_kd == 0 && pitch_kp == 0 && pitch_kd == 0; }
  bool operator==(const ReflexGains&) const = default;
};

// The setting chosen on the training seeds 1-5 (docs/future_work/tune_reflex.py; docs/
// future_work.md, section 5): the one setting the paper protocol's reflex column and
// `play --reflex` play in every condition. (In the .cpp, so a new choice rebuilds one file.)
ReflexGains chosen_reflex_gains();

class TorsoReflexSource : public TargetSource {
 public:
  // The key-frames are played at q(tempo t), as KeyFrameSource does. Throws
  // std::invalid_argument for a non-finite gain or a time constant <= 0.
  TorsoReflexSource(const Motion& motion, const RobotModel& robot, double dt, ReflexGains gains,
                    double tempo = 1.0);

  void begin(const Simulation& sim) override;
  const Eigen::VectorXd& targets(const Simulation& sim, long step) override;

  // The reflex's outputs at the last targets() call (rad; tests and plots).
  double roll_command() const { return u_roll_; }
  double pitch_command() const { return u_pitch_; }

  // The reflex on given IMU readings (rad), the core of begin() and targets(). reset: the
  // readings a run starts from (no rate yet; the slow mean starts there). commands: the roll
  // and pitch commands for the readings now, from the rates since the previous readings and
  // the slow mean of the readings before; then the readings join the slow mean.
  struct Commands {
    double roll = 0, pitch = 0;
  };
  void reset(double roll, double elevation);
  Commands commands(double roll, double elevation);

 private:
  KeyFrameSource keyframes_;
  ReflexGains gains_;
  double dt_;
  std::vector<int> roll_joints_, pitch_joints_, knee_joints_;
  double prev_roll_ = 0, prev_elevation_ = 0, mean_elevation_ = 0;
  double u_roll_ = 0, u_pitch_ = 0;
  Eigen::VectorXd q_;
};

}  // namespace sg
