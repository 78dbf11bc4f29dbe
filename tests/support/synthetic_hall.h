// Procedural test maps (the paper's 10 m x 35 m hall), shared with the benchmarks.
// Source: scenarios/synthetic/synthetic_hall.h (dsloc_synthetic), kept on the tests' include path
// here.
#pragma once

#include "scenarios/synthetic/synthetic_hall.h"
