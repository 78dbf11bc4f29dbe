// The march kernels' lanes: rays in structure-of-arrays form, G registers of W floats (private
// header, plain code shared by the AVX2 and AVX-512 kernels). Source:
// core/raycast/internal/march.h.
#pragma once

#include <cstddef>

#include "core/raycast/internal/march.h"

namespace dsloc::raycast_internal {

// A dead lane has t_end < t, no slot and live false.
template <int W, int G>
struct MarchLanes {
  alignas(64) float ox[G][W];
  alignas(64) float oy[G][W];
  alignas(64) float dx[G][W];
  alignas(64) float dy[G][W];
  alignas(64) float t[G][W];
  alignas(64) float t_end[G][W];
  std::size_t slot[G][W];
  bool live[G][W];

  // Lane (g, k) takes `ray` (its range goes to out[slot]), or dies when ray is null.
  void Load(int g, int k, const MarchRay* ray, std::size_t ray_slot) {
    if (ray == nullptr) {
      ox[g][k] = oy[g][k] = dx[g][k] = dy[g][k] = 0.0f;
      t[g][k] = 0.0f;
      t_end[g][k] = -1.0f;
      live[g][k] = false;
      return;
    }
    ox[g][k] = ray->ox;
    oy[g][k] = ray->oy;
    dx[g][k] = ray->dx;
    dy[g][k] = ray->dy;
    t[g][k] = ray->t;
    t_end[g][k] = ray->t_end;
    slot[g][k] = ray_slot;
    live[g][k] = true;
  }

  // Every lane takes the next of the n rays while there are any, the rest die; returns the
  // number of live lanes and advances `next` past the rays taken.
  int Fill(const MarchRay* rays, const std::size_t* slots, std::size_t n, std::size_t& next) {
    int taken = 0;
    for (int g = 0; g < G; ++g) {
      for (int k = 0; k < W; ++k) {
        if (next < n) {
          Load(g, k, &rays[next], slots[next]);
          ++next;
          ++taken;
        } else {
          Load(g, k, nullptr, 0);
        }
      }
    }
    return taken;
  }
};

}  // namespace dsloc::raycast_internal
