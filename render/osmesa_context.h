// An offscreen OpenGL 3.3 core context (Mesa's OSMesa, software llvmpipe): headless rendering
// for the snapshot command, figures, tests and CI, with no display and no GPU. This is the only
// place that creates an OSMesa context.
//
// Mesa 25.1 removed OSMesa; its successor is EGL with the surfaceless platform
// (EGL_MESA_platform_surfaceless + a pbuffer-less context rendering into an FBO). When Debian
// moves past Mesa 25.0, that backend belongs beside this file as a second GlContext, chosen
// where this one is constructed; nothing else in render/ needs to change.
#pragma once

#include <cstdint>
#include <vector>

#include "render/gl_context.h"

struct osmesa_context;  // OSMesaContext of <GL/osmesa.h>, kept out of this header

namespace sg {

class OsMesaContext final : public GlContext {
 public:
  // Creates the context with an RGBA8 colour buffer of this size plus depth and stencil, and
  // makes it current. Throws std::runtime_error when Mesa cannot create a 3.3 core context.
  OsMesaContext(int width, int height);
  ~OsMesaContext() override;
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  void make_current() override;
  int width() const override { return width_; }
  int height() const override { return height_; }
  void resize(int width, int height) override;
  Image read_pixels() const override;
  GlProcLoader proc_loader() const override;

 private:
  osmesa_context* context_ = nullptr;
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> buffer_;  // the default framebuffer's colour, owned by us
};

}  // namespace sg
