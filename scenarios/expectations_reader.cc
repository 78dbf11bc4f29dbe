// Scenario expectations: reading the `expect:` block, validated with file:line:col.
// Source: dsloc scenario schema (scenarios/README.md).
#include "core/petri/localization_net.h"
#include "scenarios/expectations.h"
#include "sim/trace_format.h"

namespace dsloc {
namespace {

void ReadWindow(YamlMap& m, double& from, double& until, double duration) {
  if (!m.Has("window")) return;
  const auto w = m.Numbers("window", 2, Range::NonNegative());
  if (!(w[1] > w[0])) m.Fail("window", "[from, until] with until > from");
  if (w[1] > duration + 1e-9) {
    m.Fail("window", "a window inside the run: until at most the duration (" +
                         FormatFixed(duration, 2) + " s)");
  }
  from = w[0];
  until = w[1];
}

// `published_error: off`, or a mapping of bounds over the defaults; absent: the defaults.
std::optional<PublishedErrorBounds> ReadPublishedError(YamlMap& m) {
  const std::string key = "published_error";
  PublishedErrorBounds b;
  if (!m.Has(key)) return b;
  std::optional<std::string> scalar;
  try {
    scalar = m.String(key);
  } catch (const InputError&) {
    // Not a scalar: a mapping of bounds (Map names the key when it is anything else).
  }
  if (scalar) {
    if (*scalar == "off") return std::nullopt;
    m.Fail(key, "off or a mapping {max_below, max_angle_below_deg, grace_after_kidnap}");
  }
  YamlMap p = m.Map(key);
  b.max_below = p.NumberOr("max_below", b.max_below, Range::Positive());
  b.max_angle_below_deg =
      p.NumberOr("max_angle_below_deg", b.max_angle_below_deg, Range{0.0, 180.0, true});
  b.grace_after_kidnap =
      p.NumberOr("grace_after_kidnap", b.grace_after_kidnap, Range::Between(0.0, 1e6));
  p.Finish();
  return b;
}

// Every place named under `places` is one of the net's.
void CheckPlaces(YamlMap& entry, const std::vector<std::string>& places,
                 const std::vector<std::string>& valid_places) {
  for (const std::string& p : places) {
    if (std::find(valid_places.begin(), valid_places.end(), p) == valid_places.end()) {
      entry.Fail("places", "places of the localization net (P1..P17); '" + p + "' is not one");
    }
  }
}

}  // namespace

Expectations ReadExpectations(YamlMap m, const std::vector<std::string>& valid_places,
                              const std::vector<std::vector<std::string>>& categories,
                              double duration) {
  Expectations e;
  for (YamlMap entry : m.MapList("markings")) {
    MarkingExpectation x;
    x.where = entry.Where("places");
    x.places = entry.Strings("places", 1);
    CheckPlaces(entry, x.places, valid_places);
    for (const auto& cat : categories) {
      int n = 0;
      std::string both;
      for (const std::string& p : x.places) {
        if (std::find(cat.begin(), cat.end(), p) != cat.end()) {
          ++n;
          both += (both.empty() ? "" : " and ") + p;
        }
      }
      if (n > 1) entry.Fail("places", "a possible marking (one token per category), not " + both);
    }
    ReadWindow(entry, x.from, x.until, duration);
    x.stay = entry.BoolOr("stay", false);
    entry.Finish();
    e.markings.push_back(x);
  }
  for (YamlMap entry : m.MapList("throughout")) {
    MarkingExpectation x;
    x.where = entry.Where("places");
    x.places = entry.Strings("places", 1);
    CheckPlaces(entry, x.places, valid_places);
    if (!entry.Has("window")) entry.Numbers("window", 2);  // required: the error names the key
    ReadWindow(entry, x.from, x.until, duration);
    entry.Finish();
    e.throughout.push_back(x);
  }
  if (m.Has("never")) {
    e.never = m.Strings("never", 1);
    for (const std::string& p : e.never) {
      if (std::find(valid_places.begin(), valid_places.end(), p) == valid_places.end()) {
        m.Fail("never", "places of the localization net (P1..P17); '" + p + "' is not one");
      }
    }
  }
  if (m.Has("pose_error")) {
    YamlMap p = m.Map("pose_error");
    if (p.Has("final_below")) e.final_error_below = p.Number("final_below", Range::Positive());
    if (p.Has("final_angle_below_deg")) {
      e.final_angle_below_deg = p.Number("final_angle_below_deg", Range::Positive());
    }
    if (p.Has("max_below")) e.max_error_below = p.Number("max_below", Range::Positive());
    ReadWindow(p, e.error_from, e.error_until, duration);
    p.Finish();
  }
  if (m.Has("converge_before")) {
    e.converge_before = m.Number("converge_before", Range::Positive());
    if (*e.converge_before > duration + 1e-9) {
      m.Fail("converge_before",
             "a time within the run (duration " + FormatFixed(duration, 2) + " s)");
    }
  }
  if (m.Has("goals_reached_at_least")) {
    e.goals_reached_at_least = static_cast<int>(m.Integer("goals_reached_at_least", 1, 1000000));
  }
  for (YamlMap entry : m.MapList("measures")) {
    MeasureExpectation x;
    if (!entry.Has("measure")) entry.String("measure");  // required: the error names the key
    x.measure =
        entry.Choice("measure", {"corruption_percent", "reliability_percent", "variance_m2"},
                     "corruption_percent");
    if (entry.Has("max_above")) x.max_above = entry.Number("max_above");
    if (entry.Has("max_below")) x.max_below = entry.Number("max_below");
    if (entry.Has("min_above")) x.min_above = entry.Number("min_above");
    if (entry.Has("min_below")) x.min_below = entry.Number("min_below");
    if (!x.max_above && !x.max_below && !x.min_above && !x.min_below) {
      entry.Fail("max_above", "one of max_above, max_below, min_above, min_below");
    }
    ReadWindow(entry, x.from, x.until, duration);
    entry.Finish();
    e.measures.push_back(x);
  }
  e.beats_always_update = m.BoolOr("beats_always_update", false);
  e.published_error = ReadPublishedError(m);
  if (m.Has("not_worse_than_always_update")) {
    if (e.beats_always_update) {
      m.Fail("not_worse_than_always_update", "either it or beats_always_update, not both");
    }
    YamlMap n = m.Map("not_worse_than_always_update");
    e.not_worse_tie_m = n.NumberOr("tie_within", 0.0, Range::NonNegative());
    n.Finish();
  }
  m.Finish();
  return e;
}

}  // namespace dsloc
