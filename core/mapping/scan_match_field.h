// Scan-to-reference matching on a distance field: a correlative search around the prediction,
// then Gauss-Newton on the point-to-reference distances with a weak prior on the prediction.
// Source: Olson (2009) real-time correlative scan matching; Kohlbrecher et al. (2011) Hector SLAM.
#pragma once

#include <vector>

#include "core/common/pose2.h"
#include "core/mapping/reference_field.h"

namespace dsloc {

struct FieldMatchParams {
  double search_xy = 0.3;         // m, half-width of the correlative window around the prediction
  double search_theta = 0.25;     // rad, half-width in heading
  double step_theta = 0.01;       // rad; translations move by whole reference cells
  double sigma = 0.1;             // m, Gaussian of the correlative score
  double prior_xy = 0.5;          // 1/m^2: score * exp(-(prior_xy |dt|^2 + prior_theta dtheta^2))
  double prior_theta = 0.8;       // 1/rad^2
  int iterations = 20;            // Gauss-Newton steps
  double outlier_distance = 0.2;  // m; farther points do not pull (first stage)
  double outlier_min_distance = 0.2;  // m; the cutoff halves down to this (annealing)
  double stiffness_xy = 1.0;          // Gauss-Newton prior weights on the prediction (a corridor's
  double stiffness_theta = 1.0;       // unconstrained direction stays at the odometry)
};

struct FieldMatch {
  Pose2 pose;
  double coarse_score = 0.0;  // mean Gaussian score of the correlative winner, 0..1
  int candidates = 0;         // poses scored by the correlative search
  int iterations = 0;         // Gauss-Newton steps taken
};

// The pyramid levels of a reference field that let the correlative search bound its whole
// translation window with one block per heading (any number gives the same match, fewer is slower).
int PyramidLevelsFor(const FieldMatchParams& params, double resolution);

// points: end points in the sensor frame; predicted: sensor pose in the reference frame.
FieldMatch MatchOnField(const ReferenceField& field, const std::vector<Vec2>& points,
                        const Pose2& predicted, const FieldMatchParams& params);

}  // namespace dsloc
