// Turns a FrameContent into the vertex batches of one frame (painter's order): static world,
// then trails and path, beams, and everything on top. Source: sim/render/README.md.
#pragma once

#include "sim/render/frame_content.h"
#include "sim/render/frame_layout.h"
#include "sim/render/vertex_batch.h"

namespace dsloc {

struct SceneBatches {
  VertexBatch under;  // triangles: trails, path
  VertexBatch lines;  // GL_LINES: beams
  VertexBatch over;   // triangles: hit points, particles, people, robot, poses, goals
};

// The static world, drawn first (uploaded once per WorldGeometry).
VertexBatch BuildWorldBatch(const WorldGeometry& world);
SceneBatches BuildScene(const FrameContent& content, const FrameLayout& layout);

}  // namespace dsloc
