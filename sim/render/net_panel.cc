// The side panel: Petri-net categories with the marked place highlighted, measures, time, seed.
// Source: Lee & Chung (2006) Fig. 3 and Section IV.
#include "sim/render/net_panel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "sim/render/frame_style.h"

namespace dsloc {
namespace {

cv::Scalar Bgr(Rgba c) {
  return {static_cast<double>(c.b), static_cast<double>(c.g), static_cast<double>(c.r)};
}

std::string Format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// Top of category row k and the measures block, in 1280x720 panel units.
constexpr double kRowTop = 46.0, kRowStep = 62.0, kMeasuresTop = 492.0, kMeasureStep = 52.0;
constexpr double kCircleStep = 40.0, kCircleLeft = 30.0;

}  // namespace

NetPanel::NetPanel(std::vector<NetCategoryDraw> categories, const FrameLayout& layout)
    : layout_(layout), rows_(std::move(categories)) {
  radius_ = std::max(3, Px(15.0));
}

int NetPanel::Px(double v) const { return static_cast<int>(std::lround(v * layout_.text_scale())); }

cv::Point NetPanel::PlaceCentre(const std::string& id) const {
  for (std::size_t k = 0; k < rows_.size(); ++k) {
    for (std::size_t j = 0; j < rows_[k].place_ids.size(); ++j) {
      if (rows_[k].place_ids[j] != id) continue;
      return {layout_.panel_x() + Px(kCircleLeft + kCircleStep * static_cast<double>(j)),
              Px(kRowTop + kRowStep * static_cast<double>(k) + 38.0)};
    }
  }
  return {-1, -1};
}

void NetPanel::PaintStatic(const FrameContent& c) {
  const double s = layout_.text_scale();
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  cache_.create(layout_.height(), layout_.panel_width(), CV_8UC3);
  cache_.setTo(Bgr(style::kPanel));
  const int x0 = 0;
  auto text = [&](const std::string& t, double x, double y, double size, Rgba col, int thick = 1) {
    cv::putText(cache_, t, {x0 + Px(x), Px(y)}, font, size * s, Bgr(col), thick, cv::LINE_AA);
  };
  cv::line(cache_, {0, 0}, {0, cache_.rows - 1}, Bgr(style::kPanelDim), 1);
  text("Petri net marking", 14, 28, 0.62, style::kPanelText, 2);
  if (!c.marking) text("localizer: off", 236, 28, 0.5, style::kMeasureBad, 1);

  for (std::size_t k = 0; k < rows_.size(); ++k) {
    const NetCategoryDraw& row = rows_[k];
    const double top = kRowTop + kRowStep * static_cast<double>(k);
    text(std::to_string(k + 1) + "  " + row.label, 14, top + 12, 0.45, style::kPanelDim);
    std::string marked_label;
    for (std::size_t j = 0; j < row.place_ids.size(); ++j) {
      const bool marked = c.marking && std::find(c.marking->begin(), c.marking->end(),
                                                 row.place_ids[j]) != c.marking->end();
      if (marked) marked_label = row.place_labels[j];
      const cv::Point centre = PlaceCentre(row.place_ids[j]) - cv::Point(layout_.panel_x(), 0);
      const Rgba fill =
          !c.marking ? style::kPlaceOff : (marked ? style::kPlaceMarked : style::kPlaceEmpty);
      cv::circle(cache_, centre, radius_, Bgr(fill), cv::FILLED, cv::LINE_AA);
      cv::circle(cache_, centre, radius_, Bgr(style::kPanelText), marked ? 2 : 1, cv::LINE_AA);
      const double size = (row.place_ids[j].size() > 2 ? 0.36 : 0.42) * s;
      int base = 0;
      const cv::Size ts = cv::getTextSize(row.place_ids[j], font, size, 1, &base);
      cv::putText(cache_, row.place_ids[j], centre + cv::Point(-ts.width / 2, ts.height / 2), font,
                  size, Bgr(style::kPanelText), 1, cv::LINE_AA);
    }
    const double label_x =
        kCircleLeft + kCircleStep * static_cast<double>(row.place_ids.size()) - 10.0;
    text(c.marking ? marked_label : "-", label_x, top + 43, 0.48, style::kPanelText);
  }

  struct Measure {
    std::string name;
    std::optional<double> value;
    double threshold, full_scale;
    bool good_below;
    std::string value_text, threshold_text;
  };
  const StatusMeasures& m = c.measures;
  const Measure measures[] = {
      {"v(s)", m.variance_m2, m.variance_threshold_m2, 3.0 * m.variance_threshold_m2, true,
       m.variance_m2 ? Format("%.2f m^2", *m.variance_m2) : "-",
       Format("local < %.0f m^2", m.variance_threshold_m2)},
      {"reliability", m.reliability, m.reliability_threshold, 1.0, false,
       m.reliability ? Format("%.1f %%", 100.0 * *m.reliability) : "-",
       Format("reliable >= %.0f %%", 100.0 * m.reliability_threshold)},
      {"corruption", m.corruption, m.corruption_threshold, 1.0, true,
       m.corruption ? Format("%.1f %%", 100.0 * *m.corruption) : "-",
       Format("dynamic > %.0f %%", 100.0 * m.corruption_threshold)},
  };
  for (std::size_t i = 0; i < 3; ++i) {
    const Measure& q = measures[i];
    const double top = kMeasuresTop + kMeasureStep * static_cast<double>(i);
    text(q.name, 14, top + 14, 0.5, style::kPanelText);
    text(q.value_text, 128, top + 14, 0.5, style::kPanelText, 2);
    text(q.threshold_text, 250, top + 14, 0.38, style::kPanelDim);
    const int bx = Px(14), by = Px(top + 24), bw = Px(360), bh = std::max(2, Px(10));
    cv::rectangle(cache_, {bx, by, bw, bh}, Bgr(style::kPlaceEmpty), cv::FILLED);
    if (q.value) {
      const double f = std::clamp(*q.value / q.full_scale, 0.0, 1.0);
      const bool good = q.good_below ? *q.value < q.threshold : *q.value >= q.threshold;
      cv::rectangle(cache_, {bx, by, static_cast<int>(std::lround(f * bw)), bh},
                    Bgr(good ? style::kMeasureOk : style::kMeasureBad), cv::FILLED);
    }
    cv::rectangle(cache_, {bx, by, bw, bh}, Bgr(style::kPanelDim), 1);
    const int tx = bx + static_cast<int>(std::lround(q.threshold / q.full_scale * bw));
    cv::line(cache_, {tx, by - Px(4)}, {tx, by + bh + Px(4)}, Bgr(style::kPanelText), 2);
  }
  text("seed " + std::to_string(c.seed), 250, 690, 0.5, style::kPanelText);
  if (!c.title.empty()) text(c.title, 14, 712, 0.38, style::kPanelDim);
}

void NetPanel::Paint(const FrameContent& c, cv::Mat& frame) {
  std::string key = c.marking ? "m" : "-";
  if (c.marking) {
    for (const std::string& p : *c.marking) key += p + ",";
  }
  const StatusMeasures& m = c.measures;
  for (const std::optional<double>& v : {m.variance_m2, m.reliability, m.corruption}) {
    key += v ? Format("%.4f;", *v) : "-;";
  }
  key += Format("%.6f;", m.variance_threshold_m2) + Format("%.6f;", m.reliability_threshold) +
         Format("%.6f;", m.corruption_threshold) + std::to_string(c.seed) + ";" + c.title;
  if (key != cache_key_ || cache_.empty()) {
    PaintStatic(c);
    cache_key_ = key;
  }
  cv::Mat column = frame(cv::Rect(layout_.panel_x(), 0, layout_.panel_width(), layout_.height()));
  cache_.copyTo(column);
  cv::putText(column, Format("t = %.2f s", c.time), {Px(14), Px(690)}, cv::FONT_HERSHEY_SIMPLEX,
              0.6 * layout_.text_scale(), Bgr(style::kPanelText), 2, cv::LINE_AA);
}

}  // namespace dsloc
