// The time-step study's verdicts on hand-made results (what counts as a departure from the
// finest setting, which setting is the cheapest within tolerance), and one small real study.
#include <gtest/gtest.h>

#include "core/experiment/timestep_study.h"
#include "robot_fixture.h"

namespace sg {
namespace {

StudyConditionRuns runs(const std::string& condition, double v, double se, double roll) {
  StudyConditionRuns c;
  c.condition = condition;
  c.velocity_mean = c.velocity_min = c.velocity_max = v;
  c.velocity_se = se;
  c.roll_variance_mean = roll;
  c.roll_variance_se = 1e-5;
  return c;
}

// A kneeling check set that passes: every measured value inside its limit.
KneelingChecks passing_checks() {
  KneelingChecks good;
  good.weight_fraction = 1.0;
  good.hands_fraction = good.shins_fraction = 0.3;
  good.half_mass_force_ratio = 0.5;
  good.slide_slippery_m = 0.1;
  good.neck_speed_bound_rad = 0.3;
  good.neck_after_50ms_rad = 0.29;
  good.neck_after_1s_rad = 0.6;
  return good;
}

SettingResult row(double dt, int iterations, double w, double v_flat, double v_rough,
                  double se_rough = 0.01) {
  SettingResult r;
  r.setting = {dt, iterations, w};
  r.conditions = {runs("flat", v_flat, 0.01, 1e-3), runs("rough", v_rough, se_rough, 2e-3)};
  r.graph_recorded = true;
  r.pruned_nodes = 50;
  r.checks = passing_checks();
  return r;
}

TimestepStudy study_of(std::vector<SettingResult> rows) {
  TimestepStudy s;
  for (const SettingResult& r : rows) s.options.settings.push_back(r.setting);
  s.results = std::move(rows);
  return s;
}

TEST(TimestepStudy, ASettingLikeTheReferenceHasNoDeviations) {
  const SettingResult ref = row(0.0005, 80, 1.3, 8.6, 1.0);
  EXPECT_TRUE(study_deviations(row(0.001, 20, 1.3, 8.7, 1.02), ref, {}).empty());
}

TEST(TimestepStudy, AVelocityBeyondToleranceIsADeviationUnlessTheSeedsScatterExplainsIt) {
  const SettingResult ref = row(0.0005, 80, 1.3, 8.6, 1.0);
  const std::vector<std::string> d = study_deviations(row(0.001, 10, 1.3, 3.9, 1.0), ref, {});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].find("flat: v -54.7 %"), std::string::npos) << d[0];
  // 20 % lower on rough terrain: a deviation with a tight scatter, none with a wide one.
  EXPECT_EQ(study_deviations(row(0.001, 10, 1.3, 8.6, 0.8, 0.01), ref, {}).size(), 1u);
  SettingResult wide_ref = row(0.0005, 80, 1.3, 8.6, 1.0, 0.3);
  EXPECT_TRUE(study_deviations(row(0.001, 10, 1.3, 8.6, 0.8, 0.3), wide_ref, {}).empty());
}

TEST(TimestepStudy, FailedRunsMissingGraphsAndKneelingFailuresAreDeviations) {
  const SettingResult ref = row(0.0005, 80, 1.3, 8.6, 1.0);
  SettingResult r = row(0.004, 5, 1.3, 8.6, 1.0);
  r.conditions[1].failed = 2;
  r.graph_recorded = false;
  r.graph_note = "the 2 ms sensor sample period is not a whole number of steps";
  r.checks.creep_m = 0.05;
  const std::vector<std::string> d = study_deviations(r, ref, {});
  ASSERT_GE(d.size(), 3u);
  EXPECT_EQ(d[0], "rough: 2 runs failed");
  EXPECT_EQ(d[1], "no graph: the 2 ms sensor sample period is not a whole number of steps");
  EXPECT_NE(d[2].find("kneeling: kneeling robot creeps"), std::string::npos) << d[2];
}

TEST(TimestepStudy, TheCheapestSettingWithinToleranceIsChosen) {
  ASSERT_TRUE(passing_checks().failures().empty());
  std::vector<SettingResult> rows = {
      row(0.0005, 80, 1.3, 8.6, 1.0),  // the reference
      row(0.001, 20, 1.3, 8.7, 1.0),   // 20 sweeps/ms
      row(0.002, 20, 1.8, 8.7, 1.0),   // 10 sweeps/ms
      row(0.001, 10, 1.8, 8.7, 1.0),   // 10 sweeps/ms, smaller step
      row(0.002, 10, 1.8, 4.0, 1.0),   // 5 sweeps/ms, but too slow
  };
  const TimestepStudy s = study_of(rows);
  EXPECT_EQ(cheapest_within_tolerance(s, {}), 2);
  const std::string md = timestep_study_markdown(s, {});
  EXPECT_NE(md.find("Cheapest within tolerance: **dt 2 ms, 20 it, w 1.8**"), std::string::npos)
      << md;
  // None passes: none is chosen.
  for (SettingResult& r : rows) r.checks.creep_m = 1;
  EXPECT_EQ(cheapest_within_tolerance(study_of(rows), {}), -1);
}

TEST(TimestepStudy, ASmallStudyMeasuresEveryPart) {
  TimestepStudyOptions o;
  o.settings = {{0.001, 20, 1.3}, {0.002, 5, 1.3}};
  o.conditions = {"flat"};
  o.seeds = {101, 102};  // more seeds than recordings: each row still reads its own jobs
  o.duration = 9;
  o.record_executions = 2;
  o.record_seeds = 1;
  o.threads = 2;
  const TimestepStudy s = run_timestep_study(test::humanoid(), test::crawl_motion(), o);
  ASSERT_EQ(s.results.size(), 2u);
  const SettingResult& fine = s.results[0];
  EXPECT_GT(fine.real_time_factor, 0);
  EXPECT_TRUE(fine.graph_recorded);
  EXPECT_GT(fine.pruned_nodes, 0);
  // The default setting passes the physics tests' limits (they are the same checks).
  EXPECT_TRUE(fine.checks.failures().empty());
  EXPECT_GT(fine.checks.weight_fraction, 0.9);
  // 5 sweeps per ms cannot hold the kneeling robot still; it was measured, not left empty.
  const SettingResult& coarse = s.results[1];
  EXPECT_FALSE(coarse.checks.failures().empty());
  EXPECT_TRUE(coarse.checks.weight_fraction > 0 || !coarse.checks.error.empty());
  EXPECT_TRUE(coarse.graph_recorded);
  EXPECT_GT(coarse.pruned_nodes, 0);
  ASSERT_EQ(coarse.conditions.size(), 1u);
  EXPECT_EQ(coarse.conditions[0].failed, 0);
}

}  // namespace
}  // namespace sg
