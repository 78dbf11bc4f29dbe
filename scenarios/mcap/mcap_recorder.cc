// Records one run as an MCAP file of Foxglove JSON channels.
// Source: MCAP specification (mcap.dev/spec); Foxglove schemas (docs.foxglove.dev).
#include "scenarios/mcap/mcap_recorder.h"

#include <cmath>
#include <stdexcept>

#include "scenarios/mcap/foxglove_messages.h"
#include "scenarios/mcap/foxglove_schemas.h"

namespace dsloc {
namespace {

mcap::WriterOptions WriterOptionsOf(const McapExportOptions& o) {
  if (o.max_samples < 1 || o.max_samples > kMcapMaxSamplesCap) {
    throw std::invalid_argument("MCAP max_samples: expected 1 to " +
                                std::to_string(kMcapMaxSamplesCap) + ", got " +
                                std::to_string(o.max_samples));
  }
  mcap::WriterOptions w;
  w.compression = o.compression;
  return w;
}

std::string Join(const std::vector<std::string>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + v[i];
  return s + "]";
}

}  // namespace

std::uint64_t TickNs(std::int64_t tick, int physics_hz) {
  return static_cast<std::uint64_t>(tick) * 1'000'000'000u / static_cast<std::uint64_t>(physics_hz);
}

std::uint64_t SecondsNs(double seconds) {
  return seconds > 0.0 ? static_cast<std::uint64_t>(std::llround(seconds * 1e9)) : 0u;
}

McapRecorder::McapRecorder(const std::string& path, const McapExportOptions& options)
    : options_(options), writer_(path, WriterOptionsOf(options)) {}

void McapRecorder::Put(const std::string& topic, const std::string& schema, std::uint64_t ns,
                       const Json& j) {
  auto ch = channels_.find(topic);
  if (ch == channels_.end()) {
    auto s = schemas_.find(schema);
    if (s == schemas_.end()) {
      s = schemas_
              .emplace(schema,
                       writer_.AddSchema(schema, "jsonschema", foxglove::JsonSchema(schema)))
              .first;
    }
    ch = channels_.emplace(topic, writer_.AddChannel(s->second, topic, "json")).first;
  }
  writer_.Write(ch->second, ns, JsonText(j));
  ++counts_[topic];
}

void McapRecorder::Map(const OccupancyGrid& grid) {
  Put("/map", "foxglove.Grid", 0, foxglove::GridMessage(0, "map", grid));
}

void McapRecorder::Scan(std::uint64_t ns, const LaserScan& scan) {
  Put("/scan", "foxglove.LaserScan", ns, foxglove::LaserScanMessage(ns, "laser", scan));
}

void McapRecorder::Pose(std::uint64_t ns, const std::string& topic, const Pose2& pose,
                        const std::string& frame) {
  Put(topic, "foxglove.PoseInFrame", ns, foxglove::PoseInFrame(ns, frame, pose));
}

void McapRecorder::Transforms(std::uint64_t ns, const Pose2& odometry, const Pose2& laser_in_base) {
  const std::string schema = "foxglove.FrameTransform";
  Put("/tf", schema, ns, foxglove::FrameTransform(ns, "map", "odom", map_to_odom_));
  Put("/tf", schema, ns, foxglove::FrameTransform(ns, "odom", "base_link", odometry));
  Put("/tf", schema, ns, foxglove::FrameTransform(ns, "base_link", "laser", laser_in_base));
}

void McapRecorder::Pedestrians(std::uint64_t ns, const std::vector<PedestrianState>& people) {
  Put("/pedestrians", "foxglove.SceneUpdate", ns, foxglove::PedestrianScene(ns, "map", people));
}

void McapRecorder::Localizer(std::uint64_t ns, const LocalizerStep& step,
                             const DiscreteStatusLocalizer& loc, const Pose2& odometry) {
  Json status;
  status["timestamp"] = foxglove::Time(ns);
  status["marking"] = step.marking;
  status["variance_m2"] = JsonFixed(step.status.variance_m2, 4);
  status["reliability_percent"] = JsonFixed(step.status.reliability_percent, 2);
  status["corruption_percent"] = JsonFixed(step.status.corruption_percent, 2);
  status["polygonal"] = step.status.polygonal;
  status["update"] = ToString(step.update);
  status["behaviour"] = ToString(step.behaviour);
  status["source"] = ToString(step.source);
  status["samples"] = step.samples;
  status["respread"] = step.respread;
  Put("/localizer/status", "dsloc.LocalizerStatus", ns, status);

  const SampleSet& samples = loc.samples();
  const std::size_t cap = static_cast<std::size_t>(options_.max_samples);
  const std::size_t stride = samples.empty() ? 1 : (samples.size() + cap - 1) / cap;
  std::vector<Pose2> poses;
  for (std::size_t i = 0; i < samples.size(); i += stride) poses.push_back(samples[i].pose);
  Put("/samples", "foxglove.PosesInFrame", ns, foxglove::PosesInFrame(ns, "map", poses));

  const NetState& net = loc.net();
  const auto& log = net.log();
  if (log.size() < firings_seen_) firings_seen_ = 0;  // the log was cleared
  for (std::size_t i = firings_seen_; i < log.size(); ++i) {
    const FiringRecord& f = log[i];
    const Transition& t = net.net().transitions()[static_cast<std::size_t>(f.transition)];
    const std::string text =
        t.id + (t.paper.empty() ? "" : " (" + t.paper + ")") + " fired on " +
        (f.cause == "quiescence" || f.cause == "direct" ? f.cause : "event " + f.cause) + ": " +
        t.label + "; marking " + Join(f.after.MarkedPlaces(net.net()));
    Put("/petri/firings", "foxglove.Log", ns, foxglove::LogMessage(ns, "petri_net", text));
  }
  firings_seen_ = log.size();

  if (step.position) {
    map_to_odom_ = *step.position * odometry.Inverse();
    Pose(ns, "/pose/published", *step.position);
  }
}

std::map<std::string, std::uint64_t> McapRecorder::Close() {
  writer_.Close();
  return counts_;
}

}  // namespace dsloc
