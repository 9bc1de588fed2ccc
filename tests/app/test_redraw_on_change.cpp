// The UI draws its two costly pictures only when what they show changed (docs/app.md): the 3D
// viewport (render/scene_picture.h) and the graph canvas, whose layer (canvas_layer.h) must
// show the very pixels the draw list would have drawn on the window directly.
#include <gtest/gtest.h>
#include <imgui.h>

#include <cstdlib>
#include <memory>
#include <string>

#include "app/gui/canvas_layer.h"
#include "app/gui/headless_platform.h"
#include "app/gui/imgui_session.h"
#include "core/graph/motion_graph.h"
#include "render/image.h"
#include "tests/app/headless_app.h"

namespace sg {
namespace {

constexpr int kWidth = 320, kHeight = 240;

// What the graph canvas draws, in miniature: opaque paper, translucent anti-aliased lines of
// fractional widths, small and large circles with and without anti-aliasing, and text.
void draw_shapes(ImDrawList* dl, ImVec2 o) {
  dl->AddRectFilled(o, ImVec2(o.x + 200, o.y + 150), IM_COL32(250, 250, 247, 255));
  for (int i = 0; i < 12; ++i)
    dl->AddLine(ImVec2(o.x + 10 + 13 * i, o.y + 10), ImVec2(o.x + 30 + 9 * i, o.y + 140),
                IM_COL32(40, 40, 40, 50 + 15 * i), 0.3f + 0.25f * static_cast<float>(i));
  dl->AddCircleFilled(ImVec2(o.x + 60, o.y + 70), 2, IM_COL32(255, 40, 40, 255), 8);
  dl->AddCircleFilled(ImVec2(o.x + 120, o.y + 80), 14, IM_COL32(40, 200, 90, 255));
  dl->AddCircle(ImVec2(o.x + 120, o.y + 80), 14, IM_COL32(0, 0, 0, 255), 0, 1.5f);
  dl->AddText(ImVec2(o.x + 20, o.y + 110), IM_COL32(20, 20, 20, 255), "node 42, t = 0.73 s");
}

// Draws one frame of a fixed window whose canvas is drawn by `canvas`, and reads it back.
template <class Canvas>
Image frame(HeadlessPlatform& platform, ImGuiSession& session, CanvasLayer& layer, Canvas canvas) {
  session.begin_frame();
  ImGui::SetNextWindowPos(ImVec2(20, 30));
  ImGui::SetNextWindowSize(ImVec2(260, 200));
  ImGui::Begin("Canvas", nullptr, ImGuiWindowFlags_NoDecoration);
  canvas(ImGui::GetWindowDrawList(), ImGui::GetCursorScreenPos());
  ImGui::End();
  session.end_frame();
  layer.render();
  session.draw_frame();
  return platform.context().read_pixels();
}

// Pixels whose colour differs by more than `levels` in a channel.
std::size_t differing_pixels(const Image& a, const Image& b, int levels = 0) {
  std::size_t n = 0;
  for (std::size_t i = 0; i + 3 < a.rgba.size(); i += 4)
    for (int c = 0; c < 3; ++c)
      if (std::abs(a.rgba[i + c] - b.rgba[i + c]) > levels) {
        ++n;
        break;
      }
  return n;
}

TEST(CanvasLayer, ShowsThePixelsTheListWouldHaveDrawnOnTheWindow) {
  HeadlessPlatform platform(kWidth, kHeight);
  ImGuiSession session(platform, "");
  CanvasLayer layer;
  const auto direct = [](ImDrawList* dl, ImVec2 o) { draw_shapes(dl, o); };
  const auto layered = [&](ImDrawList* dl, ImVec2 o) {
    draw_shapes(&layer.begin(o, ImVec2(200, 150)), o);
    layer.show(dl);
  };
  const auto again = [&](ImDrawList* dl, ImVec2) { layer.show(dl); };
  frame(platform, session, layer, direct);  // the font atlas is made on the first frame
  const Image want = frame(platform, session, layer, direct);
  const Image got = frame(platform, session, layer, layered);
  ASSERT_EQ(got.rgba.size(), want.rgba.size());
  // llvmpipe rounds a blend into the texture and into the window's buffer differently, by a
  // level at most, on a pixel or two of anti-aliased edges (one of 76,800 here).
  EXPECT_EQ(differing_pixels(got, want, 1), 0u);
  EXPECT_LE(differing_pixels(got, want), 5u);
  // Nothing begun: the layer shows its last picture again.
  const Image shown_again = frame(platform, session, layer, again);
  EXPECT_EQ(differing_pixels(shown_again, got), 0u);
  // And the shapes are there: the green disc in the middle of its circle.
  const int x = 20 + 8 + 120, y = 30 + 8 + 80;  // window position + padding + centre
  const auto p = got.at(x, y);
  EXPECT_EQ(p[0], 40);
  EXPECT_EQ(p[1], 200);
  EXPECT_EQ(p[2], 90);
}

struct App : test::HeadlessApp {
  App() : HeadlessApp(1280, 800) {}
};

TEST(GuiRedraw, TheViewportIsDrawnWhenItsPictureChangesAndOnlyThen) {
  App a;
  a.frame();
  a.frame();
  EXPECT_TRUE(a.app.frame_info.viewport.w > 0);
  const Image before = a.platform.context().read_pixels();
  a.frame();
  EXPECT_FALSE(a.app.frame_info.viewport_drawn);  // the same pose, camera and size
  EXPECT_EQ(differing_pixels(a.platform.context().read_pixels(), before), 0u);
  a.app.editor.set_playhead(0.6);  // the robot moves
  a.frame();
  EXPECT_TRUE(a.app.frame_info.viewport_drawn);
  EXPECT_GT(differing_pixels(a.platform.context().read_pixels(), before), 1000u);
  a.frame();
  EXPECT_FALSE(a.app.frame_info.viewport_drawn);
  a.app.viewport.camera.yaw_deg += 10;  // the camera turns
  a.frame();
  EXPECT_TRUE(a.app.frame_info.viewport_drawn);
}

// A ring of n nodes, each to the next, the shape a periodic motion records.
std::shared_ptr<const MotionGraph> ring(std::size_t n) {
  GraphMetadata m;
  m.motion_name = "ring";
  m.joint_names = {"a"};
  m.encoder_sigma = Eigen::VectorXd::Constant(1, 1.0);
  m.fsr_sigma = Eigen::VectorXd(0);
  m.period = 1;
  auto g = std::make_shared<MotionGraph>(m);
  for (std::size_t i = 0; i < n; ++i)
    g->add_node({Eigen::VectorXd::Constant(1, static_cast<double>(i)), Eigen::VectorXd(0),
                 static_cast<double>(i) / static_cast<double>(n)},
                0.0, 0, Origin::Offline);
  for (std::size_t i = 0; i < n; ++i) g->add_edge(i, (i + 1) % n, Origin::Offline);
  return g;
}

TEST(GuiRedraw, TheGraphCanvasIsDrawnWhenTheGraphOrItsViewChangesAndOnlyThen) {
  App a;
  a.app.experiment.set_graph(ring(30), "ring");
  a.frame();  // asks for the layout
  ASSERT_TRUE(a.app.wait_layout(60));
  a.frame();  // takes it and draws it
  EXPECT_TRUE(a.app.frame_info.graph_canvas_drawn);
  ASSERT_EQ(a.app.frame_info.nodes.size(), 30u);
  a.frame();
  a.frame();
  const Image before = a.platform.context().read_pixels();
  a.frame();
  EXPECT_FALSE(a.app.frame_info.graph_canvas_drawn);
  EXPECT_EQ(a.app.frame_info.nodes.size(), 30u);  // still told where each node is
  EXPECT_EQ(differing_pixels(a.platform.context().read_pixels(), before), 0u);

  a.app.select_node(4);  // the blue ring is drawn over the layer, which stays
  a.frame();
  EXPECT_FALSE(a.app.frame_info.graph_canvas_drawn);
  EXPECT_GT(differing_pixels(a.platform.context().read_pixels(), before), 20u);

  a.app.graph_view.view.pan(15, 0);  // a drag
  a.frame();
  EXPECT_TRUE(a.app.frame_info.graph_canvas_drawn);
  a.frame();
  EXPECT_FALSE(a.app.frame_info.graph_canvas_drawn);

  // Another graph: drawn in the frame that takes its layout, which may be the frame that asks
  // for it when the layout thread is quick.
  a.app.experiment.set_graph(ring(12), "ring");
  a.frame();
  const bool drawn_asking = a.app.frame_info.graph_canvas_drawn;
  ASSERT_TRUE(a.app.wait_layout(60));
  a.frame();
  EXPECT_TRUE(drawn_asking || a.app.frame_info.graph_canvas_drawn);
  EXPECT_EQ(a.app.frame_info.nodes.size(), 12u);
}

}  // namespace
}  // namespace sg
