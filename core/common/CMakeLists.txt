# Poses, twists, laser scans, seeded random streams, weight normalisation, trajectory error, word hash,
# range checks of option values.
dsloc_library(dsloc_common SOURCES random.cc range_check.cc weights.cc word_hash.cc)
