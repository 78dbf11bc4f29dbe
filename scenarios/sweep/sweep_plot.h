// The plots of a sweep report, drawn by gnuplot from a generated script and data file kept
// beside the plot (PNG and SVG): for two parameters a heatmap per scenario of the success rate
// and of one metric's median, each cell annotated with its Wilson 95 % interval, the paper's
// default marked; otherwise per parameter the success rate with its interval band and the
// metric's median with its 10-90 % band, one line per scenario.
// Source: gnuplot 5.4 manual (boxxyerror, filledcurves, labels, pngcairo, svg).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scenarios/sweep/sweep_cells.h"

namespace dsloc {

struct PlotScript {
  std::string gp;   // gnuplot script: reads `dat`, writes `png` and `svg` (variables it defaults)
  std::string dat;  // its data, one block per panel line
};
// `metric` must be in meta.metrics, or "" for success panels only. `stem` is the file name of
// the plot without extension: the script defaults to stem.dat, stem.png and stem.svg.
PlotScript SweepPlotScript(const SweepMeta& meta, const std::vector<SweepRow>& rows,
                           const std::string& metric, const std::string& stem);

struct PlotFiles {
  std::string png, svg, gp, dat;
};
// Writes `png` (a .png path) and beside it the .svg, .gp and .dat, through temporaries renamed
// into place once gnuplot succeeded; nothing is left behind when it fails. InputError when
// gnuplot is missing (checked before anything is written) or fails.
PlotFiles WriteSweepPlot(const std::string& png, const SweepMeta& meta,
                         const std::vector<SweepRow>& rows, const std::string& metric);

// max_error_m if kept, else final_error_m, else the first metric ("" if none).
std::string DefaultErrorMetric(const SweepMeta& meta);
// The paper's value of a parameter: the key table's default for a localization key.
std::optional<double> PaperDefault(const std::string& parameter);

}  // namespace dsloc
