#include <sstream>

#include "src/report/report_writers.h"
#include "src/util/text.h"

namespace bench {
namespace {
const char* stateName(const ReportCell& c) {
  if (c.state == CellState::Failed) return "failed";
  if (c.state == CellState::Value) return c.diverged ? "diverged" : "ok";
  return c.state == CellState::NotMeasured ? "n/a" : "not run";
}
}  // namespace

std::string reportCsv(const ReportModel& r) {
  std::ostringstream out;
  for (const ReportTable& t : r.tables) {
    out << "\n# " << t.metric->heading() << "\ndataset";
    for (const auto& p : r.pipelines) out << "," << p << "," << p << "_std," << p << "_status";
    out << "\n";
    for (std::size_t i = 0; i < t.datasets.size(); ++i) {
      out << t.datasets[i];
      for (const ReportCell& c : t.cells[i]) {
        if (c.state == CellState::Value)
          out << "," << c.mean << "," << c.std;
        else
          out << ",,";  // no figure: empty, never zero
        out << "," << stateName(c);
      }
      out << "\n";
    }
  }
  for (const RelativeTable& t : r.relative)
    for (std::size_t i = 0; i < t.datasets.size(); ++i) {
      out << "relative," << t.pipeline << "," << t.datasets[i];
      for (const RelativeCell& c : t.cells[i]) {
        out << ",";
        out << (c.value ? fixed(*c.value, 4) : (c.failed ? "FAILED" : "n/a"));
      }
      out << "\n";
    }
  return out.str();
}

}  // namespace bench
