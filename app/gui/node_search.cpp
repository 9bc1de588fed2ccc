#include "app/gui/node_search.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

namespace sg {

namespace {

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool starts_with_ci(std::string_view s, std::string_view prefix) {
  if (s.size() < prefix.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[i])) != prefix[i]) return false;
  return true;
}

bool ends_with_ci(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && starts_with_ci(s.substr(s.size() - suffix.size()), suffix);
}

bool whole(std::string_view s, double& out) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return !s.empty() && r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(out);
}

NodeSearch by_id(const MotionGraph& graph, std::string_view digits) {
  NodeSearch out;
  NodeId id = 0;
  const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), id);
  if (r.ec != std::errc() || r.ptr != digits.data() + digits.size() || id >= graph.node_count()) {
    if (graph.node_count() == 0) {
      out.message = "the graph has no nodes";
      return out;
    }
    out.message = "no node ";
    out.message += digits;
    out.message += ": the graph has nodes 0-";
    out.message += std::to_string(graph.node_count() - 1);
    return out;
  }
  out.nodes.push_back(id);
  out.message = "node " + std::to_string(id);
  return out;
}

NodeSearch by_time(const MotionGraph& graph, double t) {
  NodeSearch out;
  if (graph.node_count() == 0) {
    out.message = "the graph has no nodes";
    return out;
  }
  const double period = graph.metadata().period;
  auto distance = [&](double node_time) {
    double d = std::abs(node_time - t);
    if (period > 0) {
      d = std::fmod(d, period);
      d = std::min(d, period - d);
    }
    return d;
  };
  double best = std::numeric_limits<double>::infinity();
  for (const Node& n : graph.nodes()) best = std::min(best, distance(n.time));
  for (const Node& n : graph.nodes())
    if (distance(n.time) <= best + 1e-6) out.nodes.push_back(n.id);
  char text[128];
  const double found = graph.node(out.nodes.front()).time;
  if (out.nodes.size() == 1)
    std::snprintf(text, sizeof text, "node %zu, t = %.3f s", out.nodes.front(), found);
  else
    std::snprintf(text, sizeof text, "%zu nodes at t = %.3f s", out.nodes.size(), found);
  out.message = text;
  return out;
}

}  // namespace

NodeSearch search_nodes(const MotionGraph& graph, std::string_view query) {
  std::string_view q = trimmed(query);
  if (q.empty()) return {{}, ""};
  if (q.front() == '#') q = trimmed(q.substr(1));
  const bool digits_only =
      !q.empty() && q.find_first_not_of("0123456789") == std::string_view::npos;
  if (digits_only) return by_id(graph, q);

  // A time: "t=0.8", "t 0.8", "0.8s", "800 ms", "0.8".
  std::string_view t = q;
  bool said_time = false;
  if (starts_with_ci(t, "t")) {
    t = trimmed(t.substr(1));
    if (!t.empty() && t.front() == '=') t = trimmed(t.substr(1));
    said_time = true;
  }
  double scale = 1;
  if (ends_with_ci(t, "ms")) {
    t = trimmed(t.substr(0, t.size() - 2));
    scale = 0.001;
    said_time = true;
  } else if (ends_with_ci(t, "s")) {
    t = trimmed(t.substr(0, t.size() - 1));
    said_time = true;
  }
  double value = 0;
  if (whole(t, value) && (said_time || t.find('.') != std::string_view::npos))
    return by_time(graph, value * scale);
  NodeSearch none;
  none.message = "not a node id or a time: '";
  none.message += trimmed(query);
  none.message += "' (try 12, t=0.8 or 0.8s)";
  return none;
}

}  // namespace sg
