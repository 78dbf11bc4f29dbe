// Adaptive refinement of a sweep along one axis: between neighbouring cells (the other
// parameters fixed) whose success rates cross 50 % or differ by more than a margin, a point
// halfway (on the lattice of the finest step) is added with the spec's seeds; at the finest
// step, cells of such a pair whose Wilson interval is still too wide get more seeds. Each round
// depends only on the rows, so a refinement is deterministic and resumes from its store.
// Source: dsloc sweep schema (scenarios/sweeps/README.md); bisection on a lattice.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scenarios/sweep/sweep_spec.h"
#include "scenarios/sweep/sweep_store.h"

namespace dsloc {

struct RefineOptions {
  std::string axis;         // a parameter of the spec's grid or list
  double step = 0.0;        // the finest spacing of axis values (> 0)
  double min_change = 0.2;  // a rate difference (fraction) that counts as a change
  double max_width = 0.3;   // interval width (fraction) above which an edge cell gets seeds
  int max_seeds = 0;        // seeds per cell at most (0: 4 x the spec's)
};

// Checks the options against the spec (InputError naming the flag).
void CheckRefineOptions(const SweepSpec& spec, const RefineOptions& o);
// The jobs of the next round (ids from next_id, in scenario, point, seed order); empty when the
// refinement is done. `rows` must hold every job planned so far.
std::vector<ExtraJob> NextRefinement(const SweepSpec& spec, const std::vector<SweepRow>& rows,
                                     const RefineOptions& o, std::int64_t next_id);

}  // namespace dsloc
