// Loader for Petri nets written in dsloc's YAML net format.
// Source: dsloc input rules (core/io/yaml_map.h); yaml-cpp 0.7 node API.
#include "core/io/petri_net_yaml.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/io/input_error.h"
#include "core/io/yaml_map.h"
#include "core/petri/localization_net.h"
#include "core/petri/petri_error.h"

namespace dsloc {
namespace {

constexpr std::int64_t kMaxCount = 1'000'000;

std::string At(const std::string& source, const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return source + ": ";
  return source + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) + ": ";
}

std::string JoinIds(const std::map<std::string, int>& ids) {
  std::string s;
  for (const auto& [id, index] : ids) s += (s.empty() ? "" : ", ") + id;
  return s;
}

class NetReader {
 public:
  NetReader(YAML::Node root, std::string source)
      : raw_(root), top_(root, source, ""), source_(std::move(source)) {}

  LoadedPetriNet Read() {
    const std::string name = top_.String("net");
    ReadCategories();
    ReadPlaces();
    ReadTransitions();
    top_.Finish();
    CheckInitialMarking();
    try {
      PetriNet net(name, places_, categories_, transitions_);
      CheckBalance(net);
      return {std::move(net), Marking(tokens_)};
    } catch (const PetriNetError& e) {
      throw InputError(source_ + ": " + e.what());
    }
  }

 private:
  void ClaimId(YamlMap& m, const std::string& id, const std::string& what) {
    if (!ids_.insert(id).second) {
      throw InputError(m.Where("id") + ": duplicate id '" + id + "' (" + what +
                       "; places and transitions share one id space)");
    }
  }

  void ReadCategories() {
    for (YamlMap c : top_.MapList("categories")) {
      Category cat{c.String("id"), c.StringOr("label", ""), {}};
      if (category_index_.count(cat.id) != 0) {
        throw InputError(c.Where("id") + ": duplicate category id '" + cat.id + "'");
      }
      c.Finish();
      category_index_[cat.id] = static_cast<int>(categories_.size());
      category_where_.push_back(c.Where("id"));
      categories_.push_back(std::move(cat));
    }
  }

  void ReadPlaces() {
    std::vector<YamlMap> list = top_.MapList("places");
    if (list.empty()) top_.Fail("places", "a non-empty list of places");
    for (YamlMap p : list) {
      Place place{p.String("id"), p.StringOr("label", "")};
      ClaimId(p, place.id, "place");
      const std::string cat = p.StringOr("category", "");
      if (!cat.empty()) {
        const auto it = category_index_.find(cat);
        if (it == category_index_.end()) {
          throw InputError(p.Where("category") + ": unknown category '" + cat +
                           "' (categories: " + JoinIds(category_index_) + ")");
        }
        categories_[it->second].places.push_back(static_cast<int>(places_.size()));
      }
      tokens_.push_back(static_cast<int>(p.IntegerOr("tokens", 0, 0, kMaxCount)));
      p.Finish();
      place_index_[place.id] = static_cast<int>(places_.size());
      places_.push_back(std::move(place));
    }
  }

  // `raw` is the node of `key` inside `owner` (a mapping place id -> weight) or undefined.
  std::vector<Arc> ReadArcs(YamlMap& owner, const YAML::Node& raw, const std::string& key) {
    if (!owner.Has(key)) return {};
    YamlMap arcs = owner.Map(key);
    std::vector<Arc> out;
    std::set<std::string> seen;
    for (const auto& kv : raw) {
      const std::string id = kv.first.Scalar();
      const std::string path = arcs.path() + "." + id;
      if (!seen.insert(id).second) {
        throw InputError(At(source_, kv.first) + path + ": place '" + id + "' listed twice");
      }
      const auto it = place_index_.find(id);
      if (it == place_index_.end()) {
        throw InputError(At(source_, kv.first) + path + ": unknown place '" + id +
                         "' (places: " + JoinIds(place_index_) + ")");
      }
      out.push_back({it->second, static_cast<int>(arcs.Integer(id, 1, kMaxCount))});
    }
    arcs.Finish();
    return out;
  }

  void ReadTransitions() {
    std::vector<YamlMap> list = top_.MapList("transitions");
    const YAML::Node& root = raw_;  // const access never inserts keys
    const YAML::Node raw_list = root["transitions"];
    for (std::size_t i = 0; i < list.size(); ++i) {
      YamlMap& t = list[i];
      const YAML::Node raw = raw_list[i];
      Transition tr;
      tr.id = t.String("id");
      ClaimId(t, tr.id, "transition");
      tr.paper = t.StringOr("paper", "");
      tr.event = t.StringOr("event", "");
      tr.label = t.StringOr("label", "");
      tr.inputs = ReadArcs(t, raw["in"], "in");
      tr.outputs = ReadArcs(t, raw["out"], "out");
      tr.reads = ReadArcs(t, raw["read"], "read");
      if (tr.inputs.empty() && tr.outputs.empty()) {
        t.Fail("in", "at least one input or output arc for transition " + tr.id);
      }
      for (const Arc& r : tr.reads) {
        for (const auto* side : {&tr.inputs, &tr.outputs}) {
          for (const Arc& a : *side) {
            if (a.place == r.place) {
              throw InputError(t.Where("read") + ": place " + places_[r.place].id +
                               " is read and also consumed or produced by " + tr.id +
                               " (a read arc is already a self-loop)");
            }
          }
        }
      }
      t.Finish();
      transition_where_.push_back(t.Where("id"));
      transitions_.push_back(std::move(tr));
    }
  }

  void CheckInitialMarking() const {
    for (std::size_t c = 0; c < categories_.size(); ++c) {
      const Category& cat = categories_[c];
      if (cat.places.empty()) {
        throw InputError(category_where_[c] + ": category " + cat.id + " has no places");
      }
      int total = 0;
      std::string marked;
      for (int p : cat.places) {
        total += tokens_[p];
        if (tokens_[p] > 0) {
          marked += (marked.empty() ? "" : ", ") + places_[p].id + "=" + std::to_string(tokens_[p]);
        }
      }
      if (total != 1) {
        throw InputError(category_where_[c] + ": category " + cat.id + " holds " +
                         std::to_string(total) + " initial tokens" +
                         (marked.empty() ? "" : " (" + marked + ")") +
                         ", expected exactly one (set `tokens: 1` on one of its places)");
      }
    }
  }

  void CheckBalance(const PetriNet& net) const {
    const auto& ts = net.transitions();
    for (std::size_t t = 0; t < ts.size(); ++t) {
      std::map<int, int> flow;
      for (const Arc& a : ts[t].inputs) {
        if (net.CategoryOf(a.place) >= 0) flow[net.CategoryOf(a.place)] -= a.weight;
      }
      for (const Arc& a : ts[t].outputs) {
        if (net.CategoryOf(a.place) >= 0) flow[net.CategoryOf(a.place)] += a.weight;
      }
      for (const auto& [c, delta] : flow) {
        if (delta != 0) {
          throw InputError(transition_where_[t] + ": transition " + ts[t].id +
                           " changes the token count of category " + categories_[c].id + " by " +
                           std::to_string(delta) +
                           " (each firing must move a token within the category)");
        }
      }
    }
  }

  YAML::Node raw_;
  YamlMap top_;
  std::string source_;
  std::vector<Category> categories_;
  std::vector<std::string> category_where_;
  std::vector<Place> places_;
  std::vector<int> tokens_;
  std::vector<Transition> transitions_;
  std::vector<std::string> transition_where_;
  std::map<std::string, int> category_index_;
  std::map<std::string, int> place_index_;
  std::set<std::string> ids_;
};

}  // namespace

LoadedPetriNet ParsePetriNetYaml(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ":" + std::to_string(e.mark.line + 1) + ":" +
                     std::to_string(e.mark.column + 1) + ": malformed YAML: " + e.msg);
  }
  if (!root || root.IsNull()) throw InputError(source + ": empty file, expected a Petri net");
  return NetReader(root, source).Read();
}

LoadedPetriNet LoadPetriNetYamlFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  return ParsePetriNetYaml(text.str(), path);
}

LoadedPetriNet LoadLocalizationNet() {
  return ParsePetriNetYaml(std::string(LocalizationNetYamlText()),
                           "<embedded> " + std::string(kLocalizationNetSource));
}

}  // namespace dsloc
