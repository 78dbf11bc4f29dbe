// Writes values into YAML documents along dotted key paths.
// Source: yaml-cpp 0.7 node API (node assignment, sequence iteration).
#include "scenarios/yaml_patch.h"

#include <cstddef>

namespace dsloc {
namespace {

std::vector<std::string> Split(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    parts.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) return parts;
    start = dot + 1;
  }
}

void Set(YAML::Node node, const std::vector<std::string>& parts, std::size_t i,
         const std::string& value) {
  if (!node.IsMap()) return;  // the loader reports the shape
  const std::string& part = parts[i];
  const bool every = part.size() > 3 && part.compare(part.size() - 3, 3, "[*]") == 0;
  const std::string key = every ? part.substr(0, part.size() - 3) : part;
  const YAML::Node current = static_cast<const YAML::Node&>(node)[key];
  if (every) {
    if (!current || !current.IsSequence() || i + 1 == parts.size()) return;
    for (YAML::Node element : current) Set(element, parts, i + 1, value);
    return;
  }
  if (i + 1 == parts.size()) {
    if (current && current.IsScalar()) {
      YAML::Node scalar = current;
      scalar = value;  // in place: the key keeps its place (and line) in the file
    } else {
      node[key] = value;
    }
    return;
  }
  if (!current) node[key] = YAML::Node(YAML::NodeType::Map);
  Set(static_cast<const YAML::Node&>(node)[key], parts, i + 1, value);
}

}  // namespace

void ApplyYamlPatch(YAML::Node root, const YamlPatch& patch) {
  for (const YamlSet& s : patch) Set(root, Split(s.path), 0, s.value);
}

YamlMap LoadPatchedYaml(const std::string& file, const YamlPatch& patch) {
  YamlMap checked = YamlMap::LoadFile(file);  // the loader's own errors for the file itself
  if (patch.empty()) return checked;
  YAML::Node root = YAML::LoadFile(file);
  ApplyYamlPatch(root, patch);
  return YamlMap(root, file, "");
}

}  // namespace dsloc
