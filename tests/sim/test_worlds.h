// Small worlds built inline for the sim tests: a closed 10 m x 10 m room.
// Source: dsloc tests.
#pragma once

#include "sim/world_description.h"

namespace dsloc::testing_worlds {

// Walls 0.2 m thick centred on the square (0,0)-(10,10): the inner faces are at 0.1 and 9.9.
inline WorldDescription Room() {
  WorldDescription w;
  w.name = "room";
  w.walls = {{{0, 0}, {10, 0}, 0.2, 2.5, {}},
             {{10, 0}, {10, 10}, 0.2, 2.5, {}},
             {{10, 10}, {0, 10}, 0.2, 2.5, {}},
             {{0, 10}, {0, 0}, 0.2, 2.5, {}}};
  return w;
}

}  // namespace dsloc::testing_worlds
