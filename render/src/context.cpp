// OSMesa context + multisampled FBO. Why an FBO: OSMesa's own buffer has one sample; 4x MSAA
// needs a multisampled renderbuffer that glBlitFramebuffer resolves into the OSMesa buffer.
#include "lgt/render/context.h"

// gl_api.h first: it asks <GL/glext.h> for prototypes, which osmesa.h would include without.
#include "gl_api.h"
// clang-format off
#include <GL/osmesa.h>
// clang-format on

#include <algorithm>
#include <thread>
#include <vector>

#include "lgt/maps/error.h"

namespace lgt::render {

void check_image_size(int width_px, int height_px) {
  auto ok = [](int v) { return v >= 1 && v <= kMaxImageSizePx; };
  if (!ok(width_px) || !ok(height_px)) {
    throw InputError("image size " + std::to_string(width_px) + "x" + std::to_string(height_px) +
                     " px is out of range: each side must be 1.." +
                     std::to_string(kMaxImageSizePx) + " px");
  }
}

struct Context::Impl {
  OSMesaContext ctx = nullptr;
  std::thread::id owner;
  Image frame;  // its rgba is the OSMesa colour buffer (GL row 0 first): frames are not copied
  int width = 0, height = 0;
  Antialiasing requested = Antialiasing::kMsaa4, mode = Antialiasing::kNone;
  int samples = 1;
  bool resolved = false;  // this frame's samples are in the OSMesa buffer
  GLuint fbo = 0, color_rb = 0;
  internal::GlApi gl;

  void make_current() {
    if (std::this_thread::get_id() != owner) {
      throw Error(
          "render: an OSMesa context was used from a thread other than its creator's;"
          " create one renderer per thread");
    }
    if (!OSMesaMakeCurrent(ctx, frame.rgba.data(), GL_UNSIGNED_BYTE, width, height)) {
      throw Error("render: OSMesaMakeCurrent failed for a " + std::to_string(width) + "x" +
                  std::to_string(height) + " buffer");
    }
  }

  void load_functions() {
#define LGT_GL_LOAD(name)                                                     \
  gl.name = reinterpret_cast<decltype(gl.name)>(OSMesaGetProcAddress(#name)); \
  if (gl.name == nullptr) throw Error("render: OSMesa does not provide " #name);
    LGT_GL_FUNCTIONS(LGT_GL_LOAD)
#undef LGT_GL_LOAD
  }

  void destroy_fbo() {
    if (fbo != 0) gl.glDeleteFramebuffers(1, &fbo);
    if (color_rb != 0) gl.glDeleteRenderbuffers(1, &color_rb);
    fbo = color_rb = 0;
  }

  void check_fbo(const std::string& what) {
    const GLenum status = gl.glCheckFramebufferStatus(GL_FRAMEBUFFER);
    gl.glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      destroy_fbo();
      throw Error("render: " + what + " framebuffer incomplete (status " + std::to_string(status) +
                  ")");
    }
  }

  void create_fbo() {
    destroy_fbo();
    samples = 1;
    mode = Antialiasing::kNone;
    const Antialiasing want = requested;
    if (want != Antialiasing::kMsaa4) return;
    GLint max_samples = 0;
    gl.glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    const int s = std::min<int>(4, std::max<GLint>(max_samples, 1));
    if (s <= 1) return;
    gl.glGenRenderbuffers(1, &color_rb);
    gl.glBindRenderbuffer(GL_RENDERBUFFER, color_rb);
    gl.glRenderbufferStorageMultisample(GL_RENDERBUFFER, s, GL_RGBA8, width, height);
    gl.glGenFramebuffers(1, &fbo);
    gl.glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb);
    check_fbo("multisampled");
    samples = s;
    mode = want;
  }

  void allocate(int w, int h) {
    check_image_size(w, h);
    width = w;
    height = h;
    frame.width = w;
    frame.height = h;
    frame.rgba.assign(static_cast<std::size_t>(w) * h * 4, 0);
    make_current();
    create_fbo();
  }
};

Context::Context(int width_px, int height_px, Antialiasing aa) : impl_(std::make_unique<Impl>()) {
  check_image_size(width_px, height_px);
  Impl& m = *impl_;
  m.owner = std::this_thread::get_id();
  m.requested = aa;
  // GL 3.0 compatibility: FBOs and multisample renderbuffers in core, fixed function kept.
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         0,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_COMPAT_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         0,
                         0};
  m.ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (m.ctx == nullptr) {
    throw Error(
        "render: cannot create an OSMesa GL 3.0 compatibility context (is libosmesa6 "
        "installed, and is the process linked with -lOSMesa and not libGL's GL functions?)");
  }
  try {
    m.width = width_px;
    m.height = height_px;
    m.frame.width = width_px;
    m.frame.height = height_px;
    m.frame.rgba.assign(static_cast<std::size_t>(width_px) * height_px * 4, 0);
    m.make_current();
    m.load_functions();
    m.create_fbo();
  } catch (...) {
    OSMesaDestroyContext(m.ctx);
    throw;
  }
}

Context::~Context() {
  if (impl_ && impl_->ctx != nullptr) {
    if (std::this_thread::get_id() == impl_->owner &&
        OSMesaMakeCurrent(impl_->ctx, impl_->frame.rgba.data(), GL_UNSIGNED_BYTE, impl_->width,
                          impl_->height)) {
      impl_->destroy_fbo();
    }
    OSMesaDestroyContext(impl_->ctx);
  }
}

void Context::resize(int width_px, int height_px) {
  if (width_px == impl_->width && height_px == impl_->height) return;
  impl_->allocate(width_px, height_px);
}

int Context::width() const { return impl_->width; }
int Context::height() const { return impl_->height; }
int Context::samples() const { return impl_->samples; }
Antialiasing Context::antialiasing() const { return impl_->mode; }

std::string Context::gl_renderer() const {
  impl_->make_current();
  auto str = [&](GLenum e) {
    const GLubyte* s = impl_->gl.glGetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return str(GL_RENDERER) + " / " + str(GL_VERSION);
}

void Context::begin_frame() {
  Impl& m = *impl_;
  m.make_current();
  m.gl.glBindFramebuffer(GL_FRAMEBUFFER, m.fbo);
  m.gl.glViewport(0, 0, m.width, m.height);
  m.resolved = false;
}

void Context::resolve() {
  Impl& m = *impl_;
  if (m.resolved) return;
  m.resolved = true;
  if (m.fbo == 0) return;
  const auto& gl = m.gl;
  gl.glBindFramebuffer(GL_READ_FRAMEBUFFER, m.fbo);
  gl.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  gl.glBlitFramebuffer(0, 0, m.width, m.height, 0, 0, m.width, m.height, GL_COLOR_BUFFER_BIT,
                       GL_NEAREST);
  gl.glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

const Image& Context::end_frame() {
  Impl& m = *impl_;
  resolve();
  m.gl.glFinish();
  const GLenum err = m.gl.glGetError();
  if (err != GL_NO_ERROR) throw Error("render: GL error " + std::to_string(err) + " in a frame");
  return m.frame;
}

namespace internal {
const GlApi& gl(Context& context) { return context.impl().gl; }
}  // namespace internal

}  // namespace lgt::render
