// The two nearest-node indexes: hand cases, then a property test that they always agree.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/graph/kd_tree_index.h"
#include "core/graph/linear_scan_index.h"

namespace sg {
namespace {

template <class Index>
void hand_cases() {
  // (0,0), (1,0), (0,1) against (0.6, 0.6): all three at max-norm distance 0.6.
  Index index(StateMetric(2, 0.0));
  EXPECT_FALSE(index.nearest(std::vector<double>{0.0, 0.0}));  // empty
  const std::vector<double> points = {0, 0, 1, 0, 0, 1};
  index.add_many(points);
  const std::vector<double> query = {0.6, 0.6};
  EXPECT_EQ(index.nearest(query), (Neighbour{0, 0.6}));  // tie: the smaller index
  EXPECT_EQ(index.nearest(query, [](std::size_t i) { return i != 0; }), (Neighbour{1, 0.6}));
  EXPECT_FALSE(index.nearest(query, [](std::size_t) { return false; }));
  EXPECT_EQ(index.nearest(std::vector<double>{0.9, -0.2}), (Neighbour{1, 0.2}));
  EXPECT_THROW(index.nearest(std::vector<double>{0.0}), std::invalid_argument);
  EXPECT_THROW(index.add_many(std::vector<double>{1.0, 2.0, 3.0}), std::invalid_argument);

  // Periodic time (period 10): time 0.2 is 0.7 from 9.5 around the cycle, 2.8 from 3.
  Index cyclic(StateMetric(2, 10.0));
  cyclic.add_many(std::vector<double>{0.0, 3.0, 0.0, 9.5});
  const auto around = cyclic.nearest(std::vector<double>{0.0, 0.2});
  EXPECT_EQ(around->index, 1u);
  EXPECT_NEAR(around->distance, 0.7, 1e-12);
}

TEST(LinearScanIndex, HandCases) {
  hand_cases<LinearScanIndex>();
}
TEST(KdTreeIndex, HandCases) {
  hand_cases<KdTreeIndex>();
}

TEST(KdTreeIndex, BuffersRecentPointsAndRebuildsInBatches) {
  KdTreeIndex index(StateMetric(3, 0.0));
  for (int i = 0; i < 64; ++i) index.add(std::vector<double>{1.0 * i, 0.0, 0.0});
  EXPECT_EQ(index.tree_size(), 0u);  // still within the 64-point buffer
  index.add(std::vector<double>{64.0, 0.0, 0.0});
  EXPECT_EQ(index.tree_size(), 65u);
  EXPECT_EQ(index.buffer_size(), 0u);
  index.add(std::vector<double>{-3.0, 0.0, 0.0});
  EXPECT_EQ(index.buffer_size(), 1u);
  EXPECT_EQ(index.nearest(std::vector<double>{-2.0, 0.0, 0.0}), (Neighbour{65, 1.0}));
  EXPECT_EQ(index.nearest(std::vector<double>{30.2, 0.0, 0.0})->index, 30u);
}

// One random scenario: a point cloud, a metric, a predicate, a sequence of adds and queries.
struct Scenario {
  std::mt19937_64 rng;
  std::size_t dimension;
  double period;  // normalised time period, 0 = not periodic
  std::vector<double> points;

  explicit Scenario(std::uint64_t seed) : rng(seed) {
    dimension = std::uniform_int_distribution<std::size_t>(2, 60)(rng);
    period = coin(0.5) ? std::uniform_real_distribution<double>(1.0, 100.0)(rng) : 0.0;
  }
  bool coin(double p) { return std::uniform_real_distribution<double>(0.0, 1.0)(rng) < p; }
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  }

  // Clustered (noisy points around a few centres), uniform, or coarse values full of ties;
  // the time coordinate kept in [0, period) for a periodic metric.
  std::vector<double> make_points(std::size_t n, int style) {
    std::vector<double> out;
    std::vector<std::vector<double>> centres(1 + rng() % 5);
    for (auto& c : centres) {
      c.resize(dimension);
      for (double& x : c) x = uniform(-10.0, 10.0);
    }
    std::normal_distribution<double> noise(0.0, uniform(0.01, 2.0));
    for (std::size_t i = 0; i < n; ++i) {
      if (!points.empty() && coin(0.1)) {  // an exact duplicate of an earlier point
        const std::size_t j = rng() % (points.size() / dimension);
        out.insert(out.end(), points.begin() + j * dimension, points.begin() + (j + 1) * dimension);
        continue;
      }
      const auto& c = centres[rng() % centres.size()];
      for (std::size_t k = 0; k < dimension; ++k) {
        double x = style == 0   ? c[k] + noise(rng)
                   : style == 1 ? uniform(-10.0, 10.0)
                                : std::round(uniform(-2.0, 2.0));
        if (k + 1 == dimension && period > 0.0) {
          x = std::fmod(std::fabs(x) * period / 10.0, period);
        }
        out.push_back(x);
      }
    }
    return out;
  }
};

TEST(NearestNodeIndexProperty, TreeAndScanAgreeOnRandomGraphs) {
  int queries = 0, accepted_none = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    Scenario s(seed);
    const StateMetric metric(s.dimension, s.period);
    LinearScanIndex scan(metric);
    KdTreeIndex tree(metric, 1 + s.rng() % 16);
    const int style = static_cast<int>(s.rng() % 3);
    // Sizes spread over orders of magnitude, most small.
    const auto target = static_cast<std::size_t>(std::exp(s.uniform(0.0, std::log(2500.0))));
    // About eight rounds of queries while the index grows.
    const std::size_t stride = std::max<std::size_t>(1, target / 8);
    std::size_t steps = 0;
    while (s.points.size() / s.dimension < target) {
      // Grow by a batch or by single points, as a recorder would.
      const std::size_t batch = s.coin(0.3) ? 1 + s.rng() % 200 : 1;
      const std::vector<double> more = s.make_points(batch, style);
      s.points.insert(s.points.end(), more.begin(), more.end());
      if (batch == 1) {
        scan.add(more);
        tree.add(more);
      } else {
        scan.add_many(more);
        tree.add_many(more);
      }
      if (++steps % stride != 0) continue;
      // Query near a data point, at a data point, or anywhere; with a random predicate.
      for (int q = 0; q < 10; ++q) {
        std::vector<double> query = s.make_points(1, style);
        if (s.coin(0.3)) {
          const std::size_t j = s.rng() % (s.points.size() / s.dimension);
          std::copy_n(s.points.begin() + j * s.dimension, s.dimension, query.begin());
        }
        AcceptFn accept;
        const std::uint64_t modulus = 1 + s.rng() % 5, rest = s.rng() % modulus;
        switch (s.rng() % 4) {
          case 0:
            break;
          case 1:
            accept = [=](std::size_t i) { return i % modulus == rest; };
            break;
          case 2:
            accept = [](std::size_t) { return false; };
            break;
          default: {
            const std::size_t cut = s.rng() % (s.points.size() / s.dimension + 1);
            accept = [=](std::size_t i) { return i >= cut; };
          }
        }
        const auto a = scan.nearest(query, accept);
        const auto b = tree.nearest(query, accept);
        ASSERT_EQ(a.has_value(), b.has_value()) << "seed " << seed;
        ++queries;
        if (!a) {
          ++accepted_none;
          continue;
        }
        ASSERT_EQ(a->index, b->index) << "seed " << seed << " dimension " << s.dimension;
        ASSERT_EQ(a->distance, b->distance) << "seed " << seed;
      }
    }
  }
  EXPECT_GT(queries, 2000);
  EXPECT_LT(accepted_none, queries / 2);
}

}  // namespace
}  // namespace sg
