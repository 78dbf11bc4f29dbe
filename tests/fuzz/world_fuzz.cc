// Fuzz target: the world YAML loader, its bitmap map, and the Box2D world built from what it
// accepts. Source: dsloc world schema (sim/README.md).
#include <cstddef>
#include <cstdint>
#include <optional>

#include "core/io/map_server.h"
#include "sim/physics_world.h"
#include "sim/world_yaml.h"
#include "tests/fuzz/fuzz_files.h"

// Input: world.yaml, map.yaml, map.pgm, cut at kSeparator.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto paths = dsloc::fuzz::WriteParts(data, size, {"world.yaml", "map.yaml", "map.pgm"});
  dsloc::fuzz::ExpectCleanOutcome([&] {
    const dsloc::WorldDescription world = dsloc::LoadWorld(paths[0]);
    std::optional<dsloc::OccupancyGrid> bitmap;
    if (!world.bitmap_yaml.empty()) bitmap = dsloc::LoadMapServerMap(world.bitmap_yaml);
    const dsloc::PhysicsWorld physics(world, bitmap);
    (void)physics.StaticBounds();
  });
  return 0;
}
