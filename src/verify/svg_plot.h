// gsbump core: a small log-log line plot written as SVG (the benchmark's error against
// run time). No dependency: the file is text.
#pragma once

#include <string>
#include <vector>

namespace gsb {

struct PlotSeries {
  std::string name;
  std::vector<double> x, y;         // positive values; others are skipped
  std::vector<std::string> labels;  // per point, may be empty
};

// Returns the SVG document.
std::string logLogPlotSvg(const std::string& title, const std::string& xLabel, const std::string& yLabel,
                          const std::vector<PlotSeries>& series);

}  // namespace gsb
