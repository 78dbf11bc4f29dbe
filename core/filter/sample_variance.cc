// The spatial variance of the sample set, v(s).
// Source: Lee & Chung (2006) eq. (7).
#include "core/filter/sample_variance.h"

namespace dsloc {

double SampleVariance(const SampleSet& samples) {
  if (samples.empty()) return 0.0;
  const double n = static_cast<double>(samples.size());
  double mx = 0.0, my = 0.0;
  for (const Sample& s : samples) {
    mx += s.pose.x;
    my += s.pose.y;
  }
  mx /= n;
  my /= n;
  double v = 0.0;
  for (const Sample& s : samples) {
    v += (s.pose.x - mx) * (s.pose.x - mx) + (s.pose.y - my) * (s.pose.y - my);
  }
  return v / n;  // eq. (7)
}

}  // namespace dsloc
