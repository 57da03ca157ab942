// The GL entry points the renderer uses, fetched from OSMesa (see context.h for why).
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include "lgt/render/context.h"

// X(name): one GL function; decltype of the prototype gives its type without linking it.
// clang-format off
#define LGT_GL_FUNCTIONS(X)                                                                  \
  X(glGetError) X(glGetString) X(glGetIntegerv) X(glViewport) X(glClearColor) X(glClear)    \
  X(glEnable) X(glDisable) X(glBlendFunc) X(glBlendFuncSeparate) X(glMatrixMode)            \
  X(glLoadIdentity) X(glOrtho) X(glEnableClientState) X(glDisableClientState)               \
  X(glVertexPointer) X(glTexCoordPointer) X(glColorPointer) X(glDrawArrays)                 \
  X(glGenTextures) X(glDeleteTextures) X(glBindTexture) X(glTexImage2D) X(glTexParameteri)  \
  X(glTexEnvi) X(glPixelStorei) X(glFinish) X(glGenFramebuffers) X(glDeleteFramebuffers)    \
  X(glBindFramebuffer) X(glGenRenderbuffers) X(glDeleteRenderbuffers) X(glBindRenderbuffer) \
  X(glRenderbufferStorageMultisample) X(glFramebufferRenderbuffer)                          \
  X(glCheckFramebufferStatus) X(glBlitFramebuffer)
// clang-format on

namespace lgt::render::internal {

struct GlApi {
// NOLINTNEXTLINE(bugprone-macro-parentheses): `name` is an identifier, not an expression.
#define LGT_GL_MEMBER(name) decltype(&::name) name = nullptr;
  LGT_GL_FUNCTIONS(LGT_GL_MEMBER)
#undef LGT_GL_MEMBER
};

// The function table of a context (valid while it is current on this thread).
const GlApi& gl(Context& context);

}  // namespace lgt::render::internal
