// Points the generated GL loader (glad, built from the Khronos XML by render/CMakeLists.txt) at
// a context's functions. Every GL call in render/ goes through these pointers: with libGL and
// libOSMesa in one executable, calls linked directly would go to the wrong library.
#pragma once

#include <string>

#include "render/gl_context.h"

namespace sg {

// Loads the GL 3.3 core entry points through `loader`; needs a current context (glad reads
// GL_VERSION). Does nothing when the pointers already come from this loader. Throws
// std::runtime_error when the context is older than 3.3 or the loader fails.
void load_gl(GlProcLoader loader);

// "3.3 core (llvmpipe ...)": GL_VERSION and GL_RENDERER of the current context, for messages.
std::string gl_description();

}  // namespace sg
