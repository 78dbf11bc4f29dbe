// Draws the sweep report plot with OpenCV.
// Source: OpenCV 4 imgproc drawing functions and imgcodecs (cv::imencode).
#include "scenarios/sweep/sweep_plot.h"

#include <algorithm>
#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace dsloc {
namespace {

constexpr int kPanelW = 520, kPanelH = 300, kLeft = 70, kRight = 20, kTop = 36, kBottom = 48;

const cv::Scalar kColors[] = {{200, 90, 30},  {40, 40, 210},  {40, 160, 40},
                              {160, 40, 160}, {20, 140, 200}, {90, 90, 90}};

std::string Short(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

struct Axes {
  cv::Rect box;
  double x0, x1, y0, y1;
  cv::Point At(double x, double y) const {
    const double fx = x1 > x0 ? (x - x0) / (x1 - x0) : 0.5;
    const double fy = y1 > y0 ? (y - y0) / (y1 - y0) : 0.5;
    return {box.x + static_cast<int>(fx * box.width),
            box.y + box.height - static_cast<int>(fy * box.height)};
  }
};

void Text(cv::Mat& img, const std::string& s, cv::Point p, double scale = 0.42) {
  cv::putText(img, s, p, cv::FONT_HERSHEY_SIMPLEX, scale, {0, 0, 0}, 1, cv::LINE_AA);
}

void Frame(cv::Mat& img, const Axes& a, const std::string& title, const std::string& xlabel,
           const std::vector<double>& xs) {
  cv::rectangle(img, a.box, {0, 0, 0}, 1);
  Text(img, title, {a.box.x, a.box.y - 10}, 0.5);
  Text(img, xlabel, {a.box.x + a.box.width / 2 - 80, a.box.y + a.box.height + 38});
  for (double x : xs) {
    const cv::Point p = a.At(x, a.y0);
    cv::line(img, p, p + cv::Point(0, 5), {0, 0, 0}, 1);
    Text(img, Short(x), p + cv::Point(-10, 20), 0.38);
  }
  for (int i = 0; i <= 4; ++i) {
    const double y = a.y0 + (a.y1 - a.y0) * i / 4.0;
    const cv::Point p = a.At(a.x0, y);
    cv::line(img, p, {a.box.x + a.box.width, p.y}, {225, 225, 225}, 1);
    Text(img, Short(y), p + cv::Point(-55, 5), 0.38);
  }
}

}  // namespace

std::string DefaultErrorMetric(const SweepMeta& meta) {
  for (const char* m : {"max_error_m", "final_error_m"}) {
    if (std::find(meta.metrics.begin(), meta.metrics.end(), m) != meta.metrics.end()) return m;
  }
  return meta.metrics.empty() ? "" : meta.metrics.front();
}

std::string SweepPlotPng(const SweepMeta& meta, const std::vector<SweepGroup>& groups,
                         const std::string& error_metric) {
  std::vector<std::string> params, scenarios;
  for (const auto& g : groups) {
    if (std::find(params.begin(), params.end(), g.parameter) == params.end()) {
      params.push_back(g.parameter);
    }
    if (std::find(scenarios.begin(), scenarios.end(), g.scenario) == scenarios.end()) {
      scenarios.push_back(g.scenario);
    }
  }
  const auto mit = std::find(meta.metrics.begin(), meta.metrics.end(), error_metric);
  const bool has_error = mit != meta.metrics.end();
  const std::size_t mk = static_cast<std::size_t>(mit - meta.metrics.begin());
  const int rows = has_error ? 2 : 1;
  const int legend = 22 * static_cast<int>(scenarios.size()) + 10;
  cv::Mat img(kPanelH * rows + legend, kPanelW * std::max<int>(1, params.size()), CV_8UC3,
              cv::Scalar(255, 255, 255));
  for (std::size_t pi = 0; pi < params.size(); ++pi) {
    std::vector<double> xs;
    double ymax = 0.0;
    for (const auto& g : groups) {
      if (g.parameter != params[pi]) continue;
      if (std::find(xs.begin(), xs.end(), g.value) == xs.end()) xs.push_back(g.value);
      if (has_error && g.metrics[mk].n > 0) ymax = std::max(ymax, g.metrics[mk].p90);
    }
    std::sort(xs.begin(), xs.end());
    const double margin = xs.size() > 1 ? 0.05 * (xs.back() - xs.front()) : 1.0;
    const double x0 = xs.front() - margin, x1 = xs.back() + margin;
    for (int row = 0; row < rows; ++row) {
      const cv::Rect box(static_cast<int>(pi) * kPanelW + kLeft, row * kPanelH + kTop,
                         kPanelW - kLeft - kRight, kPanelH - kTop - kBottom);
      const Axes a{box, x0, x1, 0.0, row == 0 ? 100.0 : (ymax > 0 ? ymax * 1.1 : 1.0)};
      Frame(img, a, row == 0 ? "success rate (%)" : error_metric + ": median, 10-90 %", params[pi],
            xs);
      for (std::size_t si = 0; si < scenarios.size(); ++si) {
        const cv::Scalar color = kColors[si % std::size(kColors)];
        std::vector<cv::Point> line;
        for (const auto& g : groups) {
          if (g.parameter != params[pi] || g.scenario != scenarios[si]) continue;
          if (row == 0) {
            line.push_back(a.At(g.value, g.SuccessPercent()));
          } else if (g.metrics[mk].n > 0) {
            const MetricQuantiles& q = g.metrics[mk];
            const cv::Point lo = a.At(g.value, q.p10), hi = a.At(g.value, q.p90);
            const cv::Point shift(static_cast<int>(si) * 4 - 4, 0);
            cv::line(img, lo + shift, hi + shift, color, 1, cv::LINE_AA);
            line.push_back(a.At(g.value, q.p50));
          }
        }
        for (std::size_t k = 0; k < line.size(); ++k) {
          if (k > 0) cv::line(img, line[k - 1], line[k], color, 2, cv::LINE_AA);
          cv::circle(img, line[k], 4, color, cv::FILLED, cv::LINE_AA);
        }
      }
    }
  }
  for (std::size_t si = 0; si < scenarios.size(); ++si) {
    const int y = kPanelH * rows + 18 + 22 * static_cast<int>(si);
    cv::line(img, {kLeft, y - 4}, {kLeft + 30, y - 4}, kColors[si % std::size(kColors)], 2);
    Text(img, scenarios[si], {kLeft + 40, y}, 0.45);
  }
  std::vector<uchar> png;
  if (!cv::imencode(".png", img, png)) throw std::runtime_error("PNG encoding failed");
  return std::string(png.begin(), png.end());
}

}  // namespace dsloc
