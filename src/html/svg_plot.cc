#include "src/html/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "src/util/text.h"

namespace bench {
namespace {

std::string esc(const std::string& s) { return xmlEscape(s); }

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

std::string tick(double v) {
  char b[32];
  if (v == std::round(v) && std::abs(v) < 1e7)
    std::snprintf(b, sizeof b, "%.0f", v);
  else
    std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

const char* colour(std::size_t i) {
  static const char* c[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  return c[i % 10];
}

}  // namespace

std::string svgLinePlot(const SvgPlot& p) {
  // The legend goes under the plot, a line per series.
  const double W = p.width, L = 58, R = 12, T = 22, B = 40, legend = 13.0 * static_cast<double>(p.series.size());
  const double H = 260 + legend;
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const SvgSeries& s : p.series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      y0 = std::min({y0, s.y[i], s.lo.empty() ? s.y[i] : s.lo[i]});
      y1 = std::max({y1, s.y[i], s.hi.empty() ? s.y[i] : s.hi[i]});
    }
    for (double f : s.failed_x) {
      x0 = std::min(x0, f);
      x1 = std::max(x1, f);
    }
  }
  if (!std::isfinite(x0)) x0 = 0, x1 = 1;
  if (!std::isfinite(y0)) y0 = 0, y1 = 1;
  if (p.y_from_zero) y0 = std::min(0.0, y0);
  if (x1 == x0) x0 -= 0.5, x1 += 0.5;
  if (y1 == y0) y0 -= std::max(1e-9, std::abs(y0) * 0.1), y1 += std::max(1e-9, std::abs(y1) * 0.1);
  const double pad = (y1 - y0) * 0.06;
  y1 += pad;
  if (!p.y_from_zero || y0 < 0) y0 -= pad;
  const double pw = W - L - R, ph = H - legend - T - B;
  auto X = [&](double v) { return L + (v - x0) / (x1 - x0) * pw; };
  auto Y = [&](double v) { return T + ph - (v - y0) / (y1 - y0) * ph; };

  std::ostringstream o;
  o << "<svg class=\"plot\"" << (p.id.empty() ? "" : " id=\"" + esc(p.id) + "\"") << " width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 "
    << W << " " << H << "\" role=\"img\" aria-label=\"" << esc(p.title) << "\" xmlns=\"http://www.w3.org/2000/svg\">";
  o << "<rect x=\"" << L << "\" y=\"" << T << "\" width=\"" << pw << "\" height=\"" << ph << "\" fill=\"none\" stroke=\"#d8dce3\"/>";
  o << "<text x=\"" << L << "\" y=\"14\" font-size=\"12\">" << esc(p.title) << "</text>";
  // Axes: ends of y, the x ticks (every level, or the categories).
  o << "<text x=\"" << L - 4 << "\" y=\"" << num(Y(y0)) << "\" font-size=\"10\" text-anchor=\"end\">" << tick(y0) << "</text>";
  o << "<text x=\"" << L - 4 << "\" y=\"" << num(Y(y1) + 9) << "\" font-size=\"10\" text-anchor=\"end\">" << tick(y1) << "</text>";
  std::vector<double> xs;
  if (!p.xticks.empty()) {
    for (std::size_t i = 0; i < p.xticks.size(); ++i) xs.push_back(static_cast<double>(i));
  } else {
    for (const SvgSeries& s : p.series) {
      xs.insert(xs.end(), s.x.begin(), s.x.end());
      xs.insert(xs.end(), s.failed_x.begin(), s.failed_x.end());
    }
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  }
  for (std::size_t i = 0; i < xs.size() && i < static_cast<std::size_t>(W / 20); ++i)
    o << "<text x=\"" << num(X(xs[i])) << "\" y=\"" << num(T + ph + 13) << "\" font-size=\"10\" text-anchor=\"middle\">"
      << esc(p.xticks.empty() ? tick(xs[i]) : p.xticks[i]) << "</text>";
  o << "<text x=\"" << num(L + pw / 2) << "\" y=\"" << num(T + ph + 30) << "\" font-size=\"11\" text-anchor=\"middle\">" << esc(p.xlabel)
    << "</text>";
  o << "<text x=\"12\" y=\"" << num(T + ph / 2) << "\" font-size=\"11\" text-anchor=\"middle\" transform=\"rotate(-90 12 " << num(T + ph / 2)
    << ")\">" << esc(p.ylabel) << "</text>";
  for (const auto& [mx, why] : p.marks)
    o << "<line class=\"step-mark\" x1=\"" << num(X(mx)) << "\" y1=\"" << T << "\" x2=\"" << num(X(mx)) << "\" y2=\"" << num(T + ph)
      << "\" stroke=\"#b3261e\" stroke-dasharray=\"4 3\" stroke-width=\"1.2\"><title>" << esc(why) << "</title></line>";
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    const SvgSeries& s = p.series[k];
    const char* c = colour(k);
    o << "<g class=\"series\" data-label=\"" << esc(s.label) << "\">";
    if (s.lo.size() == s.x.size() && s.x.size() > 1) {  // the CI band
      std::string pts;
      for (std::size_t i = 0; i < s.x.size(); ++i) pts += num(X(s.x[i])) + "," + num(Y(s.hi[i])) + " ";
      for (std::size_t i = s.x.size(); i-- > 0;) pts += num(X(s.x[i])) + "," + num(Y(s.lo[i])) + " ";
      o << "<polygon class=\"band\" points=\"" << pts << "\" fill=\"" << c << "\" fill-opacity=\"0.18\" stroke=\"none\"/>";
    }
    std::string line;
    for (std::size_t i = 0; i < s.x.size(); ++i) line += num(X(s.x[i])) + "," + num(Y(s.y[i])) + " ";
    o << "<polyline points=\"" << line << "\" fill=\"none\" stroke=\"" << c << "\" stroke-width=\"1.5\"/>";
    for (std::size_t i = 0; i < s.x.size(); ++i)
      o << "<circle class=\"point\" cx=\"" << num(X(s.x[i])) << "\" cy=\"" << num(Y(s.y[i])) << "\" r=\"2.5\" fill=\"" << c << "\"><title>"
        << esc(s.label) << ": " << tick(s.y[i]) << "</title></circle>";
    for (double f : s.failed_x)  // no value: marked on the axis, never drawn as a zero
      o << "<text class=\"failed-mark\" x=\"" << num(X(f)) << "\" y=\"" << num(T + ph - 3)
        << "\" font-size=\"12\" fill=\"#c0392b\" text-anchor=\"middle\"><title>" << esc(s.label) << ": failed</title>&#215;</text>";
    if (s.break_point >= 0 || s.break_failed) {
      const double bx = s.break_point >= 0 ? X(s.x[static_cast<std::size_t>(s.break_point)]) : X(s.break_x);
      const double by = s.break_point >= 0 ? Y(s.y[static_cast<std::size_t>(s.break_point)]) : T + ph - 7;
      o << "<circle class=\"break\" cx=\"" << num(bx) << "\" cy=\"" << num(by) << "\" r=\"6\" fill=\"none\" stroke=\"" << c
        << "\" stroke-width=\"1.5\"><title>" << esc(s.label) << " breaks here</title></circle>";
    }
    o << "</g>";
    const double ly = T + ph + B + 10 + 13 * static_cast<double>(k);
    o << "<line x1=\"" << L << "\" y1=\"" << num(ly - 4) << "\" x2=\"" << L + 18 << "\" y2=\"" << num(ly - 4) << "\" stroke=\"" << c
      << "\" stroke-width=\"2\"/><text x=\"" << L + 24 << "\" y=\"" << num(ly) << "\" font-size=\"10\">" << esc(s.label) << "</text>";
  }
  o << "</svg>";
  return o.str();
}

}  // namespace bench
