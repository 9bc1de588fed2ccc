// Transport: play the motion in the simulation, pause, step, stop, reset; the simulation's
// speed; the editor's playhead (scrub), key stepping and the motion's loop switch.
#include <cmath>

#include "app/gui/panels.h"

namespace sg {

void draw_transport_panel(GuiApp& app) {
  if (begin_panel(app, Panel::Transport, ImGuiWindowFlags_NoScrollbar)) {
    Experiment& ex = app.experiment;
    Editor& ed = app.editor;
    const SimView& v = ex.view();
    if (!v.running) {
      if (ImGui::Button("Play")) app.attempt("play", [&] { app.start_play(ex.play_seconds); });
    } else if (ImGui::Button(v.paused ? "Resume" : "Pause")) {
      ex.pause(!v.paused);
    }
    ImGui::SameLine();
    ImGui::BeginDisabled(!v.running || !v.paused);
    if (ImGui::Button("Step")) ex.step(0.05);  // 50 ms, the paper's T_C
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!v.running);
    if (ImGui::Button("Stop")) ex.stop();
    ImGui::EndDisabled();
    ImGui::SameLine();
    // Reset: no job, and the viewport back on the editor's pose at the start.
    if (ImGui::Button("Reset")) {
      ex.stop();
      ed.set_playhead(0);
      app.viewport.source = ViewportSource::Editor;
      app.viewport.reframe = true;
    }
    ImGui::SameLine();
    ImGui::TextDisabled("|");
    ImGui::SameLine();
    if (ImGui::ArrowButton("##prev", ImGuiDir_Left)) ed.step_key(-1);
    ImGui::SameLine();
    if (ImGui::ArrowButton("##next", ImGuiDir_Right)) ed.step_key(+1);
    ImGui::SameLine();
    float t = static_cast<float>(ed.playhead());
    ImGui::SetNextItemWidth(std::max(120.0f, ImGui::GetContentRegionAvail().x - 390));
    if (ImGui::SliderFloat("##scrub", &t, 0.0f, static_cast<float>(ed.timeline_end()),
                           "playhead %.3f s")) {
      ed.set_playhead(t);
      app.viewport.source = ViewportSource::Editor;
    }
    ImGui::SameLine();
    bool loop = ed.motion().loop;
    if (ImGui::Checkbox("loop", &loop)) app.attempt("loop", [&] { ed.set_looping(loop); });
    ImGui::SameLine();
    bool fast = ex.speed == 0;
    if (ImGui::Checkbox("fastest", &fast)) ex.set_speed(fast ? 0.0 : 1.0);
    ImGui::SameLine();
    ImGui::BeginDisabled(fast);
    float speed = static_cast<float>(fast ? 1.0 : ex.speed);
    ImGui::SetNextItemWidth(140);
    if (ImGui::SliderFloat("speed", &speed, 0.05f, 8.0f, "%.2fx", ImGuiSliderFlags_Logarithmic))
      ex.set_speed(speed);
    ImGui::EndDisabled();

    // Where the job is.
    const float fraction = v.duration > 0 ? static_cast<float>(v.time / v.duration) : 0.0f;
    char overlay[200];
    std::snprintf(overlay, sizeof overlay, "%s", v.status.empty() ? "idle" : v.status.c_str());
    ImGui::ProgressBar(v.running ? fraction : (v.result ? 1.0f : 0.0f), ImVec2(-1, 0), overlay);
  }
  ImGui::End();
}

}  // namespace sg
