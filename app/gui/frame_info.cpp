#include "app/gui/frame_info.h"

#include <nlohmann/json.hpp>

#include "keyframes/io/atomic_file.h"

namespace sg {

namespace {

nlohmann::json rect(const PanelRect& r) {
  return {{"x", r.x}, {"y", r.y}, {"w", r.w}, {"h", r.h}};
}

}  // namespace

std::string frame_info_json(const FrameInfo& info) {
  nlohmann::json j;
  j["viewport"] = rect(info.viewport);
  j["graph"] = rect(info.graph);
  j["viewport_source"] = info.viewport_source;
  j["viewport_drawn"] = info.viewport_drawn;
  j["graph_canvas_drawn"] = info.graph_canvas_drawn;
  j["graph_nodes"] = info.graph_nodes;
  j["graph_edges"] = info.graph_edges;
  j["graph_trace"] = info.graph_trace;
  j["selected_node"] = info.selected_node ? nlohmann::json(*info.selected_node) : nullptr;
  j["document"] = info.document;
  j["messages"] = info.messages;
  j["sim"] = {{"job", info.sim_job}, {"running", info.sim_running}, {"paused", info.sim_paused}};
  j["help"] = info.help;
  j["selected_key"] = info.selected_key ? nlohmann::json(*info.selected_key) : nullptr;
  j["keys"] = info.keys;
  j["playhead"] = info.playhead;
  j["modal"] = info.modal.empty() ? nlohmann::json(nullptr) : nlohmann::json(info.modal);
  if (!info.dialog_folder.empty())
    j["dialog"] = {{"folder", info.dialog_folder},
                   {"entries", info.dialog_entries},
                   {"selected", info.dialog_selected}};
  j["graph_edges_shown"] = info.graph_edges_shown;
  j["route"] = {{"nodes", info.route_nodes},
                {"current", info.route_current ? nlohmann::json(*info.route_current) : nullptr},
                {"playing", info.route_playing}};
  j["search_found"] = info.search_found;
  j["tooltip"] = info.tooltip_node ? nlohmann::json{{"node", *info.tooltip_node},
                                                    {"rect", rect(info.tooltip)},
                                                    {"thumbnail", info.tooltip_thumbnail}}
                                   : nlohmann::json(nullptr);
  nlohmann::json nodes = nlohmann::json::array();
  for (const DrawnNode& n : info.nodes)
    nodes.push_back({{"id", n.id},
                     {"x", n.x},
                     {"y", n.y},
                     {"radius", n.radius},
                     {"state", node_state_name(n.state)},
                     {"hue", n.hue},
                     {"time", n.time},
                     {"current", n.current}});
  j["nodes"] = std::move(nodes);
  nlohmann::json widgets = nlohmann::json::object();
  for (const auto& [name, r] : info.widgets) widgets[name] = rect(r);
  j["widgets"] = std::move(widgets);
  return j.dump(1) + "\n";
}

void write_frame_info(const FrameInfo& info, const std::string& path) {
  write_file_atomically(path, frame_info_json(info));
}

}  // namespace sg
