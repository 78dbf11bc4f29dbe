// A map built from a map source, with its trajectory error and truth agreement.
// Source: Lee & Chung (2006) Sec. II-C and Fig. 5; core/MAPPING.md.
#include "scenarios/map_build.h"

namespace dsloc {

MapBuildReport BuildMapFromSource(const MapSource& src, const MapBuildOptions& o) {
  MapBuilderParams p;
  p.himm = o.original_himm ? OriginalHimm() : ModifiedHimm();
  p.registrar.resolution = o.resolution;
  p.registrar.matcher = o.matcher;
  p.laser_mount = src.laser_mount;
  p.initial_pose = src.reference.front();
  p.registration = o.registration && !o.reference_poses;
  MapBuildReport out;
  if (o.reference_poses) {
    out.map.poses = src.reference;
    out.map.grid = GridFromPoses(src.inputs, out.map.poses, p);
  } else {
    out.map = BuildMap(src.inputs, p, o.progress);
  }
  out.ate = CompareTrajectories(out.map.poses, src.reference);
  if (src.truth) {
    out.truth = CompareOccupied(out.map.grid, *src.truth);
    out.phantom_cells =
        out.truth->built_occupied - CompareOccupied(out.map.grid, *src.truth, 2).built_matched;
  }
  return out;
}

}  // namespace dsloc
