// YamlMap's list getters: fixed-length number lists, points, names and lists of mappings.
// Source: yaml-cpp 0.7 node API; dsloc input rules (lists capped at kMaxListLength).
#include <string>
#include <vector>

#include "core/io/internal/yaml_node_text.h"
#include "core/io/yaml_map.h"

namespace dsloc {

using io_internal::Mark;
using io_internal::Show;

std::vector<double> YamlMap::Numbers(const std::string& key, std::size_t n, Range r) {
  const YAML::Node node = Get(key);
  if (!node.IsSequence() || node.size() != n) {
    Fail(key, "a list of " + std::to_string(n) + " numbers");
  }
  std::vector<double> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.push_back(ToNumber(node[i], key + "[" + std::to_string(i) + "]", r));
  }
  return out;
}

Vec2 YamlMap::Point(const std::string& key, Range r) {
  const auto v = Numbers(key, 2, r);
  return {v[0], v[1]};
}

std::vector<Vec2> YamlMap::Points(const std::string& key, std::size_t min_count) {
  const YAML::Node node = Get(key);
  if (!node.IsSequence() || node.size() < min_count) {
    Fail(key, "a list of at least " + std::to_string(min_count) + " points [x, y]");
  }
  if (node.size() > kMaxListLength) {
    Fail(key, "at most " + std::to_string(kMaxListLength) + " points (the list cap), not " +
                  std::to_string(node.size()));
  }
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string k = key + "[" + std::to_string(i) + "]";
    const YAML::Node p = node[i];
    if (!p.IsSequence() || p.size() != 2) {
      throw InputError(file_ + ":" + Mark(p) + KeyPath(k) + ": expected a point [x, y], got " +
                       Show(p));
    }
    out.push_back({ToNumber(p[0], k, Range::Coordinate()), ToNumber(p[1], k, Range::Coordinate())});
  }
  return out;
}

std::vector<std::string> YamlMap::Strings(const std::string& key, std::size_t min_count) {
  const YAML::Node node = Get(key);
  if (!node.IsSequence() || node.size() < min_count) {
    Fail(key, "a list of at least " + std::to_string(min_count) + " names");
  }
  std::vector<std::string> out;
  for (std::size_t i = 0; i < node.size(); ++i) {
    if (!node[i].IsScalar() || node[i].Scalar().empty()) {
      throw InputError(file_ + ":" + Mark(node[i]) + KeyPath(key + "[" + std::to_string(i) + "]") +
                       ": expected a name, got " + Show(node[i]));
    }
    out.push_back(node[i].Scalar());
  }
  return out;
}

std::vector<YamlMap> YamlMap::MapList(const std::string& key) {
  used_.insert(key);
  if (!Has(key)) return {};
  const YAML::Node n = Get(key);
  if (!n.IsSequence()) Fail(key, "a list of mappings");
  if (n.size() > kMaxListLength) {
    Fail(key, "at most " + std::to_string(kMaxListLength) + " entries (the list cap), not " +
                  std::to_string(n.size()));
  }
  std::vector<YamlMap> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    out.emplace_back(n[i], file_, KeyPath(key) + "[" + std::to_string(i) + "]");
  }
  return out;
}

}  // namespace dsloc
