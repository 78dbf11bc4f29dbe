# dsloc_mcap: the MCAP container (a chunked writer, zstd or uncompressed, and a strict reader for
# checks), written from the MCAP specification; no knowledge of what the messages mean.
dsloc_library(dsloc_mcap
  SOURCES
    compression.cc
    crc32.cc
    reader.cc
    record_codec.cc
    summary_reader.cc
    writer.cc
  PUBLIC dsloc_core_io
  PRIVATE PkgConfig::ZSTD)
