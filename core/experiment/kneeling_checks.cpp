#include "core/experiment/kneeling_checks.h"

#include <cmath>
#include <sstream>

#include "core/experiment/open_loop_run.h"

namespace sg {

namespace {
constexpr double kDeg = M_PI / 180.0;
}

Eigen::VectorXd kneeling_pose(const RobotModel& r) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(r.joints.size()));
  auto set = [&](const std::string& name, double deg) { q[r.joint_index(name)] = deg * kDeg; };
  for (const std::string s : {"l_", "r_"}) {
    set(s + "hip_pitch", -kKneelPitchDeg);
    set(s + "knee_pitch", kKneelPitchDeg);
    set(s + "ankle_pitch", 80);
    set(s + "shoulder_pitch", -kKneelPitchDeg);
  }
  return q;
}

Eigen::Vector3d kneeling_rpy() {
  return Eigen::Vector3d(0, kKneelPitchDeg * kDeg, 0);
}

Simulation kneeling_simulation(const RobotModel& humanoid, const std::string& condition,
                               const SimConfig& config) {
  return Simulation(humanoid, Condition::parse(condition), config, kneeling_pose(humanoid),
                    kneeling_rpy());
}

double step_for(Simulation& sim, double seconds) {
  const long n = std::max(1L, std::lround(seconds / sim.config().dt));
  double sum = 0;
  for (long i = 0; i < n; ++i) {
    sim.step();
    sum += sim.fsr_forces().sum();
  }
  return sum / static_cast<double>(n);
}

double slide_after_push(const RobotModel& humanoid, const std::string& condition,
                        const SimConfig& config) {
  Simulation sim = kneeling_simulation(humanoid, condition, config);
  step_for(sim, 1.0);
  const Eigen::Vector3d start = sim.center_of_mass();
  // 6 N forward at the torso for 0.4 s: above the sliding threshold at friction 0.1 (~2.6 N),
  // below it at the reference friction. That threshold is about 7 N, not mu m g = 26 N: a push
  // at torso height unloads the knees (docs/simulation.md). ODE clears applied forces after
  // each step, so the force is applied before every one.
  const long steps = std::lround(0.4 / config.dt);
  for (long i = 0; i < steps; ++i) {
    sim.apply_root_force(Eigen::Vector3d(6, 0, 0));
    sim.step();
  }
  step_for(sim, 1.0);
  return sim.center_of_mass().x() - start.x();
}

namespace {

void measure(const RobotModel& humanoid, const Motion& crawl, const SimConfig& config,
             KneelingChecks& c) {
  const double weight = humanoid.total_mass() * 9.81;
  {
    Simulation sim = kneeling_simulation(humanoid, "flat", config);
    step_for(sim, 1.0);
    const Eigen::Vector3d start = sim.center_of_mass();
    step_for(sim, 5.0);
    c.creep_m = (sim.center_of_mass() - start).norm();
    c.hold_error_rad = (sim.true_joint_angles() - kneeling_pose(humanoid)).cwiseAbs().maxCoeff();
  }
  double full_force = 0;
  {
    Simulation sim = kneeling_simulation(humanoid, "flat", config);
    step_for(sim, 1.5);
    full_force = step_for(sim, 0.5);
    c.weight_fraction = full_force / weight;
    const std::vector<std::string> names = humanoid.fsr_names();
    double hands = 0, shins = 0;
    for (size_t i = 0; i < names.size(); ++i) {
      const double f = sim.fsr_forces()[static_cast<Eigen::Index>(i)];
      if (names[i].find("forearm") != std::string::npos) hands += f;
      if (names[i].find("shin") != std::string::npos) shins += f;
      if (names[i].rfind("torso", 0) == 0 || names[i].rfind("pelvis", 0) == 0 ||
          names[i].rfind("head", 0) == 0)
        c.trunk_force_n += f;
    }
    c.hands_fraction = hands / weight;
    c.shins_fraction = shins / weight;
  }
  {
    Simulation half = kneeling_simulation(humanoid, "mass=0.5", config);
    step_for(half, 1.5);
    c.half_mass_force_ratio = step_for(half, 0.5) / full_force;
  }
  c.slide_reference_m = slide_after_push(humanoid, "flat", config);
  c.slide_slippery_m = slide_after_push(humanoid, "friction=0.1", config);
  {
    Simulation sim = kneeling_simulation(humanoid, "flat", config);
    step_for(sim, 1.0);
    Eigen::VectorXd q = kneeling_pose(humanoid);
    const int neck = humanoid.joint_index("neck_yaw");
    q[neck] = 0.6;
    sim.set_servo_targets(q);
    step_for(sim, 0.05);
    c.neck_after_50ms_rad = sim.true_joint_angles()[neck];
    c.neck_speed_bound_rad = 0.05 * humanoid.joints[static_cast<size_t>(neck)].servo.max_speed;
    step_for(sim, 1.0);
    c.neck_after_1s_rad = sim.true_joint_angles()[neck];
  }
  {
    RunOptions o;
    o.duration = 12;
    o.keep_velocity_series = false;
    const RunResult r = run_open_loop(humanoid, crawl, Condition::parse("slope=-45"), config, o);
    if (!r.ok) c.slope_roll_error = r.error;
  }
}

}  // namespace

KneelingChecks measure_kneeling_checks(const RobotModel& humanoid, const Motion& crawl,
                                       const SimConfig& config) {
  KneelingChecks c;
  try {
    measure(humanoid, crawl, config, c);
  } catch (const SimulationError& e) {
    c.error = e.what();
  }
  return c;
}

std::vector<std::string> KneelingChecks::failures() const {
  namespace L = kneeling_limit;
  std::vector<std::string> out;
  if (!error.empty()) return {error};
  auto fail = [&](bool failed, const std::string& what, double value) {
    if (!failed) return;
    std::ostringstream s;
    s << what << " (" << value << ")";
    out.push_back(s.str());
  };
  fail(!(creep_m < L::kCreep), "kneeling robot creeps 2 mm or more in 5 s", creep_m);
  fail(!(hold_error_rad < L::kHoldError), "a joint is 1 degree or more off its target",
       hold_error_rad);
  fail(!(std::abs(weight_fraction - 1) <= L::kWeightTolerance),
       "touch sensors do not carry the weight within 5 %", weight_fraction);
  fail(!(hands_fraction > L::kLimbShare), "hands carry 20 % of the weight or less", hands_fraction);
  fail(!(shins_fraction > L::kLimbShare), "shins carry 20 % of the weight or less", shins_fraction);
  fail(trunk_force_n != 0, "the trunk touches the ground", trunk_force_n);
  fail(!(std::abs(half_mass_force_ratio - 0.5) <= L::kHalfMassTolerance),
       "half the mass does not halve the sensed force", half_mass_force_ratio);
  fail(!(std::abs(slide_reference_m) < L::kReferenceSlide),
       "a push slides the robot 1 cm or more at the reference friction", slide_reference_m);
  fail(!(slide_slippery_m > L::kSlipperySlide), "a push slides it 5 cm or less at friction 0.1",
       slide_slippery_m);
  fail(!(slide_slippery_m > L::kSlipperyOverReference * std::abs(slide_reference_m)),
       "friction 0.1 slides it less than ten times further", slide_slippery_m);
  fail(!(neck_after_50ms_rad < neck_speed_bound_rad + L::kNeckSpeedMargin),
       "the head turns faster than its servo's speed limit", neck_after_50ms_rad);
  fail(!(std::abs(neck_after_1s_rad - 0.6) < L::kNeckReach), "the head misses its target",
       neck_after_1s_rad);
  if (!slope_roll_error.empty())
    out.push_back("rolling down a 45 degree slope ends early: " + slope_roll_error);
  return out;
}

}  // namespace sg
