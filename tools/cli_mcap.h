// The MCAP export flags shared by `dsloc run`, `dsloc sim` and `dsloc replay`.
// Source: scenarios/mcap/run_mcap.h; dsloc CLI conventions (README.md, Using it).
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "core/io/mcap/compression.h"
#include "scenarios/mcap/mcap_recorder.h"

namespace dsloc::cli {

struct McapCliOptions {
  std::string file;
  std::string compression = "zstd";
  int max_samples = McapExportOptions{}.max_samples;

  McapExportOptions Export() const {
    McapExportOptions o;
    o.compression = mcap::ParseCompression(compression);
    o.max_samples = max_samples;
    return o;
  }
};

inline void AddMcapOptions(CLI::App* sub, McapCliOptions& o) {
  sub->add_option("--mcap", o.file,
                  "Write an MCAP file for Foxglove (map, scans, poses, samples, transforms, "
                  "pedestrians, marking and measures, net firings; log time = simulated time, "
                  "the same run gives the same bytes)");
  sub->add_option("--mcap-compression", o.compression,
                  "MCAP chunk compression: zstd (default) or none")
      ->check(CLI::IsMember({"zstd", "none"}));
  sub->add_option("--mcap-samples", o.max_samples,
                  "Poses per /samples message in the MCAP file, every k-th sample beyond "
                  "(default 200, at most 10000)")
      ->check(CLI::Range(1, kMcapMaxSamplesCap));
}

}  // namespace dsloc::cli
