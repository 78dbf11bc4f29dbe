// ROS map_server map files: a PGM or PNG image plus a YAML description, load and save.
// Source: ROS map_server / nav2_map_server map format (trinary mode, negate, thresholds, origin).
#include "core/io/map_server.h"

#include <charconv>
#include <filesystem>
#include <fstream>

#include "core/io/atomic_file.h"
#include "core/io/input_error.h"
#include "core/io/output_batch.h"
#include "core/io/pgm_image.h"
#include "core/io/png_image.h"
#include "core/io/yaml_map.h"

namespace dsloc {
namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// PGM (by extension, as map_server) or PNG (by signature); any other format is refused.
GrayImage ReadMapImage(const std::string& path) {
  if (EndsWith(path, ".pgm")) return ReadPgm(path);
  if (LooksLikePng(path)) return ReadPngAsGray(path);
  throw InputError(path +
                   ": cannot open or decode image (dsloc reads PGM and PNG map images; convert "
                   "others, e.g. with `convert map.jpg map.pgm`)");
}

bool ReadNegate(YamlMap& m) {
  if (!m.Has("negate")) return false;
  try {
    return m.IntegerOr("negate", 0, 0, 1) == 1;
  } catch (const InputError&) {
  }
  try {
    return m.BoolOr("negate", false);
  } catch (const InputError&) {
  }
  m.Fail("negate", "0, 1, true or false");
}

std::string Shortest(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, res.ptr);
}

}  // namespace

OccupancyGrid LoadMapServerMap(const std::string& yaml_path) {
  YamlMap m = YamlMap::LoadFile(yaml_path);
  const std::string image = m.String("image");
  const double resolution = m.Number("resolution", Range::Positive());
  const std::vector<double> origin = m.Numbers("origin", 3, Range::Coordinate());
  const bool negate = ReadNegate(m);
  const double occupied_thresh = m.Number("occupied_thresh", Range::Between(0.0, 1.0));
  const double free_thresh = m.Number("free_thresh", Range::Between(0.0, 1.0));
  const std::string mode = m.StringOr("mode", "trinary");
  if (mode != "trinary") {
    m.Fail("mode", "'trinary' (dsloc grids hold three states; 'scale' and 'raw' are unsupported)");
  }
  if (!(free_thresh < occupied_thresh)) {
    m.Fail("free_thresh", "a value below occupied_thresh (" + Shortest(occupied_thresh) + ")");
  }
  m.Finish();

  const std::string image_path = ResolveBeside(yaml_path, image);
  const GrayImage img = ReadMapImage(image_path);

  OccupancyGrid grid(img.width, img.height, resolution, Pose2{origin[0], origin[1], origin[2]});
  for (int row = 0; row < img.height; ++row) {
    for (int col = 0; col < img.width; ++col) {
      const double p = img.At(col, row);
      const double occ = negate ? p / 255.0 : (255.0 - p) / 255.0;
      Cell c = Cell::kUnknown;
      if (occ > occupied_thresh) {
        c = Cell::kOccupied;
      } else if (occ < free_thresh) {
        c = Cell::kFree;
      }
      grid.Set({col, img.height - 1 - row}, c);
    }
  }
  return grid;
}

void AddMapServerMap(OutputBatch& batch, const OccupancyGrid& grid, const std::string& yaml_path) {
  const std::filesystem::path pgm = std::filesystem::path(yaml_path).replace_extension(".pgm");
  GrayImage img{grid.width(), grid.height(), {}};
  img.pixels.resize(grid.cells().size());
  for (int row = 0; row < grid.height(); ++row) {
    for (int col = 0; col < grid.width(); ++col) {
      const Cell c = grid.At({col, grid.height() - 1 - row});
      const std::uint8_t v = c == Cell::kOccupied ? 0 : (c == Cell::kFree ? 254 : 205);
      img.pixels[static_cast<std::size_t>(row) * static_cast<std::size_t>(grid.width()) +
                 static_cast<std::size_t>(col)] = v;
    }
  }
  const Pose2& o = grid.origin();
  const std::string yaml = "image: " + pgm.filename().string() + "\n" + "mode: trinary\n" +
                           "resolution: " + Shortest(grid.resolution()) + "\n" + "origin: [" +
                           Shortest(o.x) + ", " + Shortest(o.y) + ", " + Shortest(o.theta) + "]\n" +
                           "negate: 0\n" + "occupied_thresh: 0.65\n" + "free_thresh: 0.196\n";
  batch.Add(pgm.string(), EncodePgm(img));
  batch.Add(yaml_path, yaml);
}

void SaveMapServerMap(const OccupancyGrid& grid, const std::string& yaml_path) {
  OutputBatch batch;
  AddMapServerMap(batch, grid, yaml_path);
  batch.Commit();
}

std::vector<std::string> MapServerFiles(const std::string& yaml_path) {
  std::vector<std::string> files{yaml_path};
  try {
    const YAML::Node n = YAML::LoadFile(yaml_path);
    if (n.IsMap() && n["image"] && n["image"].IsScalar()) {
      files.push_back(ResolveBeside(yaml_path, n["image"].as<std::string>()));
    }
  } catch (const std::exception&) {
    // The loader reports a malformed map; the list stays the YAML file alone.
  }
  return files;
}

}  // namespace dsloc
