// Ray-caster selection by name.
// Source: dsloc design (exact / marching / strip_table / range_image, see ray_caster.h).
#include "core/raycast/ray_caster.h"

#include <stdexcept>
#include <string>

#include "core/raycast/ray_cast_exact.h"
#include "core/raycast/ray_cast_marching.h"
#include "core/raycast/ray_cast_range_image.h"
#include "core/raycast/ray_cast_strip_table.h"

namespace dsloc {

std::unique_ptr<RayCaster> MakeRayCaster(std::string_view name, const OccupancyGrid& grid) {
  if (name == "exact") return std::make_unique<ExactRayCaster>(grid);
  if (name == "marching") return std::make_unique<MarchingRayCaster>(grid);
  if (name == "strip_table") return std::make_unique<StripTableRayCaster>(grid);
  if (name == "range_image") return std::make_unique<RangeImageRayCaster>(grid);
  throw std::invalid_argument("unknown ray caster '" + std::string(name) +
                              "', expected exact, marching, strip_table or range_image");
}

}  // namespace dsloc
