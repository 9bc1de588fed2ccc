#include "keyframes/motion.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "keyframes/interpolation.h"

namespace sg {

namespace {

constexpr Interpolation kAllInterpolations[] = {Interpolation::Step, Interpolation::Linear,
                                                Interpolation::Cubic};

// The keys of a motion as an endless sequence: all of them, or the ones that set one joint
// (`subset`, indices into Motion::keys in time order). For a loop, index -1 is the last key
// one period earlier and index count() the first key one period later, which is what makes the
// segment across the seam and the cubic tangents at both ends use the wrapped neighbours.
class KeySequence {
 public:
  explicit KeySequence(const Motion& motion, const std::vector<std::size_t>* subset = nullptr)
      : motion_(motion),
        subset_(subset),
        count_(subset ? std::ssize(*subset) : std::ssize(motion.keys)) {}

  std::ptrdiff_t count() const { return count_; }

  const Key& key(std::ptrdiff_t k) const {
    const std::ptrdiff_t wrapped = k - floor_div(k) * count_;
    const std::size_t index =
        subset_ ? (*subset_)[static_cast<std::size_t>(wrapped)] : static_cast<std::size_t>(wrapped);
    return motion_.keys[index];
  }

  double time(std::ptrdiff_t k) const {
    return key(k).time + static_cast<double>(floor_div(k)) * motion_.period;
  }

  const std::vector<double>& angles(std::ptrdiff_t k) const {
    const Key& found = key(k);
    if (found.angles.size() != motion_.joints.size()) {
      throw std::invalid_argument("Motion::sample: a key of '" + motion_.name + "' has " +
                                  std::to_string(found.angles.size()) + " angles for " +
                                  std::to_string(motion_.joints.size()) + " joints");
    }
    return found.angles;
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

  // Joints [first, last) at time t, into q. For a loop, t lies in [0, period).
  void sample(double t, std::size_t first, std::size_t last, Eigen::VectorXd& q) const {
    const auto put = [&](const std::vector<double>& pose) {
      for (std::size_t j = first; j < last; ++j) q[static_cast<Eigen::Index>(j)] = pose[j];
    };
    if (motion_.loop) {
      if (t < time(0)) t += motion_.period;  // on the seam segment after the last key
    } else if (t <= time(0)) {
      return put(angles(0));
    } else if (t >= time(count_ - 1)) {
      return put(angles(count_ - 1));
    }
    if (count_ == 1) return put(angles(0));

    // The segment [time(i), time(i + 1)) that holds t.
    std::ptrdiff_t low = 0, high = count_;  // time(low) <= t < time(high)
    while (high - low > 1) {
      const std::ptrdiff_t mid = low + (high - low) / 2;
      (time(mid) <= t ? low : high) = mid;
    }
    const std::ptrdiff_t i = low;
    const Key& start = key(i);
    const std::vector<double>& y0 = angles(i);
    if (t == start.time || start.interp == Interpolation::Step) return put(y0);

    const std::vector<double>& y1 = angles(i + 1);
    const double h = time(i + 1) - start.time;
    const double s = (t - start.time) / h;
    for (std::size_t j = first; j < last; ++j) {
      const auto row = static_cast<Eigen::Index>(j);
      if (start.interp == Interpolation::Linear) {
        q[row] = lerp(y0[j], y1[j], s);
      } else {
        q[row] = monotone_hermite(y0[j], y1[j], tangent(i, j), tangent(i + 1, j), h, s);
      }
    }
  }

 private:
  std::ptrdiff_t floor_div(std::ptrdiff_t k) const {
    return k >= 0 ? k / count_ : -((-k + count_ - 1) / count_);
  }

  const Motion& motion_;
  const std::vector<std::size_t>* subset_;
  std::ptrdiff_t count_;
};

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
  if (loop) {
    if (!std::isfinite(t)) throw std::invalid_argument("Motion::sample: t is infinite in a loop");
    if (!(period > 0) || !std::isfinite(period)) {
      throw std::invalid_argument("Motion::sample: loop period is not a positive number");
    }
    // fmod is exact, so a t inside [0, period) comes back unchanged and key times stay exact.
    double local = std::fmod(t, period);
    if (local < 0) local += period;
    if (local >= period) local = 0;  // a tiny negative remainder rounded up to period
    t = local;
  }
  Eigen::VectorXd q(std::ssize(joints));
  if (!has_partial_keys()) {
    // Every key sets every joint: one sequence, one segment search for all of them.
    KeySequence(*this).sample(t, 0, joints.size(), q);
    return q;
  }
  std::vector<std::size_t> setting;  // the keys that set joint j
  for (std::size_t j = 0; j < joints.size(); ++j) {
    setting.clear();
    for (std::size_t k = 0; k < keys.size(); ++k) {
      if (keys[k].sets(j)) setting.push_back(k);
    }
    if (setting.empty()) {
      throw std::invalid_argument("Motion::sample: no key of '" + name + "' sets joint \"" +
                                  joints[j] + "\"");
    }
    KeySequence(*this, &setting).sample(t, j, j + 1, q);
  }
  return q;
}

bool Motion::has_partial_keys() const {
  return std::any_of(keys.begin(), keys.end(), [](const Key& key) { return !key.is_full(); });
}

std::size_t Key::set_count(std::size_t joints) const {
  if (set.empty()) return joints;
  return static_cast<std::size_t>(std::count(set.begin(), set.end(), true));
}

void normalise_key(Key& key) {
  if (std::all_of(key.set.begin(), key.set.end(), [](bool b) { return b; })) {
    key.set.clear();
    return;
  }
  for (std::size_t j = 0; j < key.set.size() && j < key.angles.size(); ++j) {
    if (!key.set[j]) key.angles[j] = 0;
  }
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
