// Graphviz DOT drawing of a Petri net with its current marking (tokens, categories as clusters).
// Source: Graphviz DOT language reference (https://graphviz.org/doc/info/lang.html).
#pragma once

#include <string>

#include "core/petri/marking.h"
#include "core/petri/petri_net.h"

namespace dsloc {

// Places are circles labelled with their id and one "●" per token (a count beyond 3), with their
// description as an external label, filled when marked; each category is a cluster; transitions
// are boxes labelled with their id (and event, if external), drawn bold when enabled. Input/output
// arcs are solid, read arcs dashed and double-headed; weights > 1 are edge labels. Everything is
// emitted in the net's declaration order and edges are sorted, so equal inputs give identical
// bytes.
std::string ToDot(const PetriNet& net, const Marking& marking);

}  // namespace dsloc
