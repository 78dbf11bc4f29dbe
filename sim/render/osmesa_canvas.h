// An OSMesa (llvmpipe) off-screen GL context drawing 2D vertex batches through vertex buffers
// into caller-owned BGRA frame memory, top row first. Source: Mesa OSMesa API (GL/osmesa.h).
#pragma once

#include <cstdint>
#include <memory>

#include "sim/render/frame_layout.h"
#include "sim/render/scene_builder.h"

namespace dsloc {

class OsmesaCanvas {
 public:
  // Throws std::runtime_error when no OSMesa context of this size can be made.
  OsmesaCanvas(int width, int height);
  ~OsmesaCanvas();
  OsmesaCanvas(const OsmesaCanvas&) = delete;
  OsmesaCanvas& operator=(const OsmesaCanvas&) = delete;

  // Replaces the static world drawn under every frame (uploaded once into a vertex buffer).
  void SetWorld(const VertexBatch& world);
  // Draws one frame into `bgra` (width*height*4 bytes, row 0 = top) and waits until it is there.
  // Must be called from the thread that made the canvas. (OSMesa's llvmpipe has no 3-byte format.)
  void Draw(const SceneBatches& scene, const FrameLayout& layout, std::uint8_t* bgra);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dsloc
