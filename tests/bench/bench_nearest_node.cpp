// Nearest-node search at the real state dimension: 22 joint angles + 28 FSR forces + time
// = 51 normalised coordinates, periodic time. Both indexes, 10^3 to 10^5 nodes.
//
// Data (normalised units, so a sensor's error sigma is 1/3 of a unit):
//  - motion: what a recorder sees. A periodic motion's states lie near a closed 1-D curve (one
//    lap per cycle). Each of 100 recorded passes is displaced from the curve along a few
//    smooth modes (runs of one motion differ by a handful of dynamic effects -- how far the
//    lateral swing has damped, a slip -- not independently in every sensor), plus sensor
//    noise of sigma 1/3 on every coordinate. Queries come from a fresh pass.
//  - motion_isotropic: the same curve, but every pass displaced independently in all 50
//    sensor coordinates (sigma 2) with noise sigma 0.7: a tube as thick as the nearest-node
//    distance in every direction, much harder for any exact method.
//  - uniform: the 51-D box filled evenly: no structure for a tree to use, the honest worst
//    case.
//
// BM_Speedup runs the same queries through both indexes and reports scan time / tree time.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include "core/graph/kd_tree_index.h"
#include "core/graph/linear_scan_index.h"

namespace sg {
namespace {

constexpr std::size_t kJoints = 22, kFsrs = 28, kDim = kJoints + kFsrs + 1;
constexpr double kPeriod = 80.0;  // a 4 s cycle at the paper's 50 ms time scale
constexpr std::size_t kQueries = 1000;

enum class Data { Motion, MotionIsotropic, Uniform };

StateMetric metric() {
  return StateMetric(kDim, kPeriod);
}

// A smooth closed curve in the normalised space, phase s in [0, 1): joints swing by up to 30
// units (0.45 rad at a 5 mrad encoder sigma), each FSR is pressed during part of the cycle.
class Curve {
 public:
  explicit Curve(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (std::size_t k = 0; k < kJoints + kFsrs; ++k) {
      amplitude_[k] = k < kJoints ? 5.0 + 25.0 * u(rng) : 10.0 + 20.0 * u(rng);
      phase_[k] = u(rng);
      harmonic_[k] = 0.3 * u(rng);
    }
  }
  void at(double s, double* out) const {
    const double two_pi = 2.0 * std::numbers::pi;
    for (std::size_t k = 0; k < kJoints + kFsrs; ++k) {
      const double x = std::sin(two_pi * (s + phase_[k])) +
                       harmonic_[k] * std::sin(2.0 * two_pi * (s + phase_[k]));
      // FSRs read only pushing forces: zero for the part of the cycle a surface is free.
      out[k] = amplitude_[k] * (k < kJoints ? x : std::max(0.0, x));
    }
    out[kDim - 1] = s * kPeriod;
  }

 private:
  double amplitude_[kJoints + kFsrs], phase_[kJoints + kFsrs], harmonic_[kJoints + kFsrs];
};

// n points (row-major) and kQueries queries.
struct Dataset {
  std::vector<double> points, queries;
};

// How recorded passes differ from the curve.
struct PassModel {
  int modes;            // displacement along this many random smooth modes (0: isotropic)
  double displacement;  // sigma of each mode's (or each coordinate's) displacement
  double noise;         // sigma of the per-sample sensor noise
};

void motion_points(const Curve& curve, const PassModel& model, std::mt19937_64& rng, std::size_t n,
                   std::size_t passes, std::vector<double>& out) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  // The modes are fixed directions (the same for every pass) whose weight varies smoothly
  // over the cycle.
  std::mt19937_64 mode_rng(99);
  std::vector<std::vector<double>> directions(static_cast<std::size_t>(model.modes));
  for (auto& direction : directions) {
    for (std::size_t k = 0; k + 1 < kDim; ++k) direction.push_back(gauss(mode_rng));
  }
  const std::size_t per_pass = (n + passes - 1) / passes;
  double p[kDim], offset[kDim];
  std::vector<double> weight(directions.size());
  for (std::size_t pass = 0; out.size() < n * kDim; ++pass) {
    for (double& o : offset) o = directions.empty() ? model.displacement * gauss(rng) : 0.0;
    for (double& w : weight) w = model.displacement * gauss(rng);
    for (std::size_t i = 0; i < per_pass && out.size() < n * kDim; ++i) {
      const double s = u(rng);
      curve.at(s, p);
      for (std::size_t k = 0; k + 1 < kDim; ++k) {
        double x = p[k] + offset[k] + model.noise * gauss(rng);
        for (std::size_t m = 0; m < directions.size(); ++m) {
          x += weight[m] * directions[m][k] * std::sin(2.0 * std::numbers::pi * (s + 0.3 * m));
        }
        out.push_back(x);
      }
      out.push_back(p[kDim - 1]);
    }
  }
}

const Dataset& dataset(Data data, std::size_t n) {
  static std::map<std::pair<int, std::size_t>, Dataset> cache;
  auto [it, fresh] = cache.try_emplace({static_cast<int>(data), n});
  Dataset& d = it->second;
  if (!fresh) return d;
  std::mt19937_64 rng(12345);
  if (data == Data::Uniform) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (auto* v : {&d.points, &d.queries}) {
      const std::size_t count = v == &d.points ? n : kQueries;
      for (std::size_t i = 0; i < count; ++i) {
        for (std::size_t k = 0; k + 1 < kDim; ++k) v->push_back(30.0 * u(rng));
        v->push_back(kPeriod * u(rng));
      }
    }
    return d;
  }
  const Curve curve(rng);
  const PassModel model =
      data == Data::Motion ? PassModel{3, 3.0, 1.0 / 3.0} : PassModel{0, 2.0, 0.7};
  motion_points(curve, model, rng, n, 100, d.points);
  motion_points(curve, model, rng, kQueries, 1, d.queries);
  return d;
}

std::unique_ptr<NearestNodeIndex> build(IndexKind kind, const Dataset& d) {
  auto index = make_nearest_node_index(kind, metric());
  index->add_many(d.points);
  return index;
}

// Range arguments: {points, data (0 motion, 1 motion_isotropic, 2 uniform)}.
Data data_of(const benchmark::State& state) {
  return static_cast<Data>(state.range(1));
}

template <IndexKind kind>
void BM_Build(benchmark::State& state) {
  const Dataset& d = dataset(data_of(state), static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(build(kind, d));
}

template <IndexKind kind>
void BM_Query(benchmark::State& state) {
  const Dataset& d = dataset(data_of(state), static_cast<std::size_t>(state.range(0)));
  const auto index = build(kind, d);
  std::size_t q = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        index->nearest(std::span<const double>(d.queries.data() + q * kDim, kDim)));
    q = (q + 1) % kQueries;
  }
  state.SetItemsProcessed(state.iterations());
}

// Same queries, both indexes, checked to agree; reports the time ratio.
void BM_Speedup(benchmark::State& state) {
  const Dataset& d = dataset(data_of(state), static_cast<std::size_t>(state.range(0)));
  const auto scan = build(IndexKind::LinearScan, d);
  const auto tree = build(IndexKind::KdTree, d);
  using Clock = std::chrono::steady_clock;
  double scan_s = 0.0, tree_s = 0.0;
  for (auto _ : state) {
    for (std::size_t q = 0; q < kQueries; ++q) {
      const std::span<const double> query(d.queries.data() + q * kDim, kDim);
      const auto t0 = Clock::now();
      const auto a = scan->nearest(query);
      const auto t1 = Clock::now();
      const auto b = tree->nearest(query);
      const auto t2 = Clock::now();
      if (a != b) state.SkipWithError("the indexes disagree");
      scan_s += std::chrono::duration<double>(t1 - t0).count();
      tree_s += std::chrono::duration<double>(t2 - t1).count();
    }
  }
  const double queries = static_cast<double>(state.iterations() * kQueries);
  state.counters["scan_us"] = 1e6 * scan_s / queries;
  state.counters["tree_us"] = 1e6 * tree_s / queries;
  state.counters["speedup"] = scan_s / tree_s;
}

void sizes(benchmark::internal::Benchmark* b) {
  for (int data : {0, 1, 2}) {
    for (int n : {1000, 10000, 100000}) b->Args({n, data});
  }
  b->ArgNames({"points", "data"});
}

BENCHMARK(BM_Build<IndexKind::LinearScan>)->Apply(sizes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Build<IndexKind::KdTree>)->Apply(sizes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Query<IndexKind::LinearScan>)->Apply(sizes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Query<IndexKind::KdTree>)->Apply(sizes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Speedup)->Apply(sizes)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace sg
