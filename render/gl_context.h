// The platform side of rendering, behind one small interface (the MuJoCo `simulate` pattern,
// STYLE.md): something that owns an OpenGL 3.3 core context and its default framebuffer. The
// offscreen OSMesa context (osmesa_context.h) is one implementation; the desktop app's GLFW
// window is the other. The renderer never sees which one it draws into.
#pragma once

#include "render/image.h"

namespace sg {

// What a GL loader needs from a platform: the address of a GL function by name
// (OSMesaGetProcAddress, glfwGetProcAddress). Same signature as glad's GLADloadfunc.
using GlProc = void (*)();
using GlProcLoader = GlProc (*)(const char* name);

class GlContext {
 public:
  virtual ~GlContext() = default;

  // Makes this context current on the calling thread and points the GL loader
  // (gl_loader.h) at its functions. Call before any drawing.
  virtual void make_current() = 0;
  // Size of the default framebuffer, pixels.
  virtual int width() const = 0;
  virtual int height() const = 0;
  // Changes the size of the default framebuffer (an offscreen buffer is reallocated; a window
  // may ignore it and report its own size). The context stays current.
  virtual void resize(int width, int height) = 0;
  // The default framebuffer as an image, rows top-down (GL's bottom-up rows flipped). Waits
  // for drawing to finish. The context must be current.
  virtual Image read_pixels() const = 0;
  // Where GL functions of this context come from.
  virtual GlProcLoader proc_loader() const = 0;
};

}  // namespace sg
