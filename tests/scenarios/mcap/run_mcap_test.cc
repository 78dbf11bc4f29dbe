// MCAP export of runs: the channels and their counts, log times = simulated time, the run left
// unchanged (trace hash), byte-identical files for the same run, the samples cap, and no file
// after a run that fails; read back through the project's strict MCAP reader.
// Source: scenarios/mcap/run_mcap.h; MCAP specification (mcap.dev/spec).
#include "scenarios/mcap/run_mcap.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>

#include "core/io/input_error.h"
#include "core/io/mcap/reader.h"
#include "scenarios/checked_run.h"
#include "scenarios/map_source.h"
#include "tests/support/input_files.h"

namespace dsloc {
namespace {

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::map<std::string, std::vector<const mcap::Message*>> ByTopic(const mcap::McapContents& m) {
  std::map<std::string, std::vector<const mcap::Message*>> out;
  for (const mcap::Message& msg : m.messages)
    out[m.channels.at(msg.channel_id).topic].push_back(&msg);
  return out;
}

std::string SchemaOf(const mcap::McapContents& m, const std::string& topic) {
  for (const auto& [id, c] : m.channels) {
    if (c.topic == topic) return m.schemas.at(c.schema_id).name;
  }
  return "none";
}

// The Fig. 8 crowd round a standing robot, 3 s: pedestrians, a localizer converging.
RunScenario ShortCrowdRun() {
  RunScenario s = LoadRunScenario(DSLOC_SOURCE_DIR "/scenarios/paper/fig8_crowd.yaml");
  s.sim.duration = 3.0;
  return s;
}

TEST(RunMcap, RecordsEveryUpdateOnFoxgloveChannelsWithoutChangingTheRun) {
  const RunScenario s = ShortCrowdRun();
  const std::string path = ::testing::TempDir() + "run_mcap_crowd.mcap";
  const RunResult plain = RunAndCheck(s);
  const RunResult recorded = WriteRunMcap(path, s);
  EXPECT_EQ(recorded.trace_hash, plain.trace_hash);
  const mcap::McapContents m = mcap::ReadMcapFile(path);
  const auto topics = ByTopic(m);
  const std::size_t n = recorded.records.size();
  ASSERT_GT(n, 10u);
  EXPECT_EQ(topics.at("/map").size(), 1u);
  EXPECT_EQ(m.messages.front().channel_id, topics.at("/map").front()->channel_id);
  EXPECT_EQ(m.messages.front().log_time, 0u);
  for (const char* t :
       {"/localizer/status", "/samples", "/scan", "/pose/true", "/pose/odometry", "/pedestrians"}) {
    EXPECT_EQ(topics.at(t).size(), n) << t;
  }
  EXPECT_EQ(topics.at("/tf").size(), 3 * n);
  EXPECT_GE(topics.at("/petri/firings").size(), 1u);
  EXPECT_EQ(SchemaOf(m, "/map"), "foxglove.Grid");
  EXPECT_EQ(SchemaOf(m, "/scan"), "foxglove.LaserScan");
  EXPECT_EQ(SchemaOf(m, "/samples"), "foxglove.PosesInFrame");
  EXPECT_EQ(SchemaOf(m, "/tf"), "foxglove.FrameTransform");
  EXPECT_EQ(SchemaOf(m, "/pedestrians"), "foxglove.SceneUpdate");
  EXPECT_EQ(SchemaOf(m, "/petri/firings"), "foxglove.Log");
  EXPECT_EQ(SchemaOf(m, "/localizer/status"), "dsloc.LocalizerStatus");
  std::size_t published = 0;
  for (const LoopRecord& r : recorded.records) published += r.step.position ? 1 : 0;
  EXPECT_EQ(topics.count("/pose/published") ? topics.at("/pose/published").size() : 0u, published);
  // Log time = simulated time of the update; the status carries the update's marking.
  const auto& status = topics.at("/localizer/status");
  for (std::size_t i = 0; i < n; ++i) {
    const LoopRecord& r = recorded.records[i];
    EXPECT_EQ(status[i]->log_time, static_cast<std::uint64_t>(r.tick) * 10'000'000u);
    const Json j = Json::parse(status[i]->data);
    EXPECT_EQ(j["marking"].get<std::vector<std::string>>(), r.step.marking);
    EXPECT_EQ(j["timestamp"]["sec"].get<std::uint64_t>() * 1'000'000'000u +
                  j["timestamp"]["nsec"].get<std::uint64_t>(),
              status[i]->log_time);
  }
  const Json scene = Json::parse(topics.at("/pedestrians").back()->data);
  EXPECT_EQ(scene["entities"][0]["cylinders"].size(),
            static_cast<std::size_t>(recorded.records.back().pedestrians));
}

TEST(RunMcap, TheSameRunGivesTheSameBytes) {
  const RunScenario s = ShortCrowdRun();
  const std::string dir = ::testing::TempDir();
  WriteRunMcap(dir + "run_mcap_a.mcap", s);
  WriteRunMcap(dir + "run_mcap_b.mcap", s);
  const std::string a = Slurp(dir + "run_mcap_a.mcap");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, Slurp(dir + "run_mcap_b.mcap"));
  RunOptions other;
  other.seed = 5;
  WriteRunMcap(dir + "run_mcap_c.mcap", s, other);
  EXPECT_NE(a, Slurp(dir + "run_mcap_c.mcap"));
}

TEST(RunMcap, CapsTheSamplesPerMessageAndWritesUncompressedOnRequest) {
  const RunScenario s = ShortCrowdRun();
  const std::string path = ::testing::TempDir() + "run_mcap_capped.mcap";
  McapExportOptions o;
  o.max_samples = 7;
  o.compression = mcap::Compression::kNone;
  WriteRunMcap(path, s, {}, o);
  const mcap::McapContents m = mcap::ReadMcapFile(path);
  for (const std::string& c : m.chunk_compressions) EXPECT_EQ(c, "");
  const auto topics = ByTopic(m);
  for (const mcap::Message* msg : topics.at("/samples")) {
    const std::size_t k = Json::parse(msg->data)["poses"].size();
    EXPECT_GE(k, 1u);
    EXPECT_LE(k, 7u);
  }
  o.max_samples = kMcapMaxSamplesCap + 1;
  EXPECT_THROW(WriteRunMcap(path + ".x", s, {}, o), std::invalid_argument);
}

TEST(RunMcap, AFailedRunLeavesNoFile) {
  RunScenario s = ShortCrowdRun();
  s.scripted_motion = false;
  s.behaviour.goals = {{-100.0, -100.0}};  // outside the map: the run throws when it starts
  const std::string path = ::testing::TempDir() + "run_mcap_failed.mcap";
  std::filesystem::remove(path);
  EXPECT_THROW(WriteRunMcap(path, s), InputError);
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_THROW(WriteRunMcap(::testing::TempDir() + "no/such/dir/x.mcap", ShortCrowdRun()),
               InputError);
}

TEST(SimMcap, RecordsScansPosesAndPedestriansOfASimulation) {
  SimScenario s = LoadSimScenario(DSLOC_SOURCE_DIR "/scenarios/examples/hall_walk.yaml");
  s.duration = 2.0;
  const std::string path = ::testing::TempDir() + "sim_mcap.mcap";
  const SimRunSummary plain = RunSim(s);
  const SimRunSummary recorded = WriteSimMcap(path, s);
  EXPECT_EQ(recorded.trace_hash, plain.trace_hash);
  const mcap::McapContents m = mcap::ReadMcapFile(path);
  const auto topics = ByTopic(m);
  const std::set<std::string> want = {"/map",           "/scan",        "/pose/true",
                                      "/pose/odometry", "/pedestrians", "/tf"};
  std::set<std::string> got;
  for (const auto& [t, msgs] : topics) got.insert(t);
  EXPECT_EQ(got, want);
  EXPECT_EQ(topics.at("/scan").size(), static_cast<std::size_t>(recorded.scans));
}

TEST(ReplayMcap, RecordsTheLocalizerOnALog) {
  const std::string scenario = testing_files::WriteTemp(
      "replay_mcap_source.yaml", std::string("world: ") + DSLOC_SOURCE_DIR +
                                     "/sim/worlds/office.yaml\nrobot: " + DSLOC_SOURCE_DIR +
                                     "/robots/psr2.yaml\nstart: [3.0, 2.5, 0]\nduration: 2\n");
  const MapSource src = LoadMapSource(scenario, false);
  ASSERT_TRUE(src.truth);
  const std::string path = ::testing::TempDir() + "replay_mcap.mcap";
  const ReplayResult r = WriteReplayMcap(path, src, *src.truth);
  const mcap::McapContents m = mcap::ReadMcapFile(path);
  const auto topics = ByTopic(m);
  EXPECT_EQ(topics.at("/localizer/status").size(), r.scans);
  EXPECT_EQ(topics.at("/pose/reference").size(), r.scans);
  EXPECT_EQ(topics.count("/pedestrians"), 0u);
  EXPECT_EQ(Json::parse(topics.at("/pose/odometry").front()->data)["frame_id"], "odom");
}

}  // namespace
}  // namespace dsloc
