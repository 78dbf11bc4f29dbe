// A marking of a place/transition net (token count per place) and the one-token-per-category check.
// Source: Murata (1989) §II; Lee & Chung (2006) §III-A ("only one token ... for each category").
#pragma once

#include <string>
#include <vector>

#include "core/petri/petri_net.h"

namespace dsloc {

class Marking {
 public:
  Marking() = default;
  explicit Marking(std::vector<int> tokens) : tokens_(std::move(tokens)) {}
  // One token in each named place, zero elsewhere; throws PetriNetError for an unknown name.
  static Marking OfPlaces(const PetriNet& net, const std::vector<std::string>& place_ids);

  int operator[](int place) const { return tokens_[place]; }
  const std::vector<int>& tokens() const { return tokens_; }
  std::size_t size() const { return tokens_.size(); }
  bool operator==(const Marking&) const = default;

  // Ids of the places holding at least one token, in declaration order.
  std::vector<std::string> MarkedPlaces(const PetriNet& net) const;
  // "{P2,P3,P6,P8,P10,P13,P17}" in declaration order; a place with n > 1 tokens reads "P4*2".
  std::string ToString(const PetriNet& net) const;

 private:
  std::vector<int> tokens_;
};

// One message per broken rule: wrong size, negative counts, categories not holding exactly one
// token. Empty when the marking is valid for `net`.
std::vector<std::string> CategoryViolations(const PetriNet& net, const Marking& m);

// Throws PetriNetError listing every violation, prefixed by `context` (e.g. "after firing t9").
void CheckCategories(const PetriNet& net, const Marking& m, const std::string& context);

}  // namespace dsloc
