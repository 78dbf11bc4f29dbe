// Loader for Petri nets written in dsloc's YAML net format (see core/petri/README.md).
// Source: dsloc input rules (core/io/yaml_map.h); net semantics in core/petri/petri_net.h.
#pragma once

#include <string>

#include "core/petri/marking.h"
#include "core/petri/petri_net.h"

namespace dsloc {

struct LoadedPetriNet {
  PetriNet net;
  Marking initial;  // the places' `tokens:`; satisfies the category invariant
};

// Parses `text`; `source` names it in errors ("file:line:col: key.path: ..."). Throws InputError
// for malformed YAML, unknown keys, duplicate ids, unknown places or categories in references,
// weights that are not positive integers, a category without places, an initial marking that does
// not put exactly one token in every category, and transitions that do not conserve the token
// count of every category they touch.
LoadedPetriNet ParsePetriNetYaml(const std::string& text, const std::string& source);
LoadedPetriNet LoadPetriNetYamlFile(const std::string& path);

// The localization net built into the library (core/petri/localization_net.yaml); no file access.
LoadedPetriNet LoadLocalizationNet();

}  // namespace dsloc
