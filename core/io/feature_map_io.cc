// Feature map files: YAML list of line features (rho, theta, extent) in the map frame.
// Source: dsloc format; strict reading through YamlMap.
#include "core/io/feature_map_io.h"

#include <charconv>
#include <numbers>
#include <sstream>

#include "core/io/atomic_file.h"
#include "core/io/input_error.h"
#include "core/io/yaml_map.h"

namespace dsloc {
namespace {

std::string Shortest(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, res.ptr);
}

}  // namespace

FeatureMap LoadFeatureMap(const std::string& path) {
  YamlMap top = YamlMap::LoadFile(path);
  if (!top.Has("lines")) top.Fail("lines", "a list of line features");
  FeatureMap map;
  for (YamlMap& l : top.MapList("lines")) {
    LineFeature f;
    f.rho = l.Number("rho", Range::NonNegative());
    f.theta = l.Number("theta", Range::Between(-std::numbers::pi, std::numbers::pi));
    const std::vector<double> e = l.Numbers("extent", 2);
    if (!(e[0] < e[1])) l.Fail("extent", "[t0, t1] with t0 < t1");
    f.t0 = e[0];
    f.t1 = e[1];
    l.Finish();
    map.lines.push_back(f);
  }
  top.Finish();
  return map;
}

void SaveFeatureMap(const FeatureMap& map, const std::string& path) {
  std::ostringstream out;
  out << "lines:\n";
  if (map.lines.empty()) out << "  []\n";
  for (const LineFeature& f : map.lines) {
    out << "  - {rho: " << Shortest(f.rho) << ", theta: " << Shortest(f.theta) << ", extent: ["
        << Shortest(f.t0) << ", " << Shortest(f.t1) << "]}\n";
  }
  WriteFileAtomically(path, out.str());
}

}  // namespace dsloc
