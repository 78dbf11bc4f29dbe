// Sweep summaries: success rate and metric quantiles per parameter value.
// Source: Hyndman & Fan (1996) quantile definition 7; dsloc sweep schema.
#include "scenarios/sweep/sweep_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "sim/trace_format.h"

namespace dsloc {
namespace {

std::string Pad(const std::string& s, std::size_t w) {
  return s.size() >= w ? s : std::string(w - s.size(), ' ') + s;
}

std::string CsvField(const std::string& s) {
  constexpr char kSpecial[] = {',', '"', '\n', '\0'};  // a field holding one is quoted
  if (s.find_first_of(kSpecial) == std::string::npos) return s;
  std::string q(1, '"');
  for (char c : s) q += c == '"' ? std::string(2, '"') : std::string(1, c);
  return q + '"';
}

}  // namespace

MetricQuantiles Quantiles(std::vector<double> v) {
  MetricQuantiles q;
  q.n = static_cast<int>(v.size());
  if (v.empty()) return q;
  std::sort(v.begin(), v.end());
  auto at = [&v](double p) {
    const double h = (static_cast<double>(v.size()) - 1.0) * p;
    const auto lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
  };
  q.p10 = at(0.1);
  q.p50 = at(0.5);
  q.p90 = at(0.9);
  return q;
}

std::vector<SweepGroup> SummarizeSweep(const SweepMeta& meta, const std::vector<SweepRow>& rows) {
  std::vector<std::string> scenarios;  // in order of first appearance (rows sorted by job id)
  for (const auto& r : rows) {
    if (std::find(scenarios.begin(), scenarios.end(), r.scenario) == scenarios.end()) {
      scenarios.push_back(r.scenario);
    }
  }
  std::vector<std::string> parameters = meta.parameters;
  if (parameters.empty()) parameters.push_back("(none)");
  std::vector<SweepGroup> groups;
  for (const auto& sc : scenarios) {
    for (const auto& param : parameters) {
      std::map<double, std::vector<const SweepRow*>> by_value;  // ordered: ascending values
      for (const auto& r : rows) {
        if (r.scenario != sc) continue;
        if (param == "(none)") {
          by_value[0.0].push_back(&r);
          continue;
        }
        for (const auto& [name, value] : r.params) {
          if (name == param) by_value[value].push_back(&r);
        }
      }
      for (const auto& [value, members] : by_value) {
        SweepGroup g;
        g.scenario = sc;
        g.parameter = param;
        g.value = value;
        g.jobs = static_cast<int>(members.size());
        for (const SweepRow* r : members) g.passed += r->pass ? 1 : 0;
        for (std::size_t k = 0; k < meta.metrics.size(); ++k) {
          std::vector<double> values;
          for (const SweepRow* r : members) {
            if (k < r->metrics.size() && r->metrics[k]) values.push_back(*r->metrics[k]);
          }
          g.metrics.push_back(Quantiles(values));
        }
        groups.push_back(g);
      }
    }
  }
  return groups;
}

std::string SweepReportTable(const SweepMeta& meta, const std::vector<SweepGroup>& groups) {
  std::string out = "sweep " + meta.spec_hash + " (" + meta.spec_file + "): metric columns are " +
                    "median [10 %, 90 %]\n";
  std::string prev;
  for (const auto& g : groups) {
    const std::string head = g.scenario + "  by " + g.parameter;
    if (head != prev) {
      out += "\n" + head + "\n" + Pad("value", 10) + Pad("jobs", 6) + Pad("success", 9);
      for (const auto& m : meta.metrics) out += "  " + Pad(m, std::max<std::size_t>(m.size(), 24));
      out += "\n";
      prev = head;
    }
    out += Pad(FormatValue(g.value), 10) + Pad(std::to_string(g.jobs), 6) +
           Pad(FormatFixed(g.SuccessPercent(), 0) + " %", 9);
    for (std::size_t k = 0; k < g.metrics.size(); ++k) {
      const MetricQuantiles& q = g.metrics[k];
      const std::string cell = q.n == 0 ? "-"
                                        : FormatFixed(q.p50, 3) + " [" + FormatFixed(q.p10, 3) +
                                              ", " + FormatFixed(q.p90, 3) + "]";
      out += "  " + Pad(cell, std::max<std::size_t>(meta.metrics[k].size(), 24));
    }
    out += "\n";
  }
  return out;
}

std::string SweepReportCsv(const SweepMeta& meta, const std::vector<SweepGroup>& groups) {
  std::string out = "scenario,parameter,value,jobs,passed,success_percent";
  for (const auto& m : meta.metrics) {
    out += "," + m + "_n," + m + "_p10," + m + "_p50," + m + "_p90";
  }
  out += "\n";
  for (const auto& g : groups) {
    out += CsvField(g.scenario) + "," + g.parameter + "," + FormatValue(g.value) + "," +
           std::to_string(g.jobs) + "," + std::to_string(g.passed) + "," +
           FormatFixed(g.SuccessPercent(), 2);
    for (const auto& q : g.metrics) {
      out += "," + std::to_string(q.n);
      for (double v : {q.p10, q.p50, q.p90}) out += "," + (q.n ? FormatValue(v) : std::string());
    }
    out += "\n";
  }
  return out;
}

}  // namespace dsloc
