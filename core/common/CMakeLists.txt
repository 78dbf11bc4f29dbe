# Poses, twists, laser scans, seeded random streams, weight normalisation, trajectory error, word hash.
dsloc_library(dsloc_common SOURCES random.cc weights.cc word_hash.cc)
