// Petri net DOT drawing: tokens, clusters, enabled transitions, weights, determinism, Graphviz.
// Source: core/io/petri_net_dot.h.
#include "core/io/petri_net_dot.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "core/io/petri_net_yaml.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

TEST(PetriNetDot, DrawsTokensClustersAndEnabledTransitions) {
  const LoadedPetriNet n = LoadLocalizationNet();
  const std::string dot = ToDot(n.net, n.initial);
  EXPECT_THAT(dot, HasSubstr("subgraph \"cluster_set7\" {\n    label=\"set7: robot position\";"));
  EXPECT_THAT(dot, HasSubstr("\"P17\" [shape=circle, width=0.6, fixedsize=true, label=\"P17\\n●\", "
                             "xlabel=\"position unknown\", style=filled"));
  EXPECT_THAT(dot, HasSubstr("\"P16\" [shape=circle, width=0.6, fixedsize=true, label=\"P16\\n \", "
                             "xlabel=\"position from localizer\"];"));
  EXPECT_THAT(dot, HasSubstr("\"t1\" [shape=box, height=0.2, label=\"t1\\n[Poly]\", penwidth=2.5"));
  EXPECT_THAT(dot, HasSubstr("\"t2\" [shape=box, height=0.2, label=\"t2\\n[Npoly]\", color="));
  EXPECT_THAT(dot, HasSubstr("\"P1\" -> \"t9_from_P10\" [style=dashed, dir=both"));
  EXPECT_THAT(dot, HasSubstr("label=\"dsloc_localization {P2,P3,P6,P8,P10,P13,P17}\""));
}

TEST(PetriNetDot, OutputIsDeterministicAndEdgesSorted) {
  const LoadedPetriNet a = LoadLocalizationNet();
  const LoadedPetriNet b = LoadLocalizationNet();
  const std::string dot = ToDot(a.net, a.initial);
  EXPECT_EQ(dot, ToDot(b.net, b.initial));
  std::vector<std::string> edges;
  std::size_t pos = 0;
  while ((pos = dot.find('\n', pos)) != std::string::npos) {
    const std::size_t end = dot.find('\n', pos + 1);
    const std::string line = dot.substr(pos + 1, end - pos - 1);
    if (line.find(" -> ") != std::string::npos) edges.push_back(line);
    pos = end;
  }
  EXPECT_GT(edges.size(), 60u);
  EXPECT_TRUE(std::is_sorted(edges.begin(), edges.end()));
  // A different marking changes only what it should.
  const Marking m = Marking::OfPlaces(a.net, {"P2", "P3", "P5", "P7", "P10", "P12", "P16"});
  EXPECT_THAT(ToDot(a.net, m), Not(HasSubstr("label=\"P17\\n●\"")));
}

TEST(PetriNetDot, WeightsAndManyTokens) {
  std::vector<Transition> ts(1);
  ts[0] = {"t", "", "", "", {{0, 2}}, {{1, 1}}, {}};
  const PetriNet net("w", {{"A", "say \"a\""}, {"B", ""}}, {}, std::move(ts));
  const std::string dot = ToDot(net, Marking({7, 2}));
  EXPECT_THAT(dot, HasSubstr("label=\"A\\n●×7\", xlabel=\"say \\\"a\\\"\""));
  EXPECT_THAT(dot, HasSubstr("label=\"B\\n●●\""));
  EXPECT_THAT(dot, HasSubstr("\"A\" -> \"t\" [arrowhead=normal, label=\"2\"];"));
  EXPECT_THAT(dot, HasSubstr("\"t\" -> \"B\" [arrowhead=normal];"));
}

TEST(PetriNetDot, GraphvizRendersIt) {
  if (std::system("command -v dot >/dev/null 2>&1") != 0) GTEST_SKIP() << "graphviz not installed";
  const LoadedPetriNet n = LoadLocalizationNet();
  const std::string base = std::string(DSLOC_BINARY_DIR) + "/petri_net_dot_test";
  std::ofstream(base + ".dot") << ToDot(n.net, n.initial);
  const std::string cmd = "dot -Tpng -o " + base + ".png " + base + ".dot 2>" + base + ".err";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream err(base + ".err");
  const std::string messages((std::istreambuf_iterator<char>(err)), {});
  EXPECT_EQ(messages, "");
}

}  // namespace
}  // namespace dsloc
