// Feature map files: a save/load round trip, and bad entries refused naming the file and key path.
// Source: core/io/feature_map_io.h.
#include "core/io/feature_map_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/io/input_error.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string p = (std::filesystem::path(::testing::TempDir()) / name).string();
  std::ofstream(p) << text;
  return p;
}

TEST(FeatureMapIo, SaveThenLoadRoundTrips) {
  FeatureMap m;
  m.lines.push_back({1.25, -0.5, -2.0, 3.0});
  m.lines.push_back({0.1 + 0.2, 3.0, 0.0, 1e-3});
  const std::string p = (std::filesystem::path(::testing::TempDir()) / "fm.yaml").string();
  SaveFeatureMap(m, p);
  const FeatureMap r = LoadFeatureMap(p);
  ASSERT_EQ(r.lines.size(), 2u);
  EXPECT_EQ(r.lines[1].rho, 0.1 + 0.2);
  EXPECT_EQ(r.lines[0].theta, -0.5);
  EXPECT_EQ(r.lines[0].t1, 3.0);
  SaveFeatureMap(FeatureMap{}, p);
  EXPECT_TRUE(LoadFeatureMap(p).lines.empty());
}

TEST(FeatureMapIo, RejectsBadEntriesWithKeyPath) {
  const auto expect_error = [](const std::string& text, const std::string& what) {
    const std::string p = WriteFile("bad_fm.yaml", text);
    try {
      LoadFeatureMap(p);
      ADD_FAILURE() << "no InputError for " << what;
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("bad_fm.yaml"));
      EXPECT_THAT(e.what(), HasSubstr(what));
    }
  };
  expect_error("lines:\n  - {rho: -1, theta: 0, extent: [0, 1]}\n", "lines[0].rho");
  expect_error("lines:\n  - {rho: 1, theta: 0, extent: [2, 1]}\n", "lines[0].extent");
  expect_error(
      "lines:\n  - {rho: 1, theta: 0, extent: [0, 1]}\n  - {rho: 1, theta: 9, extent: "
      "[0, 1]}\n",
      "lines[1].theta");
  expect_error("lines:\n  - {rho: 1, theta: 0, extent: [0, 1], colour: red}\n", "colour");
  expect_error("walls: []\n", "lines");
  expect_error("lines: 3\n", "lines");
}

}  // namespace
}  // namespace dsloc
