// Synthetic laser scans (exact ray casting plus noise), shared with the benchmarks.
// Source: scenarios/synthetic/synthetic_scan.h (dsloc_synthetic), kept on the tests' include path
// here.
#pragma once

#include "scenarios/synthetic/synthetic_scan.h"
