// The experiment panel: the condition (Sec. III-B), seed, run counts and lengths; open-loop
// play, graph recording and graph replay; the graph in use; the live velocity v(t) and the
// last run's numbers.
#include <algorithm>
#include <cstring>

#include "app/gui/panels.h"
#include "core/experiment/metrics.h"
#include "core/sim/condition.h"

namespace sg {

namespace {

const char* const kPresets[] = {"flat", "friction=0.1", "mass=0.5", "slope=20", "rough", "noise"};
// Added on top of the condition set (with_condition_item): the future-work disturbances and
// real sensors (issue 16), timed for the app's runs of a few seconds.
const char* const kAdditions[] = {"push=20@5:left", "obstacle=0.01@0.3", "sensor_noise=1"};

// The condition as typed. The field keeps its text (GuiApp::condition_field) and is filled
// again when the condition changes elsewhere (a preset, the script).
void condition_field(GuiApp& app) {
  Experiment& ex = app.experiment;
  ConditionFieldState& f = app.condition_field;
  if (f.shown != ex.condition_text()) {
    std::snprintf(f.text.data(), f.text.size(), "%s", ex.condition_text().c_str());
    f.shown = ex.condition_text();
  }
  ImGui::SetNextItemWidth(-90);
  if (ImGui::InputText("condition", f.text.data(), f.text.size())) {
    ex.set_condition(f.text.data());
    f.shown = ex.condition_text();
  }
  for (std::size_t i = 0; i < std::size(kPresets); ++i) {
    if (i) ImGui::SameLine();
    if (ImGui::SmallButton(kPresets[i])) ex.set_condition(kPresets[i]);
  }
  ImGui::TextUnformatted("add:");
  for (const char* item : kAdditions) {
    ImGui::SameLine();
    if (ImGui::SmallButton(item)) ex.set_condition(with_condition_item(ex.condition_text(), item));
  }
  if (!ex.condition_error().empty())
    ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "%s", ex.condition_error().c_str());
}

void plot(const SimView& v) {
  const std::vector<float>& vel = v.velocity_cm_s;
  // The last 30 s at most, so a long run still shows detail.
  const std::size_t n = std::min<std::size_t>(vel.size(), 3000);
  const float* data = vel.data() + (vel.size() - n);
  // Scaled to the data's own range: v(t) averages over 4 s windows and changes slowly, so a
  // range from zero would draw a flat line along the top.
  float lo = n ? data[0] : 0.0f, hi = lo;
  for (std::size_t i = 0; i < n; ++i) {
    lo = std::min(lo, data[i]);
    hi = std::max(hi, data[i]);
  }
  const float margin = std::max(0.1f * (hi - lo), 0.05f);
  lo -= margin;
  hi += margin;
  char overlay[96];
  if (n)
    std::snprintf(overlay, sizeof overlay, "v(t) = %.2f cm/s   (%.2f to %.2f)", data[n - 1],
                  lo + margin, hi - margin);
  else
    std::snprintf(overlay, sizeof overlay, "v(t): from t = 2T on");
  // PlotLines takes no negative ("fill") width in ImGui 1.86: give it the pixels.
  ImGui::PlotLines("##v", data, static_cast<int>(n), 0, overlay, lo, hi,
                   ImVec2(ImGui::GetContentRegionAvail().x, 70));
}

void result(const SimView& v) {
  if (!v.result) return;
  const RunResult& r = *v.result;
  if (r.velocity_measured)
    ImGui::Text("%s: mean v = %.2f cm/s, roll variance = %.4f rad^2 over %.1f s", r.mode.c_str(),
                r.mean_velocity_cm_s, r.roll_variance_rad2, r.duration_s);
  else  // v(t) is defined from 2T on: a shorter run has no mean velocity, not a zero one
    ImGui::Text("%s: mean v n/a (needs 2T = %.0f s), roll variance = %.4f rad^2 over %.1f s",
                r.mode.c_str(), 2 * kVelocityWindow, r.roll_variance_rad2, r.duration_s);
  if (!r.ok) ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "ended early: %s", r.error.c_str());
}

}  // namespace

void draw_experiment_panel(GuiApp& app) {
  if (begin_panel(app, Panel::Experiment)) {
    Experiment& ex = app.experiment;
    condition_field(app);
    ImGui::SetNextItemWidth(90);
    ImGui::InputScalar("seed", ImGuiDataType_U64, &ex.seed);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(90);
    if (ImGui::InputInt("runs", &ex.runs)) ex.runs = std::clamp(ex.runs, 1, 1000);
    ImGui::SetNextItemWidth(90);
    ImGui::InputDouble("play s", &ex.play_seconds, 1, 10, "%.1f");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(90);
    ImGui::InputDouble("replay s", &ex.replay_seconds, 1, 10, "%.1f");
    ex.play_seconds = std::clamp(ex.play_seconds, 0.1, 3600.0);
    ex.replay_seconds = std::clamp(ex.replay_seconds, 0.1, 3600.0);

    if (ImGui::Button("Open-loop")) app.attempt("play", [&] { app.start_play(ex.play_seconds); });
    ImGui::SameLine();
    if (ImGui::Button("Record graph")) app.attempt("record", [&] { app.start_record(ex.runs); });
    ImGui::SameLine();
    ImGui::BeginDisabled(!ex.graph());
    if (ImGui::Button("Replay graph"))
      app.attempt("replay", [&] { app.start_replay(ex.replay_seconds); });
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!ex.view().running);
    if (ImGui::Button("Stop")) ex.stop();
    ImGui::EndDisabled();

    if (ex.graph())
      ImGui::TextWrapped("Graph: %zu nodes, %zu edges - %s", ex.graph()->node_count(),
                         ex.graph()->edge_count(), ex.graph_label().c_str());
    else
      ImGui::TextDisabled("Graph: none yet");
    ImGui::TextWrapped("%s", ex.view().status.empty() ? "idle" : ex.view().status.c_str());
    plot(ex.view());
    result(ex.view());
  }
  ImGui::End();
}

}  // namespace sg
