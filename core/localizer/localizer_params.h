// Parameters of the discrete-status localizer (filter, sensor models, status thresholds, and the
// choices dsloc adds beyond the paper). Source: Lee & Chung (2006) Sec. III.
#pragma once

#include <string>

#include "core/features/scan_lines.h"
#include "core/filter/motion_model.h"
#include "core/filter/particle_filter.h"
#include "core/localizer/ambiguity_check.h"
#include "core/localizer/estimate_refinement.h"
#include "core/localizer/lost_detector.h"
#include "core/localizer/re_registration.h"
#include "core/sensor_model/similarity.h"
#include "core/status/status_measures.h"

namespace dsloc {

// A scenario sets these through the key table (core/localizer/localizer_keys.h), but motion.
struct LocalizerParams {
  StatusThresholds thresholds;  // 30 m^2, 50 %, 50 %, 10 % (the paper's values)
  SampleCountParams counts;     // 1000 while global, fewer while tracking
  Pose2 laser_in_base;          // the laser the localizer uses, in base_link
  MotionModel motion = DiffDriveNoise{0.05, 0.05, 0.05, 0.05};
  SimilarityParams similarity;  // RISF and RISF+ASF, the only models the localizer builds
  HoughParams hough;
  std::string ray_caster = "marching";
  // Beams the filter update scores (evenly spread, as AMCL's max_beams); the status measures
  // always use every beam. 0 = all beams.
  int update_beams = 61;
  // false: always update with RISF and publish the best sample (the paper's "without our scheme"
  // comparison, Fig. 8 dotted line); the net still runs for the record.
  bool status_switching = true;
  // Beyond the paper: when the robot counts as lost (kidnapped, or converged on a look-alike
  // place) and the samples are spread again (core/localizer/lost_detector.h).
  LostDetectorParams lost;
  // Beyond the paper: a converged estimate counts as local (t5) only when no other place on the
  // map explains the scan nearly as well (core/localizer/ambiguity_check.h); checked until the
  // position has been published, and again after every respread.
  AmbiguityParams ambiguity;
  // Beyond the paper: a published estimate the scan stops supporting (the odometry carried the
  // samples off: wheel slip, a frozen encoder) is matched again in a window around it
  // (core/localizer/re_registration.h).
  ReRegistrationParams re_registration;
  // Beyond the paper: the prediction (before the corruption ratio) and a local estimate (before
  // the reliability) are matched with the scan on the map's distance field, and an estimate
  // that jumped from the matched prediction is checked against it
  // (core/localizer/estimate_refinement.h, core/LOCALIZER.md).
  EstimateRefinementParams refinement;
  // Beyond the paper (as AMCL's update_min_d / update_min_a): the filter update runs once the
  // robot has moved this far since the last one, or after `update_every_scans` scans; the status
  // measures and the net run on every scan. Weights accumulate between updates (eq. (1) applied
  // recursively) and the samples are resampled when the effective sample size falls below
  // `resample_ess_fraction` N or the adaptive count changes.
  double update_min_translation = 0.10;  // m
  double update_min_rotation = 0.10;     // rad
  int update_every_scans = 10;
  double resample_ess_fraction = 0.5;
  // Beyond the paper: Augmented MCL (Thrun et al., PR Table 8.3, as AMCL's recovery_alpha_*).
  // Short- and long-term averages of the mean sample score; at each resampling a fraction
  // max(0, 1 - w_fast / w_slow) of the samples is drawn uniformly over free space again, so a
  // wrong convergence or a kidnapping brings fresh hypotheses. 0 disables it.
  double augmented_alpha_slow = 0.0;
  double augmented_alpha_fast = 0.0;
  // Beyond the paper: the samples of a global start, a respread and Augmented MCL's random
  // samples are drawn from this many times as many uniform poses, weighed by the current scan and
  // resampled (SIR); 1 draws them uniformly.
  int spread_candidates = 1;
  // Beyond the paper: after resampling every sample is jittered by N(0, sd^2) ("roughening",
  // Gordon et al. 1993) so a robot standing still keeps sample diversity and its estimate keeps
  // improving instead of freezing on duplicated samples. 0 disables it.
  double roughening_xy = 0.005;        // m
  double roughening_theta = 0.002;     // rad
  double unreliable_roughening = 1.0;  // factor on both while the estimate is unreliable (P8)
  // Spread of the initial samples around a given initial pose (P14).
  double initial_sd_xy = 0.15;     // m
  double initial_sd_theta = 0.08;  // rad
};

}  // namespace dsloc
