// The recorded shape of an edge's motor command. Sec. II-A approximates the command that
// causes a transition by "linear transitions between the angles stored in the nodes", which it
// takes to hold when the sampling is fast and Delta small. Our nodes span +-0.1 s of motion time
// (Delta = 2 at the paper's 50 ms time scale), and over that span the crawl's key-frame curves
// bend by up to 1-2 degrees from the straight line. That is little, but a crawl that slides is
// sensitive to it: through the ring of 18 nodes recorded at 10 % friction a replay goes 1.44 m
// in 120 s with straight edges and 3.21 m with their recorded shapes, where the open-loop crawl
// goes 3.59 m (docs/robustness.md, 3g). So an edge also keeps how the servo targets the
// recording held while on its tail bent away from the straight line between the targets at
// its two ends: offsets at kSegments - 1 evenly spaced interior fractions of the transition,
// averaged over the times the transition was taken. A replay that follows the edge adds them
// to the straight line (PlayerParams::edge_shape); at both ends the offset is 0, so the command
// still starts and ends at the nodes' targets (docs/interpretation.md).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>

namespace sg {

class EdgeShape {
 public:
  // 8 segments of a transition: the longest transitions of the crawl's graphs take 0.2 s, so
  // a knot every 25 ms or less, where its key-frames are 127 ms apart.
  static constexpr int kSegments = 8;

  bool empty() const { return count_ == 0; }
  // Traversals averaged into the offsets.
  std::int64_t count() const { return count_; }
  // Joints x (kSegments - 1): the offset at fraction k / kSegments is column k - 1, radians.
  const Eigen::MatrixXd& offsets() const { return offsets_; }

  // One traversal: the targets held at each of `samples` consecutive sensor samples (>= 2, at
  // equal intervals), from the sample that entered the tail to the one that entered the head,
  // joint-major: sample i's targets are targets[i * joints, (i + 1) * joints). Fewer than two
  // samples carry no shape and are ignored; another joint count than the first traversal's
  // throws std::invalid_argument.
  void add_traversal(const double* targets, std::size_t samples, std::size_t joints);

  // What a file holds: the mean offsets over `count` (> 0) traversals. Throws
  // std::invalid_argument for another column count than kSegments - 1 or count <= 0.
  void set(Eigen::MatrixXd offsets, std::int64_t count);

  // The offset a fraction (clamped to [0, 1]) of the way through the transition: piecewise
  // linear between the knots, 0 at both ends. Empty shape: a zero vector of `joints`.
  Eigen::VectorXd offset_at(double fraction, Eigen::Index joints) const;

  bool operator==(const EdgeShape&) const = default;

 private:
  Eigen::MatrixXd offsets_;
  std::int64_t count_ = 0;
};

}  // namespace sg
