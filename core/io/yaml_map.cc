// Strict reader for one YAML mapping: typed, range-checked getters and rejection of unknown keys.
// Source: yaml-cpp 0.7 node API; dsloc input rules.
#include "core/io/yaml_map.h"

#include <yaml-cpp/depthguard.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

#include "core/io/internal/yaml_node_text.h"

namespace dsloc {
namespace {

using io_internal::Mark;
using io_internal::Show;

std::string FormatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The first place where the text nests deeper than kMaxYamlDepth (flow brackets plus block
// indentation levels), as "file:line: ..."; empty when it does not. Quotes and comments are
// skipped roughly: a false alarm needs > kMaxYamlDepth brackets inside strings.
std::string NestingProblem(const std::string& file) {
  std::ifstream in(file);
  std::string line;
  std::vector<std::size_t> indents;  // block indentation levels open above this line
  int flow = 0, line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::size_t first = line.find_first_not_of(' ');
    if (flow == 0 && first != std::string::npos && line[first] != '#') {
      while (!indents.empty() && indents.back() >= first) indents.pop_back();
      indents.push_back(first);
    }
    char quote = 0;
    for (const char c : line) {
      if (quote) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '#') {
        break;
      } else if (c == '[' || c == '{') {
        ++flow;
      } else if (c == ']' || c == '}') {
        flow = std::max(0, flow - 1);
      }
      const int depth = flow + static_cast<int>(indents.size());
      if (depth > kMaxYamlDepth) {
        return file + ":" + std::to_string(line_no) + ": nesting deeper than " +
               std::to_string(kMaxYamlDepth) + " levels (the cap for input files)";
      }
    }
  }
  return "";
}

}  // namespace

std::optional<std::uint64_t> ParseSeed(const std::string& text) {
  if (text.empty() || text.size() > 20) return std::nullopt;
  for (const char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
  }
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

std::string Range::Describe() const {
  const double big = std::numeric_limits<double>::max();
  if (lo == -big && hi == big) return "a finite number";
  if (hi == big)
    return std::string("a finite number ") + (lo_open ? "> " : ">= ") + FormatNumber(lo);
  return "a number in " + std::string(lo_open ? "(" : "[") + FormatNumber(lo) + ", " +
         FormatNumber(hi) + "]";
}

YamlMap::YamlMap(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap()) {
    throw InputError(file_ + ":" + Mark(node_) + (path_.empty() ? "top level" : path_) +
                     ": expected a mapping of keys, got " + Show(node_));
  }
}

YamlMap YamlMap::LoadFile(const std::string& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    throw InputError(file + ": is a folder, expected a YAML file");
  }
  if (!std::filesystem::exists(file, ec))
    throw InputError(file + ": cannot open file (no such file)");
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open file (not readable)");
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (!ec && size > kMaxYamlBytes) {
    throw InputError(file + ": " + std::to_string(size) + " bytes, above the cap of " +
                     std::to_string(kMaxYamlBytes) + " bytes for a YAML file");
  }
  const std::string depth = NestingProblem(file);
  if (!depth.empty()) throw InputError(depth);
  YAML::Node root;
  try {
    root = YAML::Load(in);
  } catch (const YAML::DeepRecursion& e) {
    throw InputError(file + ":" + std::to_string(e.mark.line + 1) + ": nesting deeper than " +
                     std::to_string(kMaxYamlDepth) + " levels (the cap for input files)");
  } catch (const YAML::Exception& e) {
    throw InputError(file + ":" + std::to_string(e.mark.line + 1) + ":" +
                     std::to_string(e.mark.column + 1) + ": malformed YAML: " + e.msg);
  }
  if (!root || root.IsNull()) throw InputError(file + ": empty file, expected a YAML mapping");
  return YamlMap(root, file, "");
}

std::string YamlMap::KeyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

std::string YamlMap::Where(const std::string& key) const {
  const YAML::Node n = node_[key];
  return file_ + ":" + Mark(n ? n : node_) + KeyPath(key);
}

void YamlMap::Fail(const std::string& key, const std::string& expected) const {
  const YAML::Node n = node_[key];
  throw InputError(Where(key) + ": expected " + expected + ", got " + (n ? Show(n) : "nothing"));
}

bool YamlMap::Has(const std::string& key) const {
  asked_.insert(key);
  return static_cast<bool>(node_[key]);
}

YAML::Node YamlMap::Get(const std::string& key) {
  used_.insert(key);
  const YAML::Node n = node_[key];
  if (!n) throw InputError(file_ + ":" + Mark(node_) + KeyPath(key) + ": required key is missing");
  return n;
}

double YamlMap::ToNumber(const YAML::Node& n, const std::string& key, Range r) const {
  double v = 0.0;
  bool ok = n.IsScalar();
  if (ok) {
    const std::string& s = n.Scalar();
    std::size_t used = 0;
    try {
      v = std::stod(s, &used);
    } catch (const std::exception&) {
      ok = false;
    }
    ok = ok && used == s.size();
  }
  if (!ok || !std::isfinite(v) || !r.Contains(v)) {
    throw InputError(file_ + ":" + Mark(n) + KeyPath(key) + ": expected " + r.Describe() +
                     ", got " + Show(n));
  }
  return v;
}

double YamlMap::Number(const std::string& key, Range r) { return ToNumber(Get(key), key, r); }

double YamlMap::NumberOr(const std::string& key, double fallback, Range r) {
  used_.insert(key);
  return Has(key) ? Number(key, r) : fallback;
}

std::int64_t YamlMap::Integer(const std::string& key, std::int64_t lo, std::int64_t hi) {
  const YAML::Node n = Get(key);
  std::int64_t v = 0;
  bool ok = n.IsScalar();
  if (ok) {
    const std::string& s = n.Scalar();
    std::size_t used = 0;
    try {
      v = std::stoll(s, &used);
    } catch (const std::exception&) {
      ok = false;
    }
    ok = ok && used == s.size() && v >= lo && v <= hi;
  }
  if (!ok) {
    throw InputError(Where(key) + ": expected an integer in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "], got " + Show(n));
  }
  return v;
}

std::int64_t YamlMap::IntegerOr(const std::string& key, std::int64_t fallback, std::int64_t lo,
                                std::int64_t hi) {
  used_.insert(key);
  return Has(key) ? Integer(key, lo, hi) : fallback;
}

std::uint64_t YamlMap::Seed(const std::string& key, std::uint64_t fallback) {
  used_.insert(key);
  if (!Has(key)) return fallback;
  const YAML::Node n = Get(key);
  const std::optional<std::uint64_t> v = ParseSeed(n.IsScalar() ? n.Scalar() : "");
  if (!v) Fail(key, "an unsigned 64-bit integer seed");
  return *v;
}

bool YamlMap::BoolOr(const std::string& key, bool fallback) {
  used_.insert(key);
  if (!Has(key)) return fallback;
  const YAML::Node n = Get(key);
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    if (s == "true") return true;
    if (s == "false") return false;
  }
  Fail(key, "true or false");
}

std::string YamlMap::String(const std::string& key) {
  const YAML::Node n = Get(key);
  if (!n.IsScalar() || n.Scalar().empty()) Fail(key, "a non-empty string");
  return n.Scalar();
}

std::string YamlMap::StringOr(const std::string& key, const std::string& fallback) {
  used_.insert(key);
  return Has(key) ? String(key) : fallback;
}

std::string YamlMap::Choice(const std::string& key, const std::vector<std::string>& allowed,
                            const std::string& fallback) {
  const std::string v = StringOr(key, fallback);
  for (const auto& a : allowed) {
    if (a == v) return v;
  }
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  Fail(key, "one of {" + list + "}");
}

YamlMap YamlMap::Map(const std::string& key) { return YamlMap(Get(key), file_, KeyPath(key)); }

void YamlMap::Finish() const {
  std::set<std::string> seen;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) {
      throw InputError(file_ + ":" + Mark(kv.first) + (path_.empty() ? "top level" : path_) +
                       ": expected a plain key, got " + Show(kv.first));
    }
    const std::string k = kv.first.Scalar();
    if (!seen.insert(k).second) {
      throw InputError(file_ + ":" + Mark(kv.first) + KeyPath(k) + ": duplicate key");
    }
    if (used_.count(k) == 0) {
      std::set<std::string> names = used_;
      names.insert(asked_.begin(), asked_.end());
      std::string known;
      for (const auto& u : names) known += (known.empty() ? "" : ", ") + u;
      throw InputError(file_ + ":" + Mark(kv.first) + KeyPath(k) +
                       ": unknown key (known keys: " + known + ")");
    }
  }
}

std::string ResolveBeside(const std::string& file, const std::string& relative) {
  const std::filesystem::path p(relative);
  if (p.is_absolute()) return relative;
  return (std::filesystem::path(file).parent_path() / p).lexically_normal().string();
}

}  // namespace dsloc
