// The plot of a sweep report: per parameter, success rate vs value (top) and an error metric's
// median with its 10-90 % band vs value (bottom), one line per scenario; PNG bytes.
// Source: OpenCV core/imgproc drawing (cv::line, cv::putText), cv::imencode.
#pragma once

#include <string>

#include "scenarios/sweep/sweep_report.h"

namespace dsloc {

// `error_metric` names the metric of the bottom row (must be in meta.metrics).
std::string SweepPlotPng(const SweepMeta& meta, const std::vector<SweepGroup>& groups,
                         const std::string& error_metric);
// max_error_m if kept, else final_error_m, else the first metric ("" if none).
std::string DefaultErrorMetric(const SweepMeta& meta);

}  // namespace dsloc
