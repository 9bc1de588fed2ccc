#include "app/gui/layout_alignment.h"

#include <Eigen/SVD>
#include <algorithm>
#include <limits>

namespace sg {

namespace {

Eigen::Vector2d point(const LayoutPoint& p) {
  return {p.x, p.y};
}

}  // namespace

LayoutBox node_bounds(const GraphLayout& layout) {
  if (layout.nodes.empty()) return {};
  constexpr double inf = std::numeric_limits<double>::infinity();
  LayoutBox b{inf, inf, -inf, -inf};
  for (const NodePlacement& n : layout.nodes) {
    b.x0 = std::min(b.x0, n.centre.x - n.width / 2);
    b.x1 = std::max(b.x1, n.centre.x + n.width / 2);
    b.y0 = std::min(b.y0, n.centre.y - n.height / 2);
    b.y1 = std::max(b.y1, n.centre.y + n.height / 2);
  }
  return b;
}

void align_layout(GraphLayout& layout, const GraphLayout& previous) {
  std::vector<Eigen::Vector2d> from, to;
  for (const NodePlacement& n : layout.nodes)
    if (const NodePlacement* p = previous.find(n.id)) {
      from.push_back(point(n.centre));
      to.push_back(point(p->centre));
    }
  if (from.empty()) return;
  Eigen::Vector2d from_mean = Eigen::Vector2d::Zero(), to_mean = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < from.size(); ++i) {
    from_mean += from[i];
    to_mean += to[i];
  }
  from_mean /= static_cast<double>(from.size());
  to_mean /= static_cast<double>(to.size());
  Eigen::Matrix2d rotation = Eigen::Matrix2d::Identity();
  if (from.size() >= 2) {
    Eigen::Matrix2d h = Eigen::Matrix2d::Zero();
    for (std::size_t i = 0; i < from.size(); ++i)
      h += (from[i] - from_mean) * (to[i] - to_mean).transpose();
    const Eigen::JacobiSVD<Eigen::Matrix2d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
    rotation = svd.matrixV() * svd.matrixU().transpose();
  }
  auto move = [&](LayoutPoint& p) {
    const Eigen::Vector2d q = rotation * (point(p) - from_mean) + to_mean;
    p.x = q.x();
    p.y = q.y();
  };
  for (NodePlacement& n : layout.nodes) move(n.centre);
  for (EdgeCurve& e : layout.edges) {
    for (LayoutPoint& p : e.bezier) move(p);
    move(e.arrow_tip);
  }
  layout.bounds = node_bounds(layout);
}

}  // namespace sg
