// The JSON schemas of the channels dsloc writes: the Foxglove types it uses (the fields it fills,
// as Foxglove publishes them) and dsloc.LocalizerStatus (marking and status measures per scan).
// Source: Foxglove schemas (docs.foxglove.dev/docs/visualization/message-schemas); JSON Schema.
#pragma once

#include <string>
#include <string_view>

namespace dsloc::foxglove {

// The schema of `name` (e.g. "foxglove.LaserScan", "dsloc.LocalizerStatus") as compact JSON
// text; throws std::invalid_argument for a name dsloc does not write.
std::string JsonSchema(std::string_view name);

}  // namespace dsloc::foxglove
