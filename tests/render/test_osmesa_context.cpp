// The offscreen context: it is a 3.3+ core context, the GL loader works through it, the
// framebuffer reads back top-down, and resizing gives a buffer of the new size.
#include <gtest/gtest.h>

#include <glad/gl.h>

#include "render/gl_loader.h"
#include "render/osmesa_context.h"

namespace sg {
namespace {

TEST(OsMesaContext, IsACoreContextOfAtLeast33) {
  OsMesaContext context(32, 16);
  GLint major = 0, minor = 0, profile = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_GE(major * 10 + minor, 33) << gl_description();
  EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
  EXPECT_EQ(context.width(), 32);
  EXPECT_EQ(context.height(), 16);
}

TEST(OsMesaContext, ReadPixelsReturnsRowsTopDown) {
  OsMesaContext context(20, 10);
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  // GL's window origin is the bottom-left corner: scissor to the top three rows.
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 7, 20, 3);
  glClearColor(0, 1, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  const Image image = context.read_pixels();
  ASSERT_EQ(image.width, 20);
  ASSERT_EQ(image.height, 10);
  EXPECT_EQ(image.at(5, 0), (std::array<std::uint8_t, 4>{0, 255, 0, 255}));
  EXPECT_EQ(image.at(5, 2), (std::array<std::uint8_t, 4>{0, 255, 0, 255}));
  EXPECT_EQ(image.at(5, 3), (std::array<std::uint8_t, 4>{255, 0, 0, 255}));
  EXPECT_EQ(image.at(19, 9), (std::array<std::uint8_t, 4>{255, 0, 0, 255}));
}

TEST(OsMesaContext, ResizeChangesTheFramebuffer) {
  OsMesaContext context(8, 8);
  context.resize(30, 12);
  glViewport(0, 0, 30, 12);
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  const Image image = context.read_pixels();
  EXPECT_EQ(image.width, 30);
  EXPECT_EQ(image.height, 12);
  EXPECT_EQ(image.at(29, 11), (std::array<std::uint8_t, 4>{0, 0, 255, 255}));
}

TEST(OsMesaContext, RejectsABadSize) {
  EXPECT_THROW(OsMesaContext(0, 10), std::invalid_argument);
}

}  // namespace
}  // namespace sg
