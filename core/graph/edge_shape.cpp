#include "core/graph/edge_shape.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sg {

void EdgeShape::add_traversal(const double* targets, std::size_t samples, std::size_t joints) {
  if (samples < 2 || joints == 0) return;
  const auto n = static_cast<Eigen::Index>(joints);
  if (count_ > 0 && offsets_.rows() != n)
    throw std::invalid_argument("EdgeShape: a traversal of " + std::to_string(joints) +
                                " joints, the shape has " + std::to_string(offsets_.rows()));
  const Eigen::Map<const Eigen::MatrixXd> held(targets, n, static_cast<Eigen::Index>(samples));
  const Eigen::VectorXd first = held.col(0);
  const Eigen::VectorXd last = held.col(held.cols() - 1);
  const double span = static_cast<double>(samples - 1);
  Eigen::MatrixXd traversal(n, kSegments - 1);
  for (int k = 1; k < kSegments; ++k) {
    const double f = static_cast<double>(k) / kSegments;
    // The targets at fraction f, between the samples around it.
    const double position = f * span;
    const auto i = static_cast<Eigen::Index>(std::min(std::floor(position), span - 1));
    const double w = position - static_cast<double>(i);
    const Eigen::VectorXd at = (1.0 - w) * held.col(i) + w * held.col(i + 1);
    traversal.col(k - 1) = at - (first + f * (last - first));
  }
  if (count_ == 0) offsets_ = Eigen::MatrixXd::Zero(n, kSegments - 1);
  ++count_;
  offsets_ += (traversal - offsets_) / static_cast<double>(count_);  // the running mean
}

void EdgeShape::set(Eigen::MatrixXd offsets, std::int64_t count) {
  if (offsets.cols() != kSegments - 1)
    throw std::invalid_argument("EdgeShape: " + std::to_string(offsets.cols()) +
                                " knots, expected " + std::to_string(kSegments - 1));
  if (count <= 0) throw std::invalid_argument("EdgeShape: the count must be > 0");
  offsets_ = std::move(offsets);
  count_ = count;
}

Eigen::VectorXd EdgeShape::offset_at(double fraction, Eigen::Index joints) const {
  if (empty()) return Eigen::VectorXd::Zero(joints);
  const double position = std::clamp(fraction, 0.0, 1.0) * kSegments;
  const int i = std::min(static_cast<int>(std::floor(position)), kSegments - 1);
  const double w = position - i;
  // Knot k's offset: 0 at the ends, column k - 1 inside.
  const auto knot = [&](int k) -> Eigen::VectorXd {
    if (k <= 0 || k >= kSegments) return Eigen::VectorXd::Zero(offsets_.rows());
    return offsets_.col(k - 1);
  };
  return (1.0 - w) * knot(i) + w * knot(i + 1);
}

}  // namespace sg
