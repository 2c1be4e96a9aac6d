#include <sstream>

#include "src/report/report_writers.h"
#include "src/util/text.h"

namespace bench {
namespace {
const char* stateName(const ReportCell& c) {
  if (c.state == CellState::Failed) return "failed";
  if (c.state == CellState::Value) return c.diverged ? "diverged" : c.partial ? "partial" : "ok";
  return c.state == CellState::NotMeasured ? "n/a" : "not run";
}

// A field as RFC 4180 writes it: quoted (quotes doubled) when it holds a comma, quote or line break.
std::string field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}
}  // namespace

std::string reportCsv(const ReportModel& r) {
  std::ostringstream out;
  for (const ReportTable& t : r.tables) {
    out << "\n# " << t.metric->heading() << "\ndataset";
    for (const auto& p : r.pipelines)
      for (const char* col :
           {"", "_std", "_status", "_n", "_ok", "_runs", "_registered", "_frames_registered", "_frames_expected", "_ranked", "_why"})
        out << "," << field(p + col);
    out << "\n";
    for (std::size_t i = 0; i < t.datasets.size(); ++i) {
      out << field(t.datasets[i]);
      for (const ReportCell& c : t.cells[i]) {
        if (c.state == CellState::Value)
          out << "," << c.mean << "," << c.std;
        else
          out << ",,";  // no figure: empty, never zero
        out << "," << stateName(c);
        // What it reconstructed, as numbers (a spreadsheet turns "13/16" into a date): empty when unknown.
        const CellCompleteness& k = c.completeness;
        out << "," << (c.state == CellState::Value ? std::to_string(c.n) : "") << "," << c.ok << "," << c.runs << ",";
        if (k.hasShare()) out << k.share;
        out << ",";
        if (k.expected > 0) out << k.registered_min;
        out << ",";
        if (k.expected > 0) out << k.expected;
        out << "," << (c.state == CellState::Value ? (c.ranked ? "yes" : "no") : "") << "," << field(c.ranked ? "" : c.unranked);
      }
      out << "\n";
    }
  }
  for (const RelativeTable& t : r.relative)
    for (std::size_t i = 0; i < t.datasets.size(); ++i) {
      out << "relative," << field(t.pipeline) << "," << field(t.datasets[i]);
      for (const RelativeCell& c : t.cells[i]) {
        out << ",";
        out << (c.value ? fixed(*c.value, 4) : (c.failed ? "FAILED" : "n/a"));
      }
      out << "," << (t.cells[i].empty() || t.cells[i][0].comparable ? "comparable" : field("not comparable: " + t.cells[i][0].reason)) << "\n";
    }
  return out.str();
}

}  // namespace bench
