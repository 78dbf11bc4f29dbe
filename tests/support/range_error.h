// Error statistics of one ray caster against another, shared with the benchmarks.
// Source: scenarios/synthetic/range_error.h (dsloc_synthetic), kept on the tests' include path
// here.
#pragma once

#include "scenarios/synthetic/range_error.h"
