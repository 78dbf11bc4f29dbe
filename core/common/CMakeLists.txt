# Poses, twists, laser scans, seeded random streams, weight normalisation, trajectory error.
dsloc_library(dsloc_common SOURCES random.cc weights.cc)
