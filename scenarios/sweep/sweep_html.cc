// Writes the self-contained HTML report of a sweep.
// Source: HTML Living Standard; Wilson (1927) intervals from sweep_cells.h.
#include "scenarios/sweep/sweep_html.h"

#include "sim/trace_format.h"

namespace dsloc {
namespace {

std::string Pct(double f) { return FormatFixed(100.0 * f, 0); }

// The SVG element of a document: the XML prolog and doctype removed.
std::string SvgElement(const std::string& doc) {
  const std::size_t at = doc.find("<svg");
  return at == std::string::npos ? "" : doc.substr(at);
}

std::string Row(const std::vector<std::string>& cells, bool head = false) {
  std::string s = "<tr>";
  for (const auto& c : cells) s += (head ? "<th>" : "<td>") + c + (head ? "</th>" : "</td>");
  return s + "</tr>\n";
}

}  // namespace

std::string HtmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string SweepHtml(const SweepMeta& meta, const std::vector<SweepRow>& rows,
                      const HtmlReportInput& in) {
  const std::vector<SweepCell> cells = SummarizeCells(meta, rows);
  const std::vector<BestRegion> regions = BestRegions(cells);
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>dsloc sweep " +
      HtmlEscape(meta.spec_file) +
      "</title>\n<style>body{font-family:sans-serif;margin:2em;max-width:1400px}"
      "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:2px 8px;"
      "text-align:right}td.l,th.l{text-align:left}pre{background:#f6f6f6;padding:1em;"
      "overflow:auto}tr.best{background:#e6f4e6}code{font-size:90%}</style></head><body>\n";
  h += "<h1>dsloc sweep report</h1>\n<p>Spec <code>" + HtmlEscape(meta.spec_file) +
       "</code>, hash <code>" + meta.spec_hash + "</code>; dsloc commit <code>" +
       HtmlEscape(meta.commit.empty() ? "unknown (store written before commits were kept)"
                                      : meta.commit) +
       "</code>; " + std::to_string(rows.size()) + " jobs finished (" + std::to_string(meta.jobs) +
       " planned by the spec). Success: every expectation of the scenario held, the "
       "published-error check included. Intervals: Wilson 95 %.</p>\n";
  if (!in.svg.empty()) h += "<h2>Plots</h2>\n<div>" + SvgElement(in.svg) + "</div>\n";
  h += "<h2>Best region</h2>\n<p>Per scenario, the cells whose 95 % interval overlaps the best "
       "cell's (marked).</p>\n";
  for (const BestRegion& r : regions) {
    h += "<h3>" + HtmlEscape(r.scenario) + "</h3>\n<table>\n" +
         Row({"success", "95 % interval", "jobs", "<span class=\"l\">point</span>"}, true);
    for (int i : r.members) {
      const SweepCell& c = cells[static_cast<std::size_t>(i)];
      h += (i == r.best ? std::string("<tr class=\"best\">") : std::string("<tr>")) + "<td>" +
           Pct(c.Rate()) + " %</td><td>[" + Pct(c.ci.lo) + ", " + Pct(c.ci.hi) + "] %</td><td>" +
           std::to_string(c.jobs) + "</td><td class=\"l\">" + HtmlEscape(FormatPoint(c.point)) +
           (i == r.best ? " (best)" : "") + "</td></tr>\n";
    }
    h += "</table>\n";
  }
  h += "<h2>Every cell</h2>\n<table>\n";
  std::vector<std::string> head = {"<span class=\"l\">scenario</span>", "point", "jobs", "success",
                                   "95 % interval"};
  for (const auto& m : meta.metrics) head.push_back(HtmlEscape(m) + " (median)");
  h += Row(head, true);
  for (const SweepCell& c : cells) {
    std::vector<std::string> v = {HtmlEscape(c.scenario), HtmlEscape(FormatPoint(c.point)),
                                  std::to_string(c.jobs), Pct(c.Rate()) + " %",
                                  "[" + Pct(c.ci.lo) + ", " + Pct(c.ci.hi) + "] %"};
    for (const MetricQuantiles& q : c.metrics) v.push_back(q.n ? FormatFixed(q.p50, 3) : "-");
    h += Row(v);
  }
  h += "</table>\n";
  int failing = 0;
  for (const auto& r : rows) failing += r.pass ? 0 : 1;
  h += "<h2>Failing jobs (" + std::to_string(failing) + ")</h2>\n";
  if (failing > 0) {
    h +=
        "<table>\n" + Row({"job", "scenario", "seed", "point", "failed checks", "reproduce"}, true);
    int shown = 0;
    for (const auto& r : rows) {
      if (r.pass) continue;
      if (shown++ >= in.max_failures) break;
      std::string failed;
      for (const auto& c : r.checks) {
        if (!c.pass)
          failed += (failed.empty() ? "" : "<br>") + HtmlEscape(c.name + ": " + c.detail);
      }
      h += "<tr><td>" + std::to_string(r.job_id) + "</td><td class=\"l\">" +
           HtmlEscape(r.scenario) + "</td><td>" + std::to_string(r.seed) + "</td><td class=\"l\">" +
           HtmlEscape(FormatPoint(r.params)) + "</td><td class=\"l\">" + failed +
           "</td><td class=\"l\"><code>" +
           HtmlEscape(in.dsloc + " sweep job " + in.store + " " + std::to_string(r.job_id)) +
           "</code></td></tr>\n";
    }
    h += "</table>\n";
    if (failing > in.max_failures) {
      h += "<p>" + std::to_string(failing - in.max_failures) + " more failing jobs: <code>" +
           HtmlEscape(in.dsloc + " sweep rows " + in.store) + "</code> lists every row.</p>\n";
    }
  }
  h += "<h2>Spec</h2>\n<pre>" +
       HtmlEscape(meta.spec_text.empty() ? "(not kept in this store)" : meta.spec_text) +
       "</pre>\n</body></html>\n";
  return h;
}

}  // namespace dsloc
