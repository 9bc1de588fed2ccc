// "At each sampling time we need to search the closest node" (Sec. II-B): the one query both
// the recorder and the player make, behind one interface so that the paper's O(P) scan and a
// tree for large graphs are interchangeable and can be checked against each other.
//
// Points are normalised states (see Normaliser), identified by the order they were added in,
// which is the node id. Answers are exact and deterministic: the smallest distance under the
// StateMetric, ties broken by the smaller index, in every implementation.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <span>

#include "core/graph/state_metric.h"

namespace sg {

struct Neighbour {
  std::size_t index = 0;
  double distance = 0.0;
  bool operator==(const Neighbour&) const = default;
};

// Restricts a query to the points for which it returns true (e.g. the player's virtual-time
// rule). An empty function accepts every point.
using AcceptFn = std::function<bool(std::size_t)>;

class NearestNodeIndex {
 public:
  explicit NearestNodeIndex(StateMetric metric) : metric_(metric) {}
  virtual ~NearestNodeIndex() = default;
  NearestNodeIndex(const NearestNodeIndex&) = delete;
  NearestNodeIndex& operator=(const NearestNodeIndex&) = delete;

  const StateMetric& metric() const { return metric_; }
  virtual std::size_t size() const = 0;

  // Adds one point of metric().dimension() coordinates; its index is the previous size().
  void add(std::span<const double> point);
  void add(const Eigen::VectorXd& point) {
    add(std::span<const double>(point.data(), point.size()));
  }
  // Adds points.size() / dimension points stored one after another; cheaper than repeated
  // add() for a tree, which then builds once.
  void add_many(std::span<const double> points);

  // The nearest accepted point, or nothing when no point is accepted (or the index is empty).
  // Throws std::invalid_argument for a query of the wrong dimension.
  std::optional<Neighbour> nearest(std::span<const double> query,
                                   const AcceptFn& accept = {}) const;
  std::optional<Neighbour> nearest(const Eigen::VectorXd& query,
                                   const AcceptFn& accept = {}) const {
    return nearest(std::span<const double>(query.data(), query.size()), accept);
  }

 private:
  // Implementations receive whole points and queries of the right dimension.
  virtual void append(std::span<const double> points) = 0;
  virtual std::optional<Neighbour> find_nearest(const double* query,
                                                const AcceptFn& accept) const = 0;

  StateMetric metric_;
};

enum class IndexKind { LinearScan, KdTree };

std::unique_ptr<NearestNodeIndex> make_nearest_node_index(IndexKind kind, StateMetric metric);

}  // namespace sg
