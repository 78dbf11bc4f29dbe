# The status measures that feed the Petri net: reliability, corruption, polygonal, longer beams.
dsloc_library(dsloc_status SOURCES status_measures.cc PUBLIC dsloc_features)
