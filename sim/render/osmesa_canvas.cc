// An OSMesa (llvmpipe) off-screen GL context drawing 2D vertex batches through vertex buffers;
// libOSMesa is opened at run time, on the first canvas. Source: Mesa OSMesa API (GL/osmesa.h);
// OpenGL 2.1 vertex buffer objects and client arrays.
#include "sim/render/osmesa_canvas.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <cstddef>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "sim/render/frame_style.h"
#include "sim/render/shared_library.h"

namespace dsloc {
namespace {

// The OSMesa and GL functions dsloc calls, loaded from libOSMesa on first use.
struct OsmesaApi {
// clang-format off
#define DSLOC_GL_FUNCTIONS(X) \
  X(OSMesaCreateContextAttribs) \
  X(OSMesaDestroyContext) \
  X(OSMesaGetCurrentContext) \
  X(OSMesaMakeCurrent) \
  X(OSMesaPixelStore) \
  X(glBindBuffer) \
  X(glBlendFunc) \
  X(glBufferData) \
  X(glClear) \
  X(glClearColor) \
  X(glColorPointer) \
  X(glDeleteBuffers) \
  X(glDisable) \
  X(glDrawArrays) \
  X(glEnable) \
  X(glEnableClientState) \
  X(glFinish) \
  X(glGenBuffers) \
  X(glLineWidth) \
  X(glLoadIdentity) \
  X(glMatrixMode) \
  X(glOrtho) \
  X(glVertexPointer) \
  X(glViewport)
// clang-format on
#define DSLOC_DECLARE(f) decltype(&::f) f = nullptr;
  DSLOC_GL_FUNCTIONS(DSLOC_DECLARE)
#undef DSLOC_DECLARE
};

const OsmesaApi& Gl() {
  static const SharedLibrary lib("libOSMesa.so.8", "libosmesa6 (Debian 12)");
  static const OsmesaApi api = [] {
    OsmesaApi a;
#define DSLOC_LOAD(f) a.f = lib.Function<decltype(&::f)>(#f);
    DSLOC_GL_FUNCTIONS(DSLOC_LOAD)
#undef DSLOC_LOAD
    return a;
  }();
  return api;
}
#undef DSLOC_GL_FUNCTIONS

}  // namespace

struct OsmesaCanvas::Impl {
  int width = 0, height = 0;
  OSMesaContext ctx = nullptr;
  GLuint world_vbo = 0, dynamic_vbo = 0;
  GLsizei world_count = 0;
  std::uint8_t* bound = nullptr;
  VertexBatch pending_world;
  bool world_dirty = false;

  void MakeCurrent(std::uint8_t* buffer) {
    if (buffer == bound && Gl().OSMesaGetCurrentContext() == ctx) return;
    if (!Gl().OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, width, height)) {
      throw std::runtime_error("OSMesa: cannot bind a " + std::to_string(width) + "x" +
                               std::to_string(height) + " frame buffer");
    }
    Gl().OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 of the buffer is the top of the image
    bound = buffer;
  }

  void DrawBatch(GLuint vbo, const VertexBatch& b, GLenum mode, bool upload) {
    if (b.empty()) return;
    Gl().glBindBuffer(GL_ARRAY_BUFFER, vbo);
    const auto n = static_cast<GLsizei>(b.vertices().size());
    if (upload) {
      Gl().glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(n * sizeof(Vertex)),
                        b.vertices().data(), GL_STREAM_DRAW);
    }
    Gl().glVertexPointer(2, GL_FLOAT, sizeof(Vertex), nullptr);
    Gl().glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex),
                        reinterpret_cast<const void*>(offsetof(Vertex, color)));
    Gl().glDrawArrays(mode, 0, n);
  }
};

OsmesaCanvas::OsmesaCanvas(int width, int height) : impl_(std::make_unique<Impl>()) {
  // One llvmpipe rasterizer thread unless the user says otherwise: the frame pipeline's encoder
  // needs the other core (measured on 2 cores: 105-121 fps with 0-1 threads, 70 with 2).
  ::setenv("LP_NUM_THREADS", "1", /*overwrite=*/0);
  impl_->width = width;
  impl_->height = height;
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_BGRA,
                         OSMESA_DEPTH_BITS,
                         0,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_COMPAT_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         2,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         1,
                         0};
  impl_->ctx = Gl().OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl_->ctx) throw std::runtime_error("OSMesa: cannot create a GL 2.1 BGRA context");
}

OsmesaCanvas::~OsmesaCanvas() {
  if (impl_->ctx) {
    if (impl_->bound && Gl().OSMesaGetCurrentContext() == impl_->ctx) {
      if (impl_->world_vbo) Gl().glDeleteBuffers(1, &impl_->world_vbo);
      if (impl_->dynamic_vbo) Gl().glDeleteBuffers(1, &impl_->dynamic_vbo);
    }
    Gl().OSMesaDestroyContext(impl_->ctx);
  }
}

void OsmesaCanvas::SetWorld(const VertexBatch& world) {
  // Uploaded on the next Draw: GL calls need the context bound to a frame buffer.
  impl_->pending_world = world;
  impl_->world_dirty = true;
}

void OsmesaCanvas::Draw(const SceneBatches& scene, const FrameLayout& layout, std::uint8_t* bgra) {
  Impl& m = *impl_;
  const bool first = m.bound == nullptr;
  m.MakeCurrent(bgra);
  if (first) {
    Gl().glGenBuffers(1, &m.world_vbo);
    Gl().glGenBuffers(1, &m.dynamic_vbo);
    Gl().glDisable(GL_DEPTH_TEST);
    Gl().glDisable(GL_DITHER);
    Gl().glEnable(GL_BLEND);
    Gl().glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    Gl().glEnableClientState(GL_VERTEX_ARRAY);
    Gl().glEnableClientState(GL_COLOR_ARRAY);
    Gl().glLineWidth(1.0f);
  }
  if (m.world_dirty) {
    Gl().glBindBuffer(GL_ARRAY_BUFFER, m.world_vbo);
    Gl().glBufferData(GL_ARRAY_BUFFER,
                      static_cast<GLsizeiptr>(m.pending_world.vertices().size() * sizeof(Vertex)),
                      m.pending_world.vertices().data(), GL_STATIC_DRAW);
    m.world_count = static_cast<GLsizei>(m.pending_world.vertices().size());
    m.pending_world.Clear();
    m.world_dirty = false;
  }
  Gl().glViewport(0, 0, layout.view_width(), layout.height());
  Gl().glMatrixMode(GL_PROJECTION);
  Gl().glLoadIdentity();
  Gl().glOrtho(layout.world_left(), layout.world_right(), layout.world_bottom(), layout.world_top(),
               -1.0, 1.0);
  Gl().glMatrixMode(GL_MODELVIEW);
  Gl().glLoadIdentity();
  constexpr Rgba bg = style::kBackground;
  Gl().glClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, 1.0f);
  Gl().glClear(GL_COLOR_BUFFER_BIT);
  if (m.world_count > 0) {
    Gl().glBindBuffer(GL_ARRAY_BUFFER, m.world_vbo);
    Gl().glVertexPointer(2, GL_FLOAT, sizeof(Vertex), nullptr);
    Gl().glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex),
                        reinterpret_cast<const void*>(offsetof(Vertex, color)));
    Gl().glDrawArrays(GL_TRIANGLES, 0, m.world_count);
  }
  m.DrawBatch(m.dynamic_vbo, scene.under, GL_TRIANGLES, true);
  m.DrawBatch(m.dynamic_vbo, scene.lines, GL_LINES, true);
  m.DrawBatch(m.dynamic_vbo, scene.over, GL_TRIANGLES, true);
  Gl().glFinish();  // OSMesa copies the picture into `bgra` here
}

}  // namespace dsloc
