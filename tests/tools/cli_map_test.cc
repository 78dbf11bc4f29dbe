// CLI tests of `dsloc map build|compare` and `dsloc replay`: bad input, and the paper's Fig. 5
// experiment (four maps of the simulated hall against the ground-truth grid).
// Source: Lee & Chung (2006) Sec. II-C, Fig. 5.
#include <gtest/gtest.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "tests/support/cli_run.h"
#include "tests/tools/cli_map_json.h"

namespace dsloc {
namespace {

using testing_cli::JsonNumber;
using testing_cli::RunCli;
namespace fs = std::filesystem;

std::string Tmp(const std::string& name) { return (fs::path(testing::TempDir()) / name).string(); }

TEST(CliMap, MalformedLogExitsTwoWithLineAndKeepsTheOldMap) {
  const std::string log = Tmp("bad_map.log");
  std::ofstream(log) << "ODOM 0 0 0 0 0 0 1.0 h 1.0\nFLASER 3 1.0 x\n";
  const std::string out = Tmp("kept_map.yaml");
  std::ofstream(out) << "old\n";
  const auto r = RunCli("map build " + log + " -o " + out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("bad_map.log:2"), std::string::npos) << r.err;
  std::ifstream in(out);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "old");
  EXPECT_EQ(RunCli("replay " + log + " --map " + out).exit_code, 2);
  EXPECT_EQ(RunCli("map compare /nonexistent.yaml " + out).exit_code, 2);
}

// A gzipped log in the temporary folder: `head`, then five 5-beam scans 0.1 m apart.
std::string FiveScanLog(const std::string& name, std::string head) {
  const std::string log = Tmp(name);
  for (int i = 0; i < 5; ++i) {
    head += "FLASER 5 2 2 2 2 2 " + std::to_string(0.1 * i) + " 0 0 0 0 0 " + std::to_string(i) +
            " h 0\n";
  }
  gzFile f = gzopen(log.c_str(), "wb");
  gzwrite(f, head.data(), static_cast<unsigned>(head.size()));
  gzclose(f);
  return log;
}

TEST(CliMap, SkipMalformedBuildsAndCounts) {
  const std::string log =
      FiveScanLog("skip_map.log.gz",
                  "ODOM 0 0 0 0 0 0 0.0 h 0.0\nODOM 1 0 0 0 0 0 10.0 h 10.0\nFLASER 3 1.0 x\n");
  const auto r =
      RunCli("map build " + log + " -o " + Tmp("skip_map.yaml") + " --skip-malformed --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(JsonNumber(r.out, "scans"), 5);
  EXPECT_EQ(JsonNumber(r.out, "skipped_lines"), 1);
  EXPECT_TRUE(fs::exists(Tmp("skip_map.pgm")));
}

TEST(CliMap, OdometryFallbackIsReportedAndCanBeTurnedOff) {
  const std::string log = FiveScanLog("fallback_map.log.gz", "");
  auto r = RunCli("map build " + log + " -o " + Tmp("fallback_map.yaml") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Every end point of both maps is on an occupied cell: a tie keeps the registration.
  EXPECT_NE(r.out.find("\"poses\":\"registered\",\"end_point_agreement\":{\"registered\":1.0,"
                       "\"odometry\":1.0}"),
            std::string::npos)
      << r.out;
  r = RunCli("map build " + log + " -o " + Tmp("fallback_map.yaml") +
             " --json --no-odometry-fallback");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("\"poses\":"), std::string::npos) << r.out;
  r = RunCli("map build " + log + " -o " + Tmp("fallback_map.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("end points on occupied cells: registered "), std::string::npos) << r.out;
}

struct Built {
  double f1, phantom, ate, ate_max;
};

Built Build(const std::string& args, const std::string& out) {
  const std::string scenario =
      std::string(DSLOC_SOURCE_DIR) + "/scenarios/mapping/fig5_map_building.yaml";
  const auto r = RunCli("map build " + scenario + " -o " + Tmp(out) + " --json " + args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::cerr << out << ": " << r.out;
  return {JsonNumber(r.out, "truth_f1"), JsonNumber(r.out, "phantom_cells"),
          JsonNumber(r.out, "ate_mean_m"), JsonNumber(r.out, "ate_max_m")};
}

// Fig. 5: (a) odometry only, (b)+(c) registered + original HIMM, (d) registered + modified HIMM,
// and the reference (true poses), each against the ground-truth grid (PhysicsWorld::Rasterize).
// Measured with the field matcher (seed 5, 740 scans): ATE mean/RMSE/max odometry
// 1.084/1.554/3.601 m, registered 0.069/0.081/0.413 m; truth F1 odometry 0.154, registered +
// modified 0.507, registered + original 0.496, reference + modified 0.464, reference + original
// 0.453; cells > 2 cells from any obstacle: reference original 208 vs modified 31, registered
// original 246 vs modified 31; registered vs reference map F1 0.943.
TEST(CliMap, ReplayRejectsAnUnknownLocalizationKey) {
  const std::string params = Tmp("bad_localization.yaml");
  {
    std::ofstream f(params);
    f << "thresholds: {corruption_percent: 80}\nlost_after_update: 40\n";
  }
  const auto r = RunCli("replay no_such.log --map no_such.yaml --localization " + params);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("lost_after_update"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bad_localization.yaml"), std::string::npos) << r.err;
}

// --trajectory: one CSV row per scan (marking, source, poses, errors, measures) after the header;
// a folder as output is refused before anything is read, and nothing is written.
TEST(CliMap, ReplayWritesOneTrajectoryRowPerScan) {
  const std::string fig5 =
      std::string(DSLOC_SOURCE_DIR) + "/scenarios/mapping/fig5_map_building.yaml";
  const std::string map = Tmp("replay_csv_ref.yaml"), csv = Tmp("replay_rows.csv");
  ASSERT_EQ(RunCli("map build " + fig5 + " --poses reference -o " + map).exit_code, 0);
  const auto r = RunCli("replay " + fig5 + " --map " + map + " --quiet --json --trajectory " + csv);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("scan,time_s,marking,source,x,y,theta,best_x", 0), 0u) << header;
  int rows = 0;
  std::string first;
  while (std::getline(in, line)) {
    if (rows++ == 0) first = line;
  }
  EXPECT_EQ(rows, JsonNumber(r.out, "scans"));
  // Scan 0 of an unknown start: in P17, nothing published (empty pose and error fields).
  EXPECT_EQ(first.rfind("0,", 0), 0u) << first;
  EXPECT_NE(first.find(",P2 P3 P6 P7 P10 P13 P17,unknown,,,,"), std::string::npos) << first;
  const auto bad =
      RunCli("replay " + fig5 + " --map " + map + " --quiet --trajectory " + testing::TempDir());
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
}

// The published-error figures of a replay: over the P16 scans against the reference poses (the
// same scans as error_in_p16), null where no scan was in P16.
TEST(CliMap, ReplayReportsThePublishedErrorNullWithoutP16) {
  const std::string still = Tmp("replay_still.yaml");
  std::ofstream(still) << "world: " << DSLOC_SOURCE_DIR
                       << "/sim/worlds/exhibition_hall.yaml\nrobot: " << DSLOC_SOURCE_DIR
                       << "/robots/jinny.yaml\nstart: [6.5, 4.0, 90]\nduration: 0.5\n";
  const std::string map = Tmp("replay_still_map.yaml");
  ASSERT_EQ(RunCli("map build " + still + " --poses reference -o " + map).exit_code, 0);
  auto r = RunCli("replay " + still + " --map " + map + " --quiet --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* key : {"\"first_p16_s\":null",
                          "\"error_in_p16\":{\"mean\":null,\"rmse\":null,\"max\":null,\"count\":0}",
                          "\"published_scans\":0", "\"wrong_published_scans\":0",
                          "\"worst_published_error_m\":null", "\"worst_published_angle_deg\":null",
                          "\"first_correct_publication_s\":null", "\"p16_left_count\":0"}) {
    EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
  }
  r = RunCli("replay " + still + " --map " + map + " --quiet");
  EXPECT_NE(r.out.find("error while P16 (0 scans): none"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("published (P16) 0 scans, 0 wrong, first correct never"), std::string::npos)
      << r.out;
  // The Fig. 5 run: the published scans are the P16 scans, their worst error error_in_p16's max.
  const std::string fig5 =
      std::string(DSLOC_SOURCE_DIR) + "/scenarios/mapping/fig5_map_building.yaml";
  const std::string ref = Tmp("replay_fig5_ref.yaml");
  ASSERT_EQ(RunCli("map build " + fig5 + " --poses reference -o " + ref).exit_code, 0);
  r = RunCli("replay " + fig5 + " --map " + ref + " --quiet --json --localization " +
             DSLOC_SOURCE_DIR + "/scenarios/replay/carmen_logs.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string in16 = r.out.substr(r.out.find("\"error_in_p16\""));
  EXPECT_GT(JsonNumber(r.out, "published_scans"), 0);
  EXPECT_EQ(JsonNumber(r.out, "published_scans"), JsonNumber(in16, "count"));
  EXPECT_EQ(JsonNumber(r.out, "worst_published_error_m"), JsonNumber(in16, "max"));
  EXPECT_LE(JsonNumber(r.out, "wrong_published_scans"), JsonNumber(r.out, "published_scans"));
}

// One test (CTest runs every case in its own process: the builds would repeat per case).
TEST(CliMap, Fig5FourMaps) {
  const Built odo = Build("--no-registration --himm modified", "fig5_odometry.yaml");
  const Built orig = Build("--himm original", "fig5_original.yaml");
  const Built mod = Build("--himm modified", "fig5_modified.yaml");
  const Built ref_orig = Build("--poses reference --himm original", "fig5_ref_original.yaml");
  const Built ref_mod = Build("--poses reference --himm modified", "fig5_ref_modified.yaml");
  // Modified HIMM leaves fewer cells where people walked: with exact poses every occupied cell
  // away from obstacles is a walker's trace.
  EXPECT_LT(ref_mod.phantom, 0.5 * ref_orig.phantom);
  EXPECT_LT(mod.phantom, 0.5 * orig.phantom);
  EXPECT_GT(ref_mod.f1, ref_orig.f1);
  // The paper's claim: registration beats odometry only, on the truth grid and in pose.
  // (Measured figures: core/MAPPING.md.)
  EXPECT_GT(mod.f1, 2.0 * odo.f1);
  EXPECT_LT(mod.ate, 0.2);
  EXPECT_LT(mod.ate_max, 0.7);
  EXPECT_GT(mod.f1, ref_mod.f1 - 0.05);  // as good as the true-pose map
  const auto cmp = RunCli("map compare " + Tmp("fig5_modified.yaml") + " " +
                          Tmp("fig5_ref_modified.yaml") + " --json");
  ASSERT_EQ(cmp.exit_code, 0) << cmp.err;
  std::cerr << "compare: " << cmp.out;
  // Against the true-pose map. The value swings with the walkers' paths from seed to seed
  // (core/MAPPING.md, "Fig. 5 over seeds"); a broken registration falls far below.
  EXPECT_GT(JsonNumber(cmp.out, "f1"), 0.7);
  EXPECT_TRUE(fs::exists(Tmp("fig5_modified_diff.png")));
  const auto self = RunCli("map compare " + Tmp("fig5_ref_modified.yaml") + " " +
                           Tmp("fig5_ref_modified.yaml") + " --json");
  EXPECT_EQ(JsonNumber(self.out, "f1"), 1.0);
}

}  // namespace
}  // namespace dsloc
