// The lost detector: counts consecutive lost or stalled scans and says when to spread again.
// Source: dsloc, beyond Lee & Chung (2006) (core/LOCALIZER.md "Lost detector"); net of Fig. 3.
#pragma once

namespace dsloc {

struct LostDetectorParams {
  // After this many consecutive scans that are local (P5) and unreliable (P8) with inconsistent
  // long readings, or local, static (P3) and unreliable, or local with more than
  // `lost_long_percent` longer beams whatever the reliability, the robot is lost. 0 disables it.
  int lost_after_updates = 15;
  // After this many consecutive scans local (P5), unreliable (P8) and skipping the update (P11, a
  // "dynamic" scene) the robot is lost too: a wrong estimate makes a static scene look dynamic
  // for good, a crowd moves on (Fig. 8's lasts ~15 s). 0 disables it.
  int lost_after_skipped_scans = 250;
  // Unmodelled obstacles only shorten ranges: beams reading more than the range-error fraction
  // LONGER than the reference cannot come from people. Above this share the estimate is
  // inconsistent.
  double inconsistent_long_percent = 10.0;
  // Above this share of longer beams the estimate counts as lost even when it is reliable (P7): a
  // look-alike place can explain most beams, but people never lengthen one (the measured shares
  // on fig6 traces: core/LOCALIZER.md).
  double lost_long_percent = 20.0;
};

// Throws std::invalid_argument naming the first out-of-range field (counts >= 0, percentages
// in [0, 100]).
void ValidateLostDetectorParams(const LostDetectorParams& p);

// One scan as the detector sees it: the settled marking after the update and the share of beams
// reading longer than the estimate predicts (people only shorten ranges).
struct LostEvidence {
  bool local = false;         // P5
  bool unreliable = false;    // P8
  bool static_scene = false;  // P3
  bool skipping = false;      // P11
  double long_percent = 0.0;
};

class LostDetector {
 public:
  // Throws std::invalid_argument (ValidateLostDetectorParams).
  explicit LostDetector(LostDetectorParams p = {});

  // Counts one scan. Lost: local and either very inconsistent (> lost_long_percent), or
  // unreliable and static or inconsistent (> inconsistent_long_percent). Stalled: local,
  // unreliable and skipping. True when either count reached its limit: spread again (and Reset).
  bool Observe(const LostEvidence& e);
  // Both counts back to 0 (after a respread).
  void Reset() { lost_ = stalled_ = 0; }

  int lost_scans() const { return lost_; }
  int stalled_scans() const { return stalled_; }
  const LostDetectorParams& params() const { return p_; }

 private:
  LostDetectorParams p_;
  int lost_ = 0;
  int stalled_ = 0;
};

}  // namespace dsloc
