// Text of the localization keys: values, ranges and range checks as messages put them, and the
// key list for the docs. Source: dsloc input rules (core/io/yaml_map.h messages).
#include "core/localizer/localizer_key_text.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace dsloc {
namespace {

constexpr double kMax = std::numeric_limits<double>::max();

std::string FormatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string IntegerText(double v) { return std::to_string(static_cast<long long>(v)); }

std::string ChoiceList(const LocalizerKey& k, bool with_index) {
  std::string s;
  for (std::size_t i = 0; i < k.choices.size(); ++i) {
    s += (i == 0 ? "" : ", ") + (with_index ? std::to_string(i) + " " : "") +
         std::string(k.choices[i]);
  }
  return s;
}

std::string TypeName(KeyType t) {
  switch (t) {
    case KeyType::kNumber:
      return "number";
    case KeyType::kInteger:
      return "integer";
    case KeyType::kBool:
      return "bool";
    case KeyType::kChoice:
      return "choice";
  }
  return "";
}

std::string DefaultText(const LocalizerKey& k) {
  const std::string v = FormatKeyValue(k, KeyDefault(k));
  return k.unit.empty() ? v : v + " " + std::string(k.unit);
}

}  // namespace

std::string FormatKeyValue(const LocalizerKey& k, double v) {
  switch (k.type) {
    case KeyType::kNumber:
      return FormatNumber(v);
    case KeyType::kInteger:
      return IntegerText(v);
    case KeyType::kBool:
      return v != 0.0 ? "true" : "false";
    case KeyType::kChoice: {
      const auto i = static_cast<std::size_t>(v);
      return v >= 0 && i < k.choices.size() ? std::string(k.choices[i]) : "?";
    }
  }
  return "";
}

std::string DescribeKeyRange(const LocalizerKey& k) {
  const KeyRange& r = k.range;
  switch (k.type) {
    case KeyType::kNumber:
      if (r.lo == -kMax && r.hi == kMax) return "a finite number";
      if (r.hi == kMax)
        return std::string("a finite number ") + (r.lo_open ? "> " : ">= ") + FormatNumber(r.lo);
      return "a number in " + std::string(r.lo_open ? "(" : "[") + FormatNumber(r.lo) + ", " +
             FormatNumber(r.hi) + "]";
    case KeyType::kInteger:
      return "an integer in [" + IntegerText(r.lo) + ", " + IntegerText(r.hi) + "]";
    case KeyType::kBool:
      return "true or false";
    case KeyType::kChoice:
      return "one of {" + ChoiceList(k, false) + "}";
  }
  return "";
}

std::string CheckKeyValue(const LocalizerKey& k, double v) {
  if (!std::isfinite(v)) return "a finite number";
  switch (k.type) {
    case KeyType::kNumber:
      return k.range.Contains(v) ? "" : DescribeKeyRange(k);
    case KeyType::kInteger:
      return std::floor(v) == v && k.range.Contains(v) ? "" : DescribeKeyRange(k);
    case KeyType::kBool:
      return v == 0.0 || v == 1.0 ? "" : "0 or 1 (false or true)";
    case KeyType::kChoice: {
      const double last = static_cast<double>(k.choices.size()) - 1.0;
      if (std::floor(v) == v && v >= 0.0 && v <= last) return "";
      return "an index in [0, " + IntegerText(last) + "] (" + ChoiceList(k, true) + ")";
    }
  }
  return "";
}

std::string LocalizerKeysMarkdown() {
  std::string s = "| key | type | values | default | what it sets |\n|---|---|---|---|---|\n";
  for (const LocalizerKey& k : LocalizerKeys()) {
    s += "| `" + std::string(k.name) + "` | " + TypeName(k.type) + " | " + DescribeKeyRange(k) +
         " | " + DefaultText(k) + " | " + std::string(k.doc) + " |\n";
  }
  return s;
}

std::string LocalizerKeysText() {
  std::size_t name_w = 0, range_w = 0, default_w = 0;
  for (const LocalizerKey& k : LocalizerKeys()) {
    name_w = std::max(name_w, k.name.size());
    range_w = std::max(range_w, DescribeKeyRange(k).size());
    default_w = std::max(default_w, DefaultText(k).size());
  }
  const auto pad = [](std::string s, std::size_t w) { return s + std::string(w - s.size(), ' '); };
  std::string s;
  for (const LocalizerKey& k : LocalizerKeys()) {
    s += pad(std::string(k.name), name_w) + "  " + pad(TypeName(k.type), 7) + "  " +
         pad(DescribeKeyRange(k), range_w) + "  " + pad(DefaultText(k), default_w) + "  " +
         std::string(k.doc) + "\n";
  }
  return s;
}

}  // namespace dsloc
