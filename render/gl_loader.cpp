#include "render/gl_loader.h"

#include <glad/gl.h>

#include <stdexcept>

namespace sg {

namespace {
// glad keeps one set of global function pointers (no --mx): remember whose they are, so
// switching between a window and an offscreen context reloads them and staying does not.
GlProcLoader g_loaded_from = nullptr;
}  // namespace

void load_gl(GlProcLoader loader) {
  if (loader == nullptr) throw std::invalid_argument("load_gl: no GL proc-address function");
  if (loader == g_loaded_from) return;
  const int version = gladLoadGL(loader);
  if (version == 0) {
    g_loaded_from = nullptr;
    throw std::runtime_error("cannot load OpenGL functions (is a context current?)");
  }
  if (version < GLAD_MAKE_VERSION(3, 3)) {
    g_loaded_from = nullptr;
    throw std::runtime_error("OpenGL 3.3 core needed, the context has " +
                             std::to_string(GLAD_VERSION_MAJOR(version)) + "." +
                             std::to_string(GLAD_VERSION_MINOR(version)));
  }
  g_loaded_from = loader;
}

std::string gl_description() {
  auto text = [](GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return text(GL_VERSION) + " (" + text(GL_RENDERER) + ")";
}

}  // namespace sg
