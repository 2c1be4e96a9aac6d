#pragma once
// Line plots as inline SVG for the HTML pages (drawn on the server: the page needs no script to
// show them): one line per series with its 95 % CI band, points that failed marked with a red x
// on the axis (never drawn as zero), and a ring at the level where a series breaks.
#include <string>
#include <utility>
#include <vector>

namespace bench {

struct SvgSeries {
  std::string label;
  std::vector<double> x, y, lo, hi;  // the points that have a value, with their CI
  std::vector<double> failed_x;      // x of the points that have none because the run failed
  int break_point = -1;              // index into x of the ring, -1: none
  double break_x = 0;                // where the ring goes when the break has no value (failed)
  bool break_failed = false;
};

struct SvgPlot {
  std::string title, xlabel, ylabel, id;
  std::vector<std::string> xticks;  // categorical axis: x are 0..n-1 and these their labels
  std::vector<SvgSeries> series;
  bool y_from_zero = false;
  // Vertical dashed lines at these x (a history's steps), each with its tooltip.
  std::vector<std::pair<double, std::string>> marks;
  double width = 480;
};

std::string svgLinePlot(const SvgPlot& p);

}  // namespace bench
