#include <algorithm>
#include <cstdio>
#include <cstring>
#include <set>

#include "datasets/synthetic/generator.h"
#include "src/cli/args.h"
#include "src/cli/commands.h"
#include "src/cli/help.h"

namespace bench {
namespace {
std::string flagOf(std::string key) {
  std::replace(key.begin(), key.end(), '_', '-');
  return key;
}
}  // namespace

int cmdSynth(int argc, char** argv) {
  const OptionTable<SyntheticOptions>& table = SyntheticOptions::table();
  if (wantsHelp(argc, argv)) {
    std::vector<OptionInfo> options = table.describe(SyntheticOptions());
    for (OptionInfo& o : options) o.key = "--" + flagOf(o.key);
    std::fputs(commandHelp("synth", {{"synthetic_options", optionsText(options)}}).c_str(), stdout);
    return 0;
  }
  std::set<std::string> flags;
  for (const std::string& k : table.keys()) flags.insert(flagOf(k));
  const Args a(argc, argv, 2, {}, flags);
  if (a.positional().size() != 1) throw Error("usage: bench synth OUT_DIR [options] (bench synth --help)");
  // The flags as the config block they stand for: numbers where they parse as JSON, text otherwise.
  nlohmann::json block = nlohmann::json::object();
  for (const std::string& k : table.keys()) {
    if (!a.has(flagOf(k))) continue;
    const std::string v = a.text(flagOf(k), "");
    const nlohmann::json parsed = nlohmann::json::parse(v, nullptr, false);
    block[k] = parsed.is_discarded() || parsed.is_structured() ? nlohmann::json(v) : parsed;
  }
  Params p(block, "bench synth");
  const SyntheticOptions o = SyntheticOptions::read(p);
  p.finish();
  generateSynthetic(a.positional()[0], o);
  std::fprintf(stderr, "wrote %d frames of the %s to %s\n", o.frames, o.scene.c_str(), a.positional()[0].c_str());
  return 0;
}

}  // namespace bench
