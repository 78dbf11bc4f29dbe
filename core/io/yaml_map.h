// Strict reader for one YAML mapping: typed, range-checked getters and rejection of unknown keys.
// Source: dsloc input rules; errors read "file:line:col: key.path: expected ..., got ...".
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/common/pose2.h"
#include "core/io/input_error.h"

namespace dsloc {

// The largest |x| or |y| (m) of a position in any file: keeps the physics engine (single
// precision) and grids away from absurd numbers such as 1e308.
inline constexpr double kMaxCoordinate = 1e4;

// A closed interval for numbers read from files; non-finite values are always rejected.
struct Range {
  double lo = -std::numeric_limits<double>::max();
  double hi = std::numeric_limits<double>::max();
  bool lo_open = false;  // true: value must be > lo
  static Range Positive() { return {0.0, std::numeric_limits<double>::max(), true}; }
  static Range NonNegative() { return {0.0}; }
  static Range Between(double lo, double hi) { return {lo, hi}; }
  static Range Any() { return {}; }
  static Range Coordinate() { return {-kMaxCoordinate, kMaxCoordinate}; }
  std::string Describe() const;
  bool Contains(double v) const { return (lo_open ? v > lo : v >= lo) && v <= hi; }
};

// Caps on a YAML input file: its size and how deep mappings and lists nest in it.
inline constexpr std::uintmax_t kMaxYamlBytes = 16u << 20;
inline constexpr int kMaxYamlDepth = 64;

// The most entries a list in a file may hold (points, walkers, segments, ...).
inline constexpr std::size_t kMaxListLength = 10000;

class YamlMap {
 public:
  // node must be a mapping; path is the dotted key path of node inside file ("" at the top).
  YamlMap(YAML::Node node, std::string file, std::string path);
  static YamlMap LoadFile(const std::string& file);

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  bool Has(const std::string& key) const;

  double Number(const std::string& key, Range r = Range::Any());
  double NumberOr(const std::string& key, double fallback, Range r = Range::Any());
  std::int64_t Integer(const std::string& key, std::int64_t lo, std::int64_t hi);
  std::int64_t IntegerOr(const std::string& key, std::int64_t fallback, std::int64_t lo,
                         std::int64_t hi);
  std::uint64_t Seed(const std::string& key, std::uint64_t fallback);
  bool BoolOr(const std::string& key, bool fallback);
  std::string String(const std::string& key);
  std::string StringOr(const std::string& key, const std::string& fallback);
  std::string Choice(const std::string& key, const std::vector<std::string>& allowed,
                     const std::string& fallback);
  // A fixed-length list of numbers, e.g. a point [x, y] or a pose [x, y, theta_deg].
  std::vector<double> Numbers(const std::string& key, std::size_t n, Range r = Range::Any());
  Vec2 Point(const std::string& key, Range r = Range::Coordinate());
  // A list of at least min_count non-empty strings.
  std::vector<std::string> Strings(const std::string& key, std::size_t min_count);
  // Points lie within Range::Coordinate(); at most kMaxListLength of them.
  std::vector<Vec2> Points(const std::string& key, std::size_t min_count);
  YamlMap Map(const std::string& key);
  std::vector<YamlMap> MapList(const std::string& key);  // missing key -> empty list
  // The path of `key`, for messages: "file:line:col: path.key".
  std::string Where(const std::string& key) const;
  [[noreturn]] void Fail(const std::string& key, const std::string& expected) const;

  // Rejects every key that no getter asked for. Call once after reading all keys.
  void Finish() const;

 private:
  YAML::Node Get(const std::string& key);
  std::string KeyPath(const std::string& key) const;
  double ToNumber(const YAML::Node& n, const std::string& key, Range r) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> used_;
  mutable std::set<std::string> asked_;  // keys looked up with Has(): known, for messages
};

// A seed written as decimal digits only, 0 .. 2^64-1 ("-1", "+1", " 1", "1e3" and 2^64 are
// not seeds); the one parser of the YAML key and the CLI flags.
std::optional<std::uint64_t> ParseSeed(const std::string& text);

// Resolves `relative` against the folder holding `file` (absolute paths are kept).
std::string ResolveBeside(const std::string& file, const std::string& relative);

}  // namespace dsloc
