# The status measures that feed the Petri net: v(s), reliability, corruption, polygonal.
dsloc_library(dsloc_status SOURCES status_measures.cc PUBLIC dsloc_filter dsloc_features)
