// The lost detector (kidnapping, look-alike places, stalled skipping).
// Source: dsloc, beyond Lee & Chung (2006); see core/LOCALIZER.md "Lost detector".
#include "core/localizer/lost_detector.h"

#include <stdexcept>
#include <string>

namespace dsloc {
namespace {

void RequirePercent(double v, const char* field) {
  if (!(v >= 0.0 && v <= 100.0)) {
    throw std::invalid_argument(std::string("LostDetectorParams: ") + field +
                                " must be in [0, 100]");
  }
}

}  // namespace

void ValidateLostDetectorParams(const LostDetectorParams& p) {
  if (p.lost_after_updates < 0) {
    throw std::invalid_argument("LostDetectorParams: lost_after_updates must be >= 0");
  }
  if (p.lost_after_skipped_scans < 0) {
    throw std::invalid_argument("LostDetectorParams: lost_after_skipped_scans must be >= 0");
  }
  RequirePercent(p.inconsistent_long_percent, "inconsistent_long_percent");
  RequirePercent(p.lost_long_percent, "lost_long_percent");
}

LostDetector::LostDetector(LostDetectorParams p) : p_(p) { ValidateLostDetectorParams(p_); }

bool LostDetector::Observe(const LostEvidence& e) {
  const bool inconsistent = e.long_percent > p_.inconsistent_long_percent;
  const bool very_inconsistent = e.long_percent > p_.lost_long_percent;
  const bool lost_now =
      e.local && (very_inconsistent || (e.unreliable && (e.static_scene || inconsistent)));
  lost_ = lost_now ? lost_ + 1 : 0;
  const bool stalled = e.local && e.unreliable && e.skipping;
  stalled_ = stalled ? stalled_ + 1 : 0;
  return (p_.lost_after_updates > 0 && lost_ >= p_.lost_after_updates) ||
         (p_.lost_after_skipped_scans > 0 && stalled_ >= p_.lost_after_skipped_scans);
}

}  // namespace dsloc
