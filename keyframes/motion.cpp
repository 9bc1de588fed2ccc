#include "keyframes/motion.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "keyframes/interpolation.h"

namespace sg {

namespace {

constexpr Interpolation kAllInterpolations[] = {Interpolation::Step, Interpolation::Linear,
                                                Interpolation::Cubic};

// The keys of a motion as an endless sequence: for a loop, index -1 is the last key one period
// earlier and index keys.size() the first key one period later, which is what makes the
// segment across the seam and the cubic tangents at both ends use the wrapped neighbours.
class KeySequence {
 public:
  explicit KeySequence(const Motion& motion) : motion_(motion), count_(std::ssize(motion.keys)) {}

  double time(std::ptrdiff_t k) const {
    const std::ptrdiff_t laps = floor_div(k);
    return motion_.keys[static_cast<std::size_t>(k - laps * count_)].time +
           static_cast<double>(laps) * motion_.period;
  }

  const std::vector<double>& angles(std::ptrdiff_t k) const {
    const Key& key = motion_.keys[static_cast<std::size_t>(k - floor_div(k) * count_)];
    if (key.angles.size() != motion_.joints.size()) {
      throw std::invalid_argument("Motion::sample: a key of '" + motion_.name + "' has " +
                                  std::to_string(key.angles.size()) + " angles for " +
                                  std::to_string(motion_.joints.size()) + " joints");
    }
    return key.angles;
  }

  // Slope of joint j at key k for the cubic segments. A motion that does not loop starts and
  // ends at rest: it holds its first and last poses outside the keys, so a zero end slope is
  // what keeps q(t) C1 there too.
  double tangent(std::ptrdiff_t k, std::size_t j) const {
    if (!motion_.loop && (k == 0 || k == count_ - 1)) return 0;
    const double h_before = time(k) - time(k - 1);
    const double h_after = time(k + 1) - time(k);
    const double y = angles(k)[j];
    return monotone_tangent(h_before, (y - angles(k - 1)[j]) / h_before, h_after,
                            (angles(k + 1)[j] - y) / h_after);
  }

 private:
  std::ptrdiff_t floor_div(std::ptrdiff_t k) const {
    return k >= 0 ? k / count_ : -((-k + count_ - 1) / count_);
  }

  const Motion& motion_;
  std::ptrdiff_t count_;
};

Eigen::VectorXd to_vector(const std::vector<double>& angles) {
  return Eigen::Map<const Eigen::VectorXd>(angles.data(), std::ssize(angles));
}

}  // namespace

std::string_view interpolation_name(Interpolation interp) {
  switch (interp) {
    case Interpolation::Step:
      return "step";
    case Interpolation::Linear:
      return "linear";
    case Interpolation::Cubic:
      return "cubic";
  }
  return "invalid";
}

std::optional<Interpolation> interpolation_from_name(std::string_view name) {
  for (Interpolation interp : kAllInterpolations) {
    if (interpolation_name(interp) == name) return interp;
  }
  return std::nullopt;
}

Eigen::VectorXd Motion::sample(double t) const {
  if (std::isnan(t)) throw std::invalid_argument("Motion::sample: t is NaN");
  if (keys.empty()) return Eigen::VectorXd::Zero(std::ssize(joints));
  const KeySequence sequence(*this);
  if (loop) {
    if (!std::isfinite(t)) throw std::invalid_argument("Motion::sample: t is infinite in a loop");
    if (!(period > 0) || !std::isfinite(period)) {
      throw std::invalid_argument("Motion::sample: loop period is not a positive number");
    }
    // fmod is exact, so a t inside [0, period) comes back unchanged and key times stay exact.
    double local = std::fmod(t, period);
    if (local < 0) local += period;
    if (local >= period) local = 0;  // a tiny negative remainder rounded up to period
    if (local < keys.front().time) local += period;  // on the seam segment after the last key
    t = local;
  } else if (t <= keys.front().time) {
    return to_vector(sequence.angles(0));
  } else if (t >= keys.back().time) {
    return to_vector(sequence.angles(std::ssize(keys) - 1));
  }
  if (keys.size() == 1) return to_vector(sequence.angles(0));

  const auto after = std::upper_bound(keys.begin(), keys.end(), t,
                                      [](double time, const Key& key) { return time < key.time; });
  const std::ptrdiff_t i = std::max<std::ptrdiff_t>(0, after - keys.begin() - 1);
  const Key& key = keys[static_cast<std::size_t>(i)];
  const std::vector<double>& y0 = sequence.angles(i);
  if (t == key.time || key.interp == Interpolation::Step) return to_vector(y0);

  const std::vector<double>& y1 = sequence.angles(i + 1);
  const double h = sequence.time(i + 1) - key.time;
  const double s = (t - key.time) / h;
  Eigen::VectorXd q(std::ssize(joints));
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const auto row = static_cast<Eigen::Index>(j);
    if (key.interp == Interpolation::Linear) {
      q[row] = lerp(y0[j], y1[j], s);
    } else {
      q[row] =
          monotone_hermite(y0[j], y1[j], sequence.tangent(i, j), sequence.tangent(i + 1, j), h, s);
    }
  }
  return q;
}

double Motion::duration() const {
  if (loop) return period;
  return keys.empty() ? 0.0 : keys.back().time;
}

int Motion::joint_index(std::string_view joint) const {
  const auto it = std::find(joints.begin(), joints.end(), joint);
  return it == joints.end() ? -1 : static_cast<int>(it - joints.begin());
}

}  // namespace sg
