// The HTML report of a sweep: one self-contained file (inline SVG plot, inline style, no
// network) with the cell and best-region tables, the plot, the spec text, the commit and, per
// failing job, its failed checks and the command that reproduces it.
// Source: HTML Living Standard (inline svg, pre, table); dsloc sweep schema.
#pragma once

#include <string>
#include <vector>

#include "scenarios/sweep/sweep_cells.h"

namespace dsloc {

struct HtmlReportInput {
  std::string store;  // as given to the report (in the reproduce commands)
  std::string svg;    // the plot's SVG document ("" for none)
  std::string dsloc = "dsloc";
  int max_failures = 500;  // failing jobs listed at most (the count is always given)
};

std::string SweepHtml(const SweepMeta& meta, const std::vector<SweepRow>& rows,
                      const HtmlReportInput& in);
// Text with &, <, >, " escaped.
std::string HtmlEscape(const std::string& s);

}  // namespace dsloc
