// `dsloc net`: write the localization Petri net (or another net file) as Graphviz DOT or PNML,
// with a marking drawn. Source: dsloc CLI; core/io/petri_net_dot.h, core/io/petri_net_pnml.h.
#pragma once

#include <CLI/CLI.hpp>

namespace dsloc::cli {

void AddNetCommand(CLI::App& app, int& exit_code);

}  // namespace dsloc::cli
