#include "render/edge_splines.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "render/graphviz_session.h"

extern char** environ;

namespace sg {

namespace {

constexpr double kRouterPointsPerInch = 72.0;
// An octagon whose corners lie on the node's circle: the router keeps edges off it, and it
// stays inside the circle, so obstacles never overlap where the layout kept circles apart.
const double kOctagonWidth = std::cos(M_PI / 8);

bool parse_number(std::string_view text, double& out) {
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, out);
  return r.ec == std::errc() && r.ptr == end && std::isfinite(out);
}

bool parse_point(std::string_view text, LayoutPoint& p) {
  const std::size_t comma = text.find(',');
  return comma != std::string_view::npos && parse_number(text.substr(0, comma), p.x) &&
         parse_number(text.substr(comma + 1), p.y);
}

// The DOT text neato routes: the layout's node places pinned (-n2 reads "pos" in points), one
// edge per pair of nodes, named by the index of the graph edge it stands for.
std::string routing_dot(const MotionGraph& graph, const GraphLayout& layout,
                        const std::vector<bool>& routed) {
  std::ostringstream dot;
  dot << "digraph routes {\n"
         "graph [splines=true, esep=\"+1.5\"];\n"
         "node [shape=octagon, fixedsize=true, label=\"\"];\n"
         "edge [arrowsize=0.6];\n";
  char line[160];
  for (const NodePlacement& p : layout.nodes) {
    std::snprintf(line, sizeof line, "n%zu [pos=\"%.3f,%.3f\", width=%.4f, height=%.4f];\n", p.id,
                  p.centre.x, p.centre.y, kOctagonWidth * p.width / kRouterPointsPerInch,
                  kOctagonWidth * p.height / kRouterPointsPerInch);
    dot << line;
  }
  for (EdgeId i = 0; i < graph.edge_count(); ++i) {
    if (!routed[i]) continue;
    const Edge& e = graph.edge(i);
    std::snprintf(line, sizeof line, "n%zu -> n%zu [id=\"e%zu\"];\n", e.from, e.to, i);
    dot << line;
  }
  dot << "}\n";
  return dot.str();
}

// A file that is removed when this goes.
struct TempFile {
  std::string path;
  ~TempFile() {
    std::error_code ec;
    if (!path.empty()) std::filesystem::remove(path, ec);
  }
};

// Runs `neato -n2 -Tdot -o out in`, output and messages discarded; empty on success, else why.
std::string run_neato(const std::string& in, const std::string& out, double timeout_s,
                      const std::function<bool()>& cancel) {
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&files, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&files, 2, "/dev/null", O_WRONLY, 0);
  std::vector<std::string> args = {"neato", "-n2", "-Tdot", "-o", out, in};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "neato", &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (spawned != 0)
    return "cannot run neato (the graphviz package): " + std::string(strerror(spawned));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int status = 0;
  for (;;) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0) return "lost the neato process";
    if (cancel && cancel()) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return "cancelled";
    }
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      char why[64];
      std::snprintf(why, sizeof why, "the spline router took over %.0f s", timeout_s);
      return why;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  if (WIFSIGNALED(status))
    return "the spline router crashed (signal " + std::to_string(WTERMSIG(status)) + ")";
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return "the spline router failed (exit " + std::to_string(WEXITSTATUS(status)) + ")";
  return "";
}

// The reverse edge's curve: the pair's route backwards, from its tail (the routed edge's
// arrow tip) to its head.
EdgeCurve reversed(const EdgeCurve& c, NodeId from, NodeId to) {
  EdgeCurve r;
  r.from = from;
  r.to = to;
  r.bezier.assign(c.bezier.rbegin(), c.bezier.rend());
  if (c.has_arrow_tip && !r.bezier.empty()) r.bezier.front() = c.arrow_tip;
  return r;
}

}  // namespace

std::optional<EdgePos> parse_edge_pos(std::string_view pos) {
  pos = pos.substr(0, pos.find(';'));
  EdgePos out;
  std::size_t i = 0;
  while (i < pos.size()) {
    while (i < pos.size() && std::isspace(static_cast<unsigned char>(pos[i]))) ++i;
    std::size_t j = i;
    while (j < pos.size() && !std::isspace(static_cast<unsigned char>(pos[j]))) ++j;
    if (j == i) break;
    std::string_view token = pos.substr(i, j - i);
    i = j;
    LayoutPoint p;
    if (token.size() > 2 && (token[0] == 'e' || token[0] == 's') && token[1] == ',') {
      if (!parse_point(token.substr(2), p)) return std::nullopt;
      (token[0] == 'e' ? out.has_end : out.has_start) = true;
      (token[0] == 'e' ? out.end : out.start) = p;
    } else {
      if (!parse_point(token, p)) return std::nullopt;
      out.bezier.push_back(p);
    }
  }
  if (out.bezier.size() < 4 || (out.bezier.size() - 1) % 3 != 0) return std::nullopt;
  return out;
}

SplineRouting route_edge_splines(const MotionGraph& graph, GraphLayout& layout, double timeout_s,
                                 const std::function<bool()>& cancel) {
  layout.edges.assign(graph.edge_count(), EdgeCurve{});
  // Each pair a->b, b->a once: the edge made first is routed, the other follows it back.
  std::vector<bool> routed(graph.edge_count(), true);
  std::vector<std::optional<EdgeId>> partner(graph.edge_count());
  for (EdgeId i = 0; i < graph.edge_count(); ++i) {
    const Edge& e = graph.edge(i);
    layout.edges[i].from = e.from;
    layout.edges[i].to = e.to;
    if (const auto back = graph.find_edge(e.to, e.from); back && *back < i) {
      routed[i] = false;
      partner[i] = *back;
    }
  }
  SplineRouting result;
  if (graph.edge_count() == 0) return result;
  if (layout.nodes.size() != graph.node_count()) {
    result.problem = "the layout does not place every node";
    return result;
  }
  const std::string folder = std::filesystem::temp_directory_path().string();
  std::string pattern = (std::filesystem::path(folder) / "sensegraph-splines-XXXXXX").string();
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  const int fd = mkstemp(buffer.data());
  if (fd < 0) {
    result.problem = "cannot make a temporary file for the spline router";
    return result;
  }
  TempFile in{buffer.data()}, out{in.path + ".dot"};
  const std::string dot = routing_dot(graph, layout, routed);
  const bool written = write(fd, dot.data(), dot.size()) == static_cast<ssize_t>(dot.size());
  close(fd);
  if (!written) {
    result.problem = "cannot write the spline router's input";
    return result;
  }
  result.problem = run_neato(in.path, out.path, timeout_s, cancel);
  if (!result.problem.empty()) return result;
  std::ifstream file(out.path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  try {
    read_dot(text, [&](Agraph_t* g) {
      // neato moves the drawing so that its bounding box starts at the origin: the shift
      // that takes a node back to where the layout has it takes the curves there too.
      LayoutPoint shift;
      for (Agnode_t* n = agfstnode(g); n; n = agnxtnode(g, n)) {
        const std::string name = agnameof(n);
        NodeId id = 0;
        LayoutPoint at;
        if (name.size() < 2 ||
            std::from_chars(name.data() + 1, name.data() + name.size(), id).ec != std::errc() ||
            id >= layout.nodes.size() || !parse_point(attribute(n, "pos"), at))
          continue;
        shift = {layout.nodes[id].centre.x - at.x, layout.nodes[id].centre.y - at.y};
        break;
      }
      auto moved = [&](LayoutPoint p) { return LayoutPoint{p.x + shift.x, p.y + shift.y}; };
      for (Agnode_t* n = agfstnode(g); n; n = agnxtnode(g, n))
        for (Agedge_t* e = agfstout(g, n); e; e = agnxtout(g, e)) {
          const std::string id = attribute(e, "id");
          EdgeId index = 0;
          if (id.size() < 2 || id[0] != 'e' ||
              std::from_chars(id.data() + 1, id.data() + id.size(), index).ec != std::errc() ||
              index >= graph.edge_count() || !routed[index])
            continue;
          const std::optional<EdgePos> pos = parse_edge_pos(attribute(e, "pos"));
          if (!pos) continue;
          EdgeCurve& c = layout.edges[index];
          c.bezier.clear();
          for (const LayoutPoint& p : pos->bezier) c.bezier.push_back(moved(p));
          c.has_arrow_tip = pos->has_end;
          c.arrow_tip = moved(pos->end);
        }
    });
  } catch (const std::exception& e) {
    result.problem = e.what();
    return result;
  }
  for (EdgeId i = 0; i < graph.edge_count(); ++i)
    if (partner[i] && !layout.edges[*partner[i]].bezier.empty())
      layout.edges[i] = reversed(layout.edges[*partner[i]], graph.edge(i).from, graph.edge(i).to);
  for (const EdgeCurve& c : layout.edges) result.routed += !c.bezier.empty();
  return result;
}

}  // namespace sg
