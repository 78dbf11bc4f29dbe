// Fast reference ranges: a precomputed polar "range image" of hit planes at lattice positions.
// Source: dsloc design (hit-plane lookup with exact refinement); cf. range_libc's giant LUT.
#pragma once

#include <cstdint>
#include <vector>

#include "core/raycast/occupancy_mask.h"
#include "core/raycast/ray_cast_exact.h"
#include "core/raycast/ray_caster.h"

namespace dsloc {

struct RangeImageParams {
  int lattice_stride = 2;  // cells between lattice positions (2 = 0.1 m at 0.05 m cells)
  int bins = 360;          // headings over [0, 2 pi) stored per lattice position (1 deg)
  // Candidates from the four lattice positions around the origin (true) or only from the
  // position of the origin's block (false: about 2.5x faster, about 4x more missed edges).
  bool bracket_positions = false;
  // ScanBatch takes the common case (both stored rays agree and the real ray enters through their
  // face) eight beams at a time with AVX-512 where the CPU has it (false: scalar throughout).
  // Either way the ranges are the same bit for bit; only the single-position query is vectorised.
  bool vector_kernel = true;
};

// Build: from every lattice position (centre of each stride x stride block of cells, or of its
// first free cell) and each of `bins` headings, the first occupied cell is found exactly
// (distance-field skipping + DDA) and the cell face the ray enters it through is stored as 16
// bits: the face's axis and its grid-line coordinate (not the range). Query (origin o, heading
// a): the two stored headings that bracket a, at o's lattice position (or the four around o),
// give candidate faces; the range to each face's line is computed exactly for the real ray,
// t = (P - o_axis) / d_axis, and a candidate is accepted only if the real ray's crossing point
// enters an occupied cell from a free one (so an accepted t is a true wall entry of the real
// ray). The nearest accepted candidate is the range. Neither the position nor the heading is
// quantised in the result: on a straight wall the range is exact wherever the ray hits it. When
// a rejected candidate lies nearer than the accepted one (a stored ray saw an edge the real ray
// may clip), the cells from 2 before to 3 after that edge are walked exactly; with no accepted
// candidate the walk continues to the wall. Error: only too-long ranges, when the real ray
// (up to ~stride cells and half a bin away from the stored rays) is first blocked by an edge no
// stored ray sees (the measured error by parameters: PERFORMANCE.md, Ray casting). Origins
// outside the grid or in occupied cells, and rays whose stored rays all leave the grid, use the
// exact cell walk (ExactRayCaster semantics).
class RangeImageRayCaster final : public RayCaster {
 public:
  explicit RangeImageRayCaster(const OccupancyGrid& grid, RangeImageParams params = {});
  std::string_view name() const override { return "range_image"; }
  double Range(Vec2 origin, double angle, double max_range) const override;
  std::size_t MemoryBytes() const override;
  // Per-beam directions by rotating the fan's unit vectors (no trigonometry per beam); equal to
  // Range() of each beam up to floating-point rounding of the direction (about 1e-12 m).
  std::vector<double> ScanBatch(const std::vector<Pose2>& sensor_poses,
                                const BeamFan& fan) const override;

 private:
  struct Ray {
    Vec2 o;    // cell units, inside the grid
    Vec2 d;    // unit direction
    Vec2 inv;  // 1 / d per axis (+-inf for a zero component)
  };
  struct Hit {
    double t;  // cells to the candidate face line, < 0 if not crossed ahead
    bool ok;   // the crossing point is the entry of an occupied cell from a free one
  };
  struct Rows {
    const std::uint16_t* row[4];  // `bins` faces of each lattice position around the origin
    int count = 0;
  };
  // The rows of the lattice positions around o that hold rays; none if o is outside the grid or
  // in a wall.
  Rows RowsAt(Vec2 o) const;
  // Range in cells (+inf: no hit in the grid); bin_pos = heading * bins / (2 pi) in [0, bins).
  double RangeCells(const Ray& r, const Rows& rows, double bin_pos) const;
  // The range in cells from the candidates' verdict: `best` the nearest accepted face, `rejected`
  // the nearest face crossed ahead but not entered (+inf: none); walks the cells where they
  // leave it open.
  double Settle(const Ray& r, double best, double rejected) const;
  Hit Candidate(std::uint16_t e, const Ray& r) const;
  // Exact cell walk from parameter t0 (from 0 if t0's cell is not free) to the first occupied
  // cell; +inf if none is entered up to t_end or inside the grid.
  double Dda(const Ray& r, double t0, double t_end) const;
  bool Inside(long x, long y) const { return mask_.Inside(x, y); }
  bool Occupied(long x, long y) const { return mask_.Occupied(x, y); }

  RangeImageParams params_;
  int width_, height_;
  int lattice_w_, lattice_h_;
  double resolution_;
  double bin_scale_;  // bins / (2 pi)
  GridFrame frame_;
  ExactRayCaster exact_;
  double t_limit_;  // cells; a face line crossed farther away lies outside the grid
  OccupancyMask mask_;
  std::vector<std::uint8_t> entry_bits_;  // raycast_internal::FaceEntryBits of mask_
  // [(v * lattice_w_ + u) * bins + k], and one padding entry so a 32-bit load at any entry stays
  // inside the storage.
  std::vector<std::uint16_t> faces_;
};

}  // namespace dsloc
