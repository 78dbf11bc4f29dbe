// The table of localization keys.
// Source: Lee & Chung (2006) Sec. III (thresholds, samples, eq. (3)); dsloc choices beyond it.
#include "core/localizer/localizer_keys.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/localizer/internal/check_keys.h"

namespace dsloc {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kMax = std::numeric_limits<double>::max();

constexpr KeyRange Between(double lo, double hi) { return {lo, hi, false}; }
constexpr KeyRange Positive() { return {0.0, kMax, true}; }
constexpr KeyRange NonNegative() { return {0.0, kMax, false}; }

const std::vector<std::string_view> kRayCasters = {"exact", "marching", "strip_table",
                                                   "range_image"};

double CasterIndex(const LocalizerParams& p) {
  const auto it = std::find(kRayCasters.begin(), kRayCasters.end(), p.ray_caster);
  return it == kRayCasters.end() ? -1.0 : static_cast<double>(it - kRayCasters.begin());
}

std::vector<LocalizerKey> MakeKeys() {
  using P = LocalizerParams;
  using K = KeyType;
  std::vector<LocalizerKey> keys = {
      {"samples.global",
       K::kInteger,
       Between(10, 100000),
       {},
       "",
       "samples while positioning globally (t6 Glo, P6); the paper uses 1000",
       [](const P& p) -> double { return p.counts.global_samples; },
       [](P& p, double v) { p.counts.global_samples = static_cast<int>(v); }},
      {"samples.local",
       K::kInteger,
       Between(10, 100000),
       {},
       "",
       "samples while tracking locally (t5 Loc, P5)",
       [](const P& p) -> double { return p.counts.local_samples; },
       [](P& p, double v) { p.counts.local_samples = static_cast<int>(v); }},
      {"thresholds.variance_m2",
       K::kNumber,
       Positive(),
       {},
       "m^2",
       "v(s) above it: global (t6 Glo), else local (t5 Loc), eq. (7); also picks the sample count",
       [](const P& p) { return p.thresholds.variance_m2; },
       [](P& p, double v) { p.thresholds.variance_m2 = v; }},
      {"thresholds.reliability_percent",
       K::kNumber,
       Between(0, 100),
       {},
       "%",
       "reliability at or above it: reliable (t7 Rel), else t8 Nrel (Sec. III-D)",
       [](const P& p) { return p.thresholds.reliability_percent; },
       [](P& p, double v) { p.thresholds.reliability_percent = v; }},
      {"thresholds.corruption_percent",
       K::kNumber,
       Between(0, 100),
       {},
       "%",
       "corruption ratio above it: dynamic (t4 DE, skip the update), else t3 SE (Sec. III-E)",
       [](const P& p) { return p.thresholds.corruption_percent; },
       [](P& p, double v) { p.thresholds.corruption_percent = v; }},
      {"thresholds.range_error_fraction",
       K::kNumber,
       {0.0, 1.0, true},
       {},
       "",
       "the paper's \"10 % range error\" of a beam, for reliability and corruption",
       [](const P& p) { return p.thresholds.range_error_fraction; },
       [](P& p, double v) { p.thresholds.range_error_fraction = v; }},
      {"update_beams",
       K::kInteger,
       Between(0, 10000),
       {},
       "",
       "beams the filter update scores, evenly spread (the measures use all); 0 = all",
       [](const P& p) -> double { return p.update_beams; },
       [](P& p, double v) { p.update_beams = static_cast<int>(v); }},
      {"ray_caster",
       K::kChoice,
       {},
       kRayCasters,
       "",
       "reference ranges: exact, marching, or tables (strip_table, range_image)",
       CasterIndex,
       [](P& p, double v) { p.ray_caster = std::string(kRayCasters[static_cast<int>(v)]); }},
      {"status_switching",
       K::kBool,
       {},
       {},
       "",
       "false: always update with RISF and publish the best sample (the paper's comparison)",
       [](const P& p) { return p.status_switching ? 1.0 : 0.0; },
       [](P& p, double v) { p.status_switching = v != 0.0; }},
      {"lost_after_updates",
       K::kInteger,
       Between(0, 100000),
       {},
       "",
       "local and unreliable or inconsistent this many updates in a row: lost; 0 = off",
       [](const P& p) -> double { return p.lost.lost_after_updates; },
       [](P& p, double v) { p.lost.lost_after_updates = static_cast<int>(v); }},
      {"lost_after_skipped_scans",
       K::kInteger,
       Between(0, 100000),
       {},
       "",
       "P5, P8 and P11 this many scans in a row: lost too; 0 = off",
       [](const P& p) -> double { return p.lost.lost_after_skipped_scans; },
       [](P& p, double v) { p.lost.lost_after_skipped_scans = static_cast<int>(v); }},
      {"roughening_xy",
       K::kNumber,
       NonNegative(),
       {},
       "m",
       "sd of the position jitter after resampling; 0 = off",
       [](const P& p) { return p.roughening_xy; },
       [](P& p, double v) { p.roughening_xy = v; }},
      {"roughening_deg",
       K::kNumber,
       NonNegative(),
       {},
       "deg",
       "sd of the heading jitter after resampling; 0 = off",
       [](const P& p) { return p.roughening_theta / kDeg; },
       [](P& p, double v) { p.roughening_theta = v * kDeg; }},
      {"unreliable_roughening",
       K::kNumber,
       Between(0, 100),
       {},
       "",
       "factor on both jitters while the estimate is unreliable (P8)",
       [](const P& p) { return p.unreliable_roughening; },
       [](P& p, double v) { p.unreliable_roughening = v; }},
      {"spread_candidates",
       K::kInteger,
       Between(1, 1000),
       {},
       "",
       "global start, respread and random samples drawn from k x n uniform poses weighed by "
       "the scan; 1 = uniform",
       [](const P& p) -> double { return p.spread_candidates; },
       [](P& p, double v) { p.spread_candidates = static_cast<int>(v); }},
      {"augmented_alpha_slow",
       K::kNumber,
       Between(0, 1),
       {},
       "",
       "Augmented MCL long-term score average rate; 0 = off (e.g. 0.01)",
       [](const P& p) { return p.augmented_alpha_slow; },
       [](P& p, double v) { p.augmented_alpha_slow = v; }},
      {"augmented_alpha_fast",
       K::kNumber,
       Between(0, 1),
       {},
       "",
       "Augmented MCL short-term score average rate; 0 = off (e.g. 0.2)",
       [](const P& p) { return p.augmented_alpha_fast; },
       [](P& p, double v) { p.augmented_alpha_fast = v; }},
      {"update_min_translation",
       K::kNumber,
       NonNegative(),
       {},
       "m",
       "the filter update runs once the robot moved this far (the measures run every scan)",
       [](const P& p) { return p.update_min_translation; },
       [](P& p, double v) { p.update_min_translation = v; }},
      {"update_min_rotation_deg",
       K::kNumber,
       NonNegative(),
       {},
       "deg",
       "the filter update also runs once the robot turned this far",
       [](const P& p) { return p.update_min_rotation / kDeg; },
       [](P& p, double v) { p.update_min_rotation = v * kDeg; }},
      {"update_every_scans",
       K::kInteger,
       Between(1, 100000),
       {},
       "",
       "the filter update also runs after this many scans",
       [](const P& p) -> double { return p.update_every_scans; },
       [](P& p, double v) { p.update_every_scans = static_cast<int>(v); }},
      {"resample_ess_fraction",
       K::kNumber,
       Between(0, 1),
       {},
       "",
       "resample when the effective sample size falls below this fraction of N",
       [](const P& p) { return p.resample_ess_fraction; },
       [](P& p, double v) { p.resample_ess_fraction = v; }},
      {"risf_floor",
       K::kNumber,
       Positive(),
       {},
       "m",
       "the \"small value\" of eq. (3): RISF beam differences below it count as it",
       [](const P& p) { return p.similarity.risf.floor; },
       [](P& p, double v) { p.similarity.risf.floor = v; }},
      {"initial_sd_xy",
       K::kNumber,
       Positive(),
       {},
       "m",
       "position sd of the samples around a known initial pose (P14)",
       [](const P& p) { return p.initial_sd_xy; },
       [](P& p, double v) { p.initial_sd_xy = v; }},
      {"initial_sd_deg",
       K::kNumber,
       Positive(),
       {},
       "deg",
       "heading sd of the samples around a known initial pose (P14)",
       [](const P& p) { return p.initial_sd_theta / kDeg; },
       [](P& p, double v) { p.initial_sd_theta = v * kDeg; }},
  };
  // The lost detector's, the ambiguity check's and the re-registration's keys, before risf_floor.
  const auto at = std::find_if(keys.begin(), keys.end(),
                               [](const LocalizerKey& k) { return k.name == "risf_floor"; });
  const std::vector<LocalizerKey> checks = internal::CheckKeys();
  keys.insert(at, checks.begin(), checks.end());
  return keys;
}

}  // namespace

const std::vector<LocalizerKey>& LocalizerKeys() {
  static const std::vector<LocalizerKey> keys = MakeKeys();
  return keys;
}

const LocalizerKey* FindLocalizerKey(std::string_view name) {
  for (const LocalizerKey& k : LocalizerKeys()) {
    if (k.name == name) return &k;
  }
  return nullptr;
}

double KeyDefault(const LocalizerKey& k) { return k.get(LocalizerParams{}); }

std::string CheckSpreadBound(const LocalizerParams& p) {
  if (static_cast<long>(p.spread_candidates) * p.counts.global_samples <= kMaxSpreadPoses) {
    return "";
  }
  return "at most " + std::to_string(kMaxSpreadPoses) +
         " poses per spread with samples.global = " + std::to_string(p.counts.global_samples);
}

}  // namespace dsloc
