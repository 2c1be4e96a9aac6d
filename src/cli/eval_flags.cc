#include "src/cli/eval_flags.h"

#include <set>
#include <stdexcept>
#include <string>

#include "src/io/eval_options.h"
#include "src/util/error.h"

namespace bench {

// The evaluation options' flags come from their table (src/io/eval_options.h): a boolean option
// is a switch, every other takes a value.
Args evalArgs(int argc, char** argv) {
  std::set<std::string> switches = {"json"};
  std::set<std::string> valued = {"gt", "est", "gt-format", "est-format", "gt-times", "est-times", "expected-frames", "run", "out"};
  for (const OptionInfo& e : evalOptionTable().describe(EvalOptions()))
    if (!e.flag.empty()) {
      (e.type == "boolean" ? switches : valued).insert(e.flag);
      if (e.type == "boolean") switches.insert("no-" + e.flag);  // a switch can be turned either way (some are on by default)
    }
  return Args(argc, argv, 2, switches, valued);
}

bool evalOfARun(int argc, char** argv) {
  for (int i = 2; i < argc; ++i)
    if (std::string(argv[i]) == "--run") return true;
  return false;
}

void applyEvalFlags(const Args& a, EvalOptions& o) {
  const OptionTable<EvalOptions>& table = evalOptionTable();
  for (const OptionInfo& e : table.describe(EvalOptions())) {
    if (e.flag.empty()) continue;
    if (e.type == "boolean" && a.flag(e.flag) && a.flag("no-" + e.flag))
      throw InputError({}, "", "--" + e.flag + " and --no-" + e.flag + " contradict each other");
    try {
      if (e.type == "boolean") {
        if (a.flag(e.flag)) table.set(o, e.key, true);
        if (a.flag("no-" + e.flag)) table.set(o, e.key, false);
      } else if (a.has(e.flag)) {
        table.set(o, e.key, flagValue(a.text(e.flag, "")));
      }
    } catch (const InputError& x) {
      throw InputError({}, "--" + e.flag, x.message());
    }
  }
}

std::string evalFlagsHelp() {
  constexpr std::size_t kColumn = 36, kWidth = 118;
  std::string s;
  for (const OptionInfo& e : evalOptionTable().describe(EvalOptions())) {
    if (e.flag.empty()) continue;
    std::string value = e.type == "choice" || e.type == "text" ? e.range : e.type == "list" ? "A,B,..." : "X";
    if (e.type == "list" && e.range.rfind("auto", 0) == 0) value = "auto|" + value;
    for (std::size_t at; (at = value.find(" | ")) != std::string::npos;) value.replace(at, 3, "|");
    std::string line = "  --" + e.flag + (e.type == "boolean" ? ", --no-" + e.flag : " " + value);
    line += line.size() < kColumn ? std::string(kColumn - line.size(), ' ') : "\n" + std::string(kColumn, ' ');
    const std::string doc =
        e.doc + (e.unit.empty() ? "" : " [" + e.unit + "]") +
        (e.type == "boolean" ? (e.default_value == "true" ? " (default on)" : " (default off)") : " (default " + e.default_value + ")");
    // The doc wrapped at word boundaries under its column.
    std::size_t col = line.size() - line.rfind('\n') - 1;
    for (std::size_t i = 0; i < doc.size();) {
      std::size_t j = doc.find(' ', i);
      if (j == std::string::npos) j = doc.size();
      if (col > kColumn && col + (j - i) > kWidth) {
        if (line.back() == ' ') line.pop_back();
        line += "\n" + std::string(kColumn, ' ');
        col = kColumn;
      }
      line += doc.substr(i, j - i) + (j < doc.size() ? " " : "");
      col += j - i + 1;
      i = j + 1;
    }
    if (line.back() == ' ') line.pop_back();
    s += line + "\n";
  }
  return s;
}

}  // namespace bench
