// Baseline sensor models and the weighted RISF+ASF combination.
// Source: Thrun et al., Probabilistic Robotics, Tables 6.1 and 6.3; nav2_amcl likelihood field.
#include "core/sensor_model/similarity_baselines.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/common/weights.h"
#include "core/sensor_model/similarity_asf.h"
#include "core/sensor_model/similarity_risf.h"

namespace dsloc {

std::vector<double> BeamProduct::Score(const Observation& obs,
                                       const std::vector<Pose2>& sensor_poses) const {
  const std::size_t beams = obs.scan.ranges.size();
  const std::vector<double> ref = caster_.ScanBatch(sensor_poses, obs.fan);
  const double norm = 1.0 / (p_.sigma_hit * std::sqrt(2.0 * std::numbers::pi));
  const double rmax = obs.scan.range_max;
  std::vector<double> log_p(sensor_poses.size(), 0.0);
  for (std::size_t i = 0; i < sensor_poses.size(); ++i) {
    double sum = 0.0;
    for (std::size_t j = 0; j < beams; ++j) {
      const double z = RisfScanDist(obs.scan, j);
      if (std::isnan(z)) continue;
      const double ref_j = std::min(ref[i * beams + j], rmax);
      const double e = z - ref_j;
      double p = p_.z_hit * norm * std::exp(-0.5 * e * e / (p_.sigma_hit * p_.sigma_hit)) +
                 p_.z_rand / rmax;
      if (z >= rmax) p += p_.z_max;
      if (p_.z_short > 0.0 && z < ref_j) {  // PR eq. (6.7)-(6.8)
        const double eta = 1.0 / (1.0 - std::exp(-p_.lambda_short * ref_j));
        p += p_.z_short * eta * p_.lambda_short * std::exp(-p_.lambda_short * z);
      }
      sum += std::log(std::max(p, 1e-300));
    }
    log_p[i] = sum;
  }
  double best = -std::numeric_limits<double>::infinity();
  for (double l : log_p) best = std::max(best, l);
  std::vector<double> out(sensor_poses.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = std::exp(log_p[i] - best);
  return out;
}

LikelihoodField::LikelihoodField(const OccupancyGrid& grid, LikelihoodFieldParams p)
    : grid_(grid), field_(grid), p_(p) {}

std::vector<double> LikelihoodField::Score(const Observation& obs,
                                           const std::vector<Pose2>& sensor_poses) const {
  std::vector<double> out(sensor_poses.size(), 1.0);
  const double res = grid_.resolution();
  for (std::size_t i = 0; i < sensor_poses.size(); ++i) {
    double p = 1.0;
    for (std::size_t j = 0; j < obs.scan.ranges.size(); ++j) {
      if (!obs.scan.IsValid(j)) continue;
      const double a = sensor_poses[i].theta + obs.scan.BeamAngle(j), r = obs.scan.ranges[j];
      const Vec2 end{sensor_poses[i].x + r * std::cos(a), sensor_poses[i].y + r * std::sin(a)};
      const CellIndex c = grid_.WorldToCell(end);
      const double d =
          grid_.Contains(c)
              ? std::min(static_cast<double>(field_.AtCells(c.x, c.y)) * res, p_.max_distance)
              : p_.max_distance;
      const double pz = p_.z_hit * std::exp(-d * d / (2.0 * p_.sigma_hit * p_.sigma_hit)) +
                        p_.z_rand / obs.scan.range_max;
      p += pz * pz * pz;
    }
    out[i] = p;
  }
  return out;
}

std::vector<double> WeightedSum::Score(const Observation& obs,
                                       const std::vector<Pose2>& sensor_poses) const {
  const std::vector<double> a = Normalize(a_->Score(obs, sensor_poses)).weights;
  const std::vector<double> b = Normalize(b_->Score(obs, sensor_poses)).weights;
  std::vector<double> out(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) out[i] = wa_ * a[i] + wb_ * b[i];
  return out;
}

Observation MakeObservation(const LaserScan& scan, const HoughParams& hough) {
  return {scan, FanOf(scan), ExtractScanLines(scan, hough)};
}

std::unique_ptr<Similarity> MakeSimilarity(std::string_view name, const MapContext& ctx,
                                           const SimilarityParams& p,
                                           const BaselineSimilarityParams& b) {
  const auto need_features = [&]() -> const FeatureMap& {
    if (ctx.features == nullptr) {
      throw std::invalid_argument("similarity '" + std::string(name) + "' needs a feature map");
    }
    return *ctx.features;
  };
  if (name == "risf") return std::make_unique<Risf>(ctx.caster, p.risf);
  if (name == "asf") return std::make_unique<Asf>(need_features(), p.asf);
  if (name == "risf+asf") {
    return std::make_unique<WeightedSum>(std::make_unique<Risf>(ctx.caster, p.risf), p.risf_weight,
                                         std::make_unique<Asf>(need_features(), p.asf),
                                         p.asf_weight);
  }
  if (name == "beam_product") return std::make_unique<BeamProduct>(ctx.caster, b.beam);
  if (name == "likelihood_field") return std::make_unique<LikelihoodField>(ctx.grid, b.field);
  throw std::invalid_argument("unknown similarity '" + std::string(name) +
                              "', expected risf, asf, risf+asf, beam_product or likelihood_field");
}

}  // namespace dsloc
