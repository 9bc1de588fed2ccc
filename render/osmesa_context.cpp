#include "render/osmesa_context.h"

// glad first: it defines the GL types and keeps <GL/gl.h> (pulled in by osmesa.h) from
// declaring GL functions that would bypass the loader.
#include <glad/gl.h>

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

#include "render/gl_loader.h"

// Mesa's OSMesa keeps the framebuffer record OSMesaMakeCurrent creates for each buffer and size
// until the process ends (there is no call to free it), which LeakSanitizer reports at exit.
// That is Mesa's, not ours: under AddressSanitizer, suppress leaks allocated inside libOSMesa
// only. (The hook is found by the sanitizer runtime in any executable that uses this file.)
#if defined(__SANITIZE_ADDRESS__)
#define SG_WITH_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SG_WITH_ASAN 1
#endif
#endif
#ifdef SG_WITH_ASAN
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\n";
}
#endif

namespace sg {

namespace {

GlProc osmesa_proc_address(const char* name) {
  return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name));
}

void check_size(int width, int height) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    throw std::invalid_argument("offscreen context: bad size " + std::to_string(width) + "x" +
                                std::to_string(height));
}

}  // namespace

OsMesaContext::OsMesaContext(int width, int height) {
  check_size(width, height);
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            8,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  context_ = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context_ == nullptr)
    throw std::runtime_error(
        "cannot create an offscreen OpenGL 3.3 core context (OSMesaCreateContextAttribs "
        "failed; is Mesa's libosmesa6 installed?)");
  width_ = width;
  height_ = height;
  buffer_.assign(static_cast<std::size_t>(width) * height * 4, 0);
  try {
    make_current();
  } catch (...) {
    OSMesaDestroyContext(context_);
    throw;
  }
}

OsMesaContext::~OsMesaContext() {
  OSMesaDestroyContext(context_);
}

void OsMesaContext::make_current() {
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw std::runtime_error("OSMesaMakeCurrent failed");
  load_gl(proc_loader());
}

void OsMesaContext::resize(int width, int height) {
  check_size(width, height);
  if (width == width_ && height == height_) return;
  width_ = width;
  height_ = height;
  buffer_.assign(static_cast<std::size_t>(width) * height * 4, 0);
  make_current();
}

Image OsMesaContext::read_pixels() const {
  Image image(width_, height_);
  GLint previous_read = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previous_read);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previous_read));
  image.flip_rows();  // GL rows start at the bottom
  return image;
}

GlProcLoader OsMesaContext::proc_loader() const {
  return &osmesa_proc_address;
}

}  // namespace sg
