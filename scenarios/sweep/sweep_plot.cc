// Generates the gnuplot script and data of a sweep report and runs gnuplot on them.
// Source: gnuplot 5.4 manual (boxxyerror with lc palette, filledcurves, labels, multiplot,
// pngcairo and svg terminals); Wilson (1927) intervals from sweep_cells.h.
#include "scenarios/sweep/sweep_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "core/io/input_error.h"
#include "core/localizer/localizer_keys.h"

namespace dsloc {
namespace {

constexpr int kPanelW = 560, kPanelH = 440, kLinePanelH = 340;

std::string Num(double v) {
  if (!std::isfinite(v)) return "NaN";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// A gnuplot double-quoted string.
std::string Quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

std::vector<std::string> Scenarios(const std::vector<SweepCell>& cells) {
  std::vector<std::string> out;
  for (const auto& c : cells) {
    if (out.empty() || out.back() != c.scenario) out.push_back(c.scenario);
  }
  return out;
}

// The box of each value: halfway to its neighbours (a lone value gets +-0.5 of its size or 0.5).
std::map<double, std::pair<double, double>> Boxes(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  std::map<double, std::pair<double, double>> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double lone = std::max(0.5, 0.1 * std::abs(v[i]));
    const double left = i > 0 ? (v[i] - v[i - 1]) / 2 : (v.size() > 1 ? (v[1] - v[0]) / 2 : lone);
    const double right =
        i + 1 < v.size() ? (v[i + 1] - v[i]) / 2 : (v.size() > 1 ? (v[i] - v[i - 1]) / 2 : lone);
    out[v[i]] = {v[i] - left, v[i] + right};
  }
  return out;
}

std::string Tics(const std::map<double, std::pair<double, double>>& boxes) {
  std::string t;
  const std::size_t every = boxes.size() > 12 ? (boxes.size() + 11) / 12 : 1;
  std::size_t i = 0;
  for (const auto& kv : boxes) {
    if (i++ % every == 0) t += (t.empty() ? "" : ", ") + Num(kv.first);
  }
  return "(" + t + ")";
}

std::string Terminals(int w, int h, const std::string& title, const std::string& body, int rows,
                      int cols) {
  std::string s;
  s += "do for [t = 1:2] {\n";
  s += "  if (t == 1) { set terminal pngcairo noenhanced size " + std::to_string(w) + "," +
       std::to_string(h) + " font \",9\"; set output png }\n";
  s += "  if (t == 2) { set terminal svg noenhanced size " + std::to_string(w) + "," +
       std::to_string(h) + " font \"sans,9\"; set output svg }\n";
  s += "  set multiplot layout " + std::to_string(rows) + "," + std::to_string(cols) + " title " +
       Quoted(title) + "\n";
  s += body;
  s += "  unset multiplot\n  set output\n}\n";
  return s;
}

void Heatmaps(const SweepMeta& meta, const std::vector<SweepCell>& cells, const std::string& metric,
              PlotScript& out, std::string& body) {
  const std::string& px = meta.parameters[0];
  const std::string& py = meta.parameters[1];
  const auto mit = std::find(meta.metrics.begin(), meta.metrics.end(), metric);
  const std::size_t mk = static_cast<std::size_t>(mit - meta.metrics.begin());
  const std::optional<double> dx = PaperDefault(px), dy = PaperDefault(py);
  int block = 0;
  for (const std::string& sc : Scenarios(cells)) {
    std::vector<double> xs, ys;
    for (const auto& c : cells) {
      if (c.scenario != sc) continue;
      xs.push_back(PointValue(c.point, px));
      ys.push_back(PointValue(c.point, py));
    }
    const auto bx = Boxes(xs), by = Boxes(ys);
    out.dat += "# " + sc + ": " + px + " " + py + " xlo xhi ylo yhi success_% lo_% hi_% jobs " +
               metric + "_median\n";
    for (const auto& c : cells) {
      if (c.scenario != sc) continue;
      const double x = PointValue(c.point, px), y = PointValue(c.point, py);
      const MetricQuantiles* q = mit != meta.metrics.end() ? &c.metrics[mk] : nullptr;
      out.dat += Num(x) + " " + Num(y) + " " + Num(bx.at(x).first) + " " + Num(bx.at(x).second) +
                 " " + Num(by.at(y).first) + " " + Num(by.at(y).second) + " " +
                 Num(100 * c.Rate()) + " " + Num(100 * c.ci.lo) + " " + Num(100 * c.ci.hi) + " " +
                 std::to_string(c.jobs) + " " + (q && q->n ? Num(q->p50) : "NaN") + "\n";
    }
    out.dat += "\n\n";
    const std::string range =
        "  set xrange [" + Num(bx.begin()->second.first) + ":" + Num(bx.rbegin()->second.second) +
        "]; set yrange [" + Num(by.begin()->second.first) + ":" + Num(by.rbegin()->second.second) +
        "]\n  set xtics " + Tics(bx) + "; set ytics " + Tics(by) + "\n  set xlabel " + Quoted(px) +
        "; set ylabel " + Quoted(py) + "\n";
    std::string mark;
    if (dx && dy) {
      mark = "  set label 1 \"\" at " + Num(*dx) + "," + Num(*dy) +
             " point pt 6 ps 9 lw 2 lc rgb \"black\" front\n";
    }
    const std::string idx = std::to_string(block++);
    const std::string name = std::filesystem::path(sc).filename().string();
    body += range + mark;
    body += "  set palette defined (0 \"#d73027\", 50 \"#fee08b\", 100 \"#1a9850\")\n";
    body += "  set cbrange [0:100]; set cblabel \"success %\"\n";
    body +=
        "  set title " +
        Quoted(name + ": success % [Wilson 95 %]" + (dx && dy ? ", circle: paper default" : "")) +
        "\n";
    body += "  plot dat index " + idx +
            " using 1:2:3:4:5:6:7 with boxxyerror fs solid 1.0 noborder lc palette notitle, \\\n"
            "       dat index " +
            idx +
            " using 1:2:(sprintf(\"%.0f%%\\n[%.0f, %.0f]\", $7, $8, $9)) with labels "
            "font \",8\" notitle\n";
    if (mit != meta.metrics.end()) {
      body += "  set palette defined (0 \"#ffffe5\", 1 \"#fec44f\", 2 \"#d95f0e\")\n";
      body += "  set cbrange [*:*]; set cblabel " + Quoted(metric) + "\n";
      body += "  set title " + Quoted(name + ": " + metric + " (median)") + "\n";
      body += "  plot dat index " + idx +
              " using 1:2:3:4:5:6:11 with boxxyerror fs solid 1.0 noborder lc palette notitle, "
              "\\\n       dat index " +
              idx + " using 1:2:(sprintf(\"%.3g\", $11)) with labels font \",8\" notitle\n";
    }
    if (!mark.empty()) body += "  unset label 1\n";
  }
}

void Lines(const SweepMeta& meta, const std::vector<SweepRow>& rows, const std::string& metric,
           PlotScript& out, std::string& body, int& cols) {
  const std::vector<SweepGroup> groups = SummarizeSweep(meta, rows);
  std::vector<std::string> params, scenarios;
  for (const auto& g : groups) {
    if (std::find(params.begin(), params.end(), g.parameter) == params.end()) {
      params.push_back(g.parameter);
    }
    if (std::find(scenarios.begin(), scenarios.end(), g.scenario) == scenarios.end()) {
      scenarios.push_back(g.scenario);
    }
  }
  cols = static_cast<int>(params.size());
  const auto mit = std::find(meta.metrics.begin(), meta.metrics.end(), metric);
  const std::size_t mk = static_cast<std::size_t>(mit - meta.metrics.begin());
  std::map<std::pair<std::string, std::string>, int> block;  // (parameter, scenario) -> index
  for (const auto& p : params) {
    for (const auto& sc : scenarios) {
      out.dat +=
          "# " + sc + " by " + p + ": value success_% lo_% hi_% jobs " + metric + "_p50 p10 p90\n";
      for (const auto& g : groups) {
        if (g.parameter != p || g.scenario != sc) continue;
        const Interval ci = Wilson95(g.passed, g.jobs);
        const MetricQuantiles* q = mit != meta.metrics.end() ? &g.metrics[mk] : nullptr;
        const bool has = q && q->n > 0;
        out.dat += Num(g.value) + " " + Num(g.SuccessPercent()) + " " + Num(100 * ci.lo) + " " +
                   Num(100 * ci.hi) + " " + std::to_string(g.jobs) + " " +
                   (has ? Num(q->p50) + " " + Num(q->p10) + " " + Num(q->p90) : "NaN NaN NaN") +
                   "\n";
      }
      out.dat += "\n\n";
      const int next = static_cast<int>(block.size());
      block[{p, sc}] = next;
    }
  }
  for (int row = 0; row < (mit != meta.metrics.end() ? 2 : 1); ++row) {
    for (const auto& p : params) {
      const std::optional<double> d = PaperDefault(p);
      body += "  set xlabel " + Quoted(p) + "; set xrange [*:*]; set xtics autofreq\n";
      body += row == 0 ? "  set yrange [0:105]; set ylabel \"success %\"\n"
                       : "  set yrange [0:*]; set ylabel " + Quoted(metric) + "\n";
      body += "  set title " +
              Quoted(row == 0 ? "success % with its Wilson 95 % band"
                              : metric + ": median with its 10-90 % band") +
              "\n";
      if (d) {
        body += "  set arrow 1 from " + Num(*d) + ", graph 0 to " + Num(*d) +
                ", graph 1 nohead dt 2 lc rgb \"black\"\n";
        body += "  set label 2 \"paper default\" at " + Num(*d) + ", graph 0.04 offset 0.5,0\n";
      }
      std::string plot;
      int color = 1;
      for (const auto& sc : scenarios) {
        const std::string idx = std::to_string(block.at({p, sc}));
        const std::string lc = " lc " + std::to_string(color++);
        const std::string band = row == 0 ? "1:3:4" : "1:7:8";
        const std::string mid = row == 0 ? "1:2" : "1:6";
        plot += std::string(plot.empty() ? "  plot " : ", \\\n       ") + "dat index " + idx +
                " using " + band + " with filledcurves fs transparent solid 0.2" + lc +
                " notitle, \\\n       dat index " + idx + " using " + mid +
                " with linespoints pt 7 lw 2" + lc + " title " +
                Quoted(std::filesystem::path(sc).filename().string());
      }
      body += plot + "\n";
      if (d) body += "  unset arrow 1; unset label 2\n";
    }
  }
}

}  // namespace

std::string DefaultErrorMetric(const SweepMeta& meta) {
  for (const char* m : {"max_error_m", "final_error_m"}) {
    if (std::find(meta.metrics.begin(), meta.metrics.end(), m) != meta.metrics.end()) return m;
  }
  return meta.metrics.empty() ? "" : meta.metrics.front();
}

std::optional<double> PaperDefault(const std::string& parameter) {
  if (const LocalizerKey* k = FindLocalizerKey(parameter)) return KeyDefault(*k);
  return std::nullopt;
}

PlotScript SweepPlotScript(const SweepMeta& meta, const std::vector<SweepRow>& rows,
                           const std::string& metric, const std::string& stem) {
  PlotScript out;
  const std::vector<SweepCell> cells = SummarizeCells(meta, rows);
  const bool has_metric =
      std::find(meta.metrics.begin(), meta.metrics.end(), metric) != meta.metrics.end();
  std::string body;
  int w = 0, h = 0, r = 0, c = 0;
  out.dat = "# dsloc sweep " + meta.spec_hash + " (" + meta.spec_file +
            "): blocks for gnuplot's "
            "index, two blank lines apart\n";
  if (meta.parameters.size() == 2) {
    Heatmaps(meta, cells, metric, out, body);
    r = static_cast<int>(Scenarios(cells).size());
    c = has_metric ? 2 : 1;
    w = kPanelW * c;
    h = kPanelH * r;
  } else {
    Lines(meta, rows, metric, out, body, c);
    r = has_metric ? 2 : 1;
    w = kPanelW * std::max(1, c);
    h = kLinePanelH * r;
  }
  out.gp = "# dsloc sweep report plot of " + meta.spec_file + " (spec " + meta.spec_hash +
           "). Restyle at will, then: gnuplot " + stem + ".gp (from this folder)\n";
  out.gp += "if (!exists(\"dat\")) dat = " + Quoted(stem + ".dat") + "\n";
  out.gp += "if (!exists(\"png\")) png = " + Quoted(stem + ".png") + "\n";
  out.gp += "if (!exists(\"svg\")) svg = " + Quoted(stem + ".svg") + "\n";
  out.gp += "set key outside bottom center horizontal\nset grid front lc rgb \"#dddddd\"\n";
  out.gp += Terminals(w, h, "dsloc sweep " + meta.spec_file, body, std::max(1, r), std::max(1, c));
  return out;
}

}  // namespace dsloc
