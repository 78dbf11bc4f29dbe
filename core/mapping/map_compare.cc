// Map agreement: occupied cells matched within a neighbourhood, both ways.
// Source: core/MAPPING.md; precision/recall/F1 as in map-quality evaluations (e.g. Schwertfeger).
#include "core/mapping/map_compare.h"

#include <cmath>

namespace dsloc {
namespace {

bool OccupiedNear(const OccupancyGrid& g, Vec2 p, int tol) {
  const CellIndex c = g.WorldToCell(p);
  for (int dy = -tol; dy <= tol; ++dy) {
    for (int dx = -tol; dx <= tol; ++dx) {
      if (g.AtOrUnknown({c.x + dx, c.y + dy}) == Cell::kOccupied) return true;
    }
  }
  return false;
}

// Tolerance in `g`'s cells that covers `tol` cells of the reference.
int ScaledTolerance(const OccupancyGrid& g, const OccupancyGrid& ref, int tol) {
  return static_cast<int>(std::ceil(tol * ref.resolution() / g.resolution() - 1e-9));
}

}  // namespace

MapAgreement CompareOccupied(const OccupancyGrid& built, const OccupancyGrid& reference, int tol) {
  MapAgreement a;
  const int tol_built = ScaledTolerance(built, reference, tol);
  for (int y = 0; y < built.height(); ++y) {
    for (int x = 0; x < built.width(); ++x) {
      if (built.At({x, y}) != Cell::kOccupied) continue;
      ++a.built_occupied;
      if (OccupiedNear(reference, built.CellCenter({x, y}), tol)) ++a.built_matched;
    }
  }
  for (int y = 0; y < reference.height(); ++y) {
    for (int x = 0; x < reference.width(); ++x) {
      if (reference.At({x, y}) != Cell::kOccupied) continue;
      ++a.reference_occupied;
      if (OccupiedNear(built, reference.CellCenter({x, y}), tol_built)) ++a.reference_matched;
    }
  }
  if (a.built_occupied > 0) a.precision = static_cast<double>(a.built_matched) / a.built_occupied;
  if (a.reference_occupied > 0) {
    a.recall = static_cast<double>(a.reference_matched) / a.reference_occupied;
  }
  if (a.precision + a.recall > 0.0) a.f1 = 2.0 * a.precision * a.recall / (a.precision + a.recall);
  return a;
}

cv::Mat DifferenceImage(const OccupancyGrid& built, const OccupancyGrid& reference, int tol) {
  const int w = reference.width(), h = reference.height();
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(128, 128, 128));
  const int tol_built = ScaledTolerance(built, reference, tol);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const Vec2 p = reference.CellCenter({x, y});
      const Cell r = reference.At({x, y});
      const Cell b = built.AtOrUnknown(built.WorldToCell(p));
      cv::Vec3b& px = img.at<cv::Vec3b>(h - 1 - y, x);
      if (r == Cell::kOccupied) {
        px = OccupiedNear(built, p, tol_built) ? cv::Vec3b(0, 0, 0) : cv::Vec3b(255, 0, 0);
      } else if (b == Cell::kOccupied) {
        px = OccupiedNear(reference, p, tol) ? cv::Vec3b(0, 0, 0) : cv::Vec3b(0, 0, 255);
      } else if (r == Cell::kFree || b == Cell::kFree) {
        px = cv::Vec3b(230, 230, 230);
      }
    }
  }
  return img;
}

}  // namespace dsloc
