// The kneeling robot's physical expectations, measured: it stays put, its touch sensors carry
// its weight on hands and knees, half the mass halves that force, a push slides it far only on
// low friction, and a servo turns the head no faster than its speed limit; and the crawl left
// to roll down a 45 degree slope holds together for 12 s. The physics tests
// (tests/core/test_physics.cpp) assert these limits at the default setting; the time-step study
// (core/experiment/timestep_study.h) measures them for every solver setting it compares, and a
// setting that fails one is not a candidate.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "core/robot/robot_model.h"
#include "core/sim/simulation.h"
#include "keyframes/motion.h"

namespace sg {

// Hands and knees: thighs vertical, shins flat on the floor, feet pointed back, arms straight
// down to the floor, the torso pitched forward by kKneelPitchDeg. Built from the built-in
// humanoid's joint names (l_/r_ hip, knee, ankle and shoulder pitch).
inline constexpr double kKneelPitchDeg = 75.0;
Eigen::VectorXd kneeling_pose(const RobotModel& robot);
Eigen::Vector3d kneeling_rpy();

// The limits, shared by the tests and the study.
namespace kneeling_limit {
inline constexpr double kCreep = 2e-3;                // m of COM travel in 5 s
inline constexpr double kHoldError = M_PI / 180.0;    // rad, every joint after 6 s
inline constexpr double kWeightTolerance = 0.05;      // FSR sum within 5 % of m g
inline constexpr double kLimbShare = 0.2;             // hands and shins each > 20 % of m g
inline constexpr double kHalfMassTolerance = 0.025;   // force ratio within 0.5 +- 0.025
inline constexpr double kReferenceSlide = 0.01;       // m, pushed at the reference friction
inline constexpr double kSlipperySlide = 0.05;        // m, pushed at friction 0.1, at least
inline constexpr double kSlipperyOverReference = 10;  // and ten times the reference slide
inline constexpr double kNeckSpeedMargin = 1e-3;      // rad over max_speed * 50 ms
inline constexpr double kNeckReach = 0.01;            // rad from the target after 1.05 s
}  // namespace kneeling_limit

struct KneelingChecks {
  double creep_m = 0;          // COM travel in 5 s after settling 1 s on flat ground
  double hold_error_rad = 0;   // largest |encoder - kneeling posture| at the end of that
  double weight_fraction = 0;  // mean FSR sum over 0.5 s after 1.5 s, over m g
  double hands_fraction = 0, shins_fraction = 0;  // of m g, at the end of that window
  double trunk_force_n = 0;                       // torso, pelvis and head FSRs
  double half_mass_force_ratio = 0;               // FSR sum at mass=0.5 over at full mass
  double slide_reference_m = 0;                   // x travel after a 6 N, 0.4 s push at the torso
  double slide_slippery_m = 0;                    // the same at friction=0.1
  double neck_after_50ms_rad = 0;                 // neck yaw 50 ms after a step to 0.6 rad
  double neck_speed_bound_rad = 0;                // what its no-load speed allows in 50 ms
  double neck_after_1s_rad = 0;                   // 1 s later
  // The crawl left to roll down a 45 degree slope (tests/core/test_blow_up.cpp): the run must
  // last its 12 s without an error. Empty when it did; else the run's error.
  std::string slope_roll_error;
  std::string error;  // a check's simulation blew up: the setting fails them all

  // The limits above this measurement breaks, one line each; empty when it passes all.
  std::vector<std::string> failures() const;
};

// The humanoid's checks at `config` (its dt, iterations and over-relaxation; seed as given).
// `crawl` is the motion of the slope check.
// A simulation that blows up ends the checks there, with its message in `error`.
KneelingChecks measure_kneeling_checks(const RobotModel& humanoid, const Motion& crawl,
                                       const SimConfig& config);

// The parts, for the tests. Each builds a kneeling robot on `condition` at `config`.
Simulation kneeling_simulation(const RobotModel& humanoid, const std::string& condition,
                               const SimConfig& config);
// Steps for `seconds` (rounded to whole steps) and returns the mean FSR sum over them.
double step_for(Simulation& sim, double seconds);
// After settling 1 s, 6 N forward at the torso for 0.4 s, then 1 s free: the x travel.
double slide_after_push(const RobotModel& humanoid, const std::string& condition,
                        const SimConfig& config);

}  // namespace sg
