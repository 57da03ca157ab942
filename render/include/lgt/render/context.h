// RAII owner of one off-screen OpenGL context (OSMesa, software llvmpipe: no display, no GPU).
//
// A Context renders into a 4x multisampled framebuffer object that resolve() (or end_frame())
// resolves into the OSMesa colour buffer; end_frame() returns that buffer as an Image, without
// copying it. Drawing between resolve() and end_frame() lands in the resolved picture at one
// sample per pixel (overlays). On llvmpipe the resolve is most of a frame's fixed cost (~7.5 ms
// of CPU at 1024x1024, see results/bench_render.md; a hand-written resolve shader and 2x2
// supersampling measured no faster); Antialiasing::kNone skips it. It belongs to the thread
// that created it (OSMesa binds contexts per thread): create one per rendering thread. All GL entry
// points are fetched through OSMesaGetProcAddress, so the context keeps working in a process that
// also loaded libGL (libsumocpp does), which would otherwise capture them.
#pragma once

#include <memory>
#include <string>

#include "lgt/render/image.h"

namespace lgt::render {

inline constexpr int kMaxImageSizePx = 8192;

enum class Antialiasing {
  kNone,
  kMsaa4,  // 4x multisampled renderbuffer, glBlitFramebuffer resolve (default)
};

// Throws lgt::InputError naming the size unless 1 <= width, height <= kMaxImageSizePx.
void check_image_size(int width_px, int height_px);

class Context {
 public:
  // Throws lgt::InputError on a bad size, lgt::Error when OSMesa cannot create the context
  // or the framebuffer. kMsaa4 falls back to fewer samples if GL_MAX_SAMPLES < 4.
  Context(int width_px, int height_px, Antialiasing aa = Antialiasing::kMsaa4);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  // Changes the framebuffer size (no-op when unchanged). Same errors as the constructor.
  void resize(int width_px, int height_px);
  int width() const;
  int height() const;
  int samples() const;                // samples per pixel in use (1, 2 or 4)
  Antialiasing antialiasing() const;  // the mode in use
  std::string gl_renderer() const;    // GL_RENDERER / GL_VERSION, e.g. "llvmpipe (...) 3.1 Mesa"

  // Makes the context current on this thread and binds the multisampled framebuffer with a
  // viewport covering the image. Throws lgt::Error when called from another thread.
  void begin_frame();
  // Resolves the samples into the OSMesa buffer and binds it for drawing: what is drawn
  // after this has one sample per pixel (overlays: axis-aligned panels and text, which need
  // no multisampling and cost less there). Once per frame; a no-op without multisampling.
  void resolve();
  // Resolves (unless resolve() was called), waits for GL, and returns the OSMesa buffer as an
  // Image (no copy: valid until the next frame, a resize or the context's end).
  // Drawing is expected in pixel coordinates with y = 0 at the top (see the projection set
  // up by the scene renderer): OSMesa's row 0 is GL's bottom row, so the buffer then holds
  // the top row first and needs no flip.
  const Image& end_frame();

  struct Impl;  // defined in render/src (GL function table, handles)
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace lgt::render
