// Fuzz target: the Petri-net YAML reader and the PNML and DOT writers of the nets it accepts.
// Source: dsloc net format (core/petri/README.md), ISO/IEC 15909-2 (core/io/petri_net_pnml.h).
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/io/petri_net_dot.h"
#include "core/io/petri_net_pnml.h"
#include "core/io/petri_net_yaml.h"
#include "tests/fuzz/fuzz_files.h"

// Input: the net's YAML text (parsed from memory).
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  dsloc::fuzz::ExpectCleanOutcome([&] {
    const dsloc::LoadedPetriNet loaded = dsloc::ParsePetriNetYaml(text, "fuzz.yaml");
    (void)dsloc::ToPnml(loaded.net, loaded.initial);
    (void)dsloc::ToDot(loaded.net, loaded.initial);
  });
  return 0;
}
