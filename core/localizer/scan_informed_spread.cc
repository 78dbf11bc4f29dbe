// The scan-informed spread (sampling importance resampling from a larger uniform pool).
// Source: Lenser & Veloso (2000) sensor resetting; Thrun et al. (2001) Mixture MCL.
#include "core/localizer/scan_informed_spread.h"

#include <algorithm>
#include <vector>

#include "core/common/weights.h"
#include "core/filter/resampling.h"
#include "core/filter/sample_init.h"

namespace dsloc {

SampleSet ScanInformedSpread(const SpreadSource& source, int n, const Observation& obs, Rng& rng) {
  const int k = std::max(1, source.candidates);
  if (k == 1 || n < 1) return InitUniformFree(source.map, std::max(1, n), rng);
  SampleSet pool = InitUniformFree(source.map, k * n, rng);
  std::vector<Pose2> sensor;
  sensor.reserve(pool.size());
  for (const Sample& q : pool) sensor.push_back(q.pose * source.laser_in_base);
  const NormalizedWeights w = Normalize(source.scorer.Score(obs, sensor));
  for (std::size_t i = 0; i < pool.size(); ++i) pool[i].weight = w.weights[i];
  SampleSet out = LowVarianceResample(pool, n, rng);
  for (Sample& q : out) q.weight = 1.0 / static_cast<double>(out.size());
  return out;
}

}  // namespace dsloc
