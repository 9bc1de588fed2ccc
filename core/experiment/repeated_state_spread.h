// How far apart the readings of one state are (issue 16, item 3): the normaliser of Sec. II-A
// divides every sensor by 3 times its stated sigma, which assumes that the readings of one
// state lie within +-3 sigma of it, so that two readings of it lie within Delta = 2 of each
// other. This observer measures it on an open-loop run of a periodic motion: the states one
// period apart at the same phase are (nearly) the same state, so their readings' difference
// is the sensors' noise plus what the motion itself does not repeat, which the true values
// (Simulation::true_joint_angles, true_fsr_forces) measure alone.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/experiment/run_loop.h"
#include "core/robot/robot_model.h"

namespace sg {

struct RepeatedStateSpread {
  // Standard deviation of one reading about its state, in stated sigmas: the RMS over the
  // channels and phases of (x(k+1) - x(k)) / sqrt(2), readings and true values.
  double encoder_reading = 0, encoder_true = 0;
  double fsr_reading = 0, fsr_true = 0;
  // Share of the pairs of states one period apart, at the same phase, that lie farther than
  // Delta apart in the normalised space (infinity norm over the sensors; their time is equal).
  double beyond_delta_reading = 0, beyond_delta_true = 0;
  long pairs = 0;
};

class RepeatedStateObserver : public RunObserver {
 public:
  // Samples every sample_steps steps from the start of period skip_periods on (the crawl
  // from rest takes its first steps first).
  RepeatedStateObserver(const RobotModel& robot, long period_steps, long sample_steps, double Delta,
                        int skip_periods);
  bool after_step(const Simulation& sim, long steps_done) override;
  RepeatedStateSpread result() const;

 private:
  // Per phase: the previous period's normalised state, readings and true values.
  struct Phase {
    Eigen::VectorXd reading, truth;
  };
  double angle_scale_, force_scale_;  // 1 / (3 sigma)
  long period_steps_, sample_steps_, skip_steps_;
  double Delta_;
  std::vector<Phase> phases_;
  double enc_reading_sq_ = 0, enc_true_sq_ = 0, fsr_reading_sq_ = 0, fsr_true_sq_ = 0;
  long enc_n_ = 0, fsr_n_ = 0, pairs_ = 0, beyond_reading_ = 0, beyond_true_ = 0;
};

}  // namespace sg
