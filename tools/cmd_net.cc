// `dsloc net`: the localization Petri net as DOT or PNML with a marking.
// Source: dsloc CLI.
#include "tools/cmd_net.h"

#include <iostream>
#include <memory>
#include <sstream>

#include "core/io/input_error.h"
#include "core/io/petri_net_dot.h"
#include "core/io/petri_net_pnml.h"
#include "core/io/petri_net_yaml.h"
#include "core/petri/petri_error.h"
#include "tools/cli_common.h"

namespace dsloc::cli {
namespace {

struct NetOptions {
  bool dot = false;
  bool pnml = false;
  std::string net_file;
  std::string marking;
  std::string output;
};

Marking ParseMarking(const PetriNet& net, const std::string& text) {
  std::vector<std::string> places;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto b = item.find_first_not_of(" []{}");
    const auto e = item.find_last_not_of(" []{}");
    if (b == std::string::npos) continue;
    places.push_back(item.substr(b, e - b + 1));
  }
  for (const auto& p : places) {
    if (!net.PlaceIndex(p)) throw InputError("--marking: unknown place '" + p + "'");
  }
  const Marking m = Marking::OfPlaces(net, places);
  const auto violations = CategoryViolations(net, m);
  if (!violations.empty()) {
    throw InputError("--marking: not one token per category: " + violations.front());
  }
  return m;
}

int RunNet(const NetOptions& o) {
  if (o.dot == o.pnml) throw InputError("give exactly one of --dot or --pnml");
  if (o.output != "-") PrepareOutputs({o.output}, {o.net_file});
  const LoadedPetriNet loaded =
      o.net_file.empty() ? LoadLocalizationNet() : LoadPetriNetYamlFile(o.net_file);
  const Marking m = o.marking.empty() ? loaded.initial : ParseMarking(loaded.net, o.marking);
  const std::string text = o.dot ? ToDot(loaded.net, m) : ToPnml(loaded.net, m);
  if (o.output.empty() || o.output == "-") {
    std::cout << text;
  } else {
    WriteFileAtomically(o.output, text);
  }
  return kExitOk;
}

}  // namespace

void AddNetCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<NetOptions>();
  CLI::App* sub = app.add_subcommand(
      "net", "Write the localization Petri net as Graphviz DOT or PNML with a marking drawn");
  sub->add_flag("--dot", o->dot, "Graphviz DOT (render with: dot -Tpng net.dot -o net.png)");
  sub->add_flag("--pnml", o->pnml, "PNML (ISO/IEC 15909-2 place/transition net)");
  sub->add_option("--net", o->net_file, "A net YAML file instead of the built-in localization net");
  sub->add_option(
      "--marking", o->marking,
      "Marked places, e.g. P2,P3,P5,P7,P10,P12,P16 (default: the net's initial marking)");
  sub->add_option("-o,--output", o->output, "Output file (default: standard output)");
  sub->callback([o, &exit_code] {
    try {
      exit_code = RunNet(*o);
    } catch (const PetriNetError& e) {
      throw InputError(e.what());
    }
  });
}

}  // namespace dsloc::cli
