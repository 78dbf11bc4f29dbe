// PNML export of a Petri net with a marking: ISO/IEC 15909-2 place/transition net (ptnet).
// Source: ISO/IEC 15909-2:2011 and the PNML 2009 grammar (http://www.pnml.org/version-2009/).
#pragma once

#include <string>

#include "core/petri/marking.h"
#include "core/petri/petri_net.h"

namespace dsloc {

// One <net type=".../ptnet"> on one page. `marking` becomes the places' initialMarking (omitted
// for empty places); arc weights > 1 become inscriptions. A read arc is written as the plain P/T
// self-loop pair (place -> transition, transition -> place). Categories, labels, the paper's
// transition numbers and event names go into <toolspecific tool="dsloc">, which PNML tools ignore.
// Output order follows the net's declaration order, so equal inputs give identical bytes.
std::string ToPnml(const PetriNet& net, const Marking& marking);

}  // namespace dsloc
