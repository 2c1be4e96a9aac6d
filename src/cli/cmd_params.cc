// bench params [TYPE] [--markdown]: every option a config can give a pipeline (`params:`), a
// dataset entry, a synthetic dataset (`synthetic:`), the executor or the evaluation (`evaluation:`), with its default, range, unit and what it does,
// from the option tables the config is read with. docs/params.md is `bench params --markdown`.
#include <cstdio>
#include <functional>

#include "datasets/synthetic/synthetic_options.h"
#include "pipelines/pipeline_types.h"
#include "src/cli/args.h"
#include "src/cli/commands.h"
#include "src/cli/help.h"
#include "src/config/config.h"
#include "src/config/dataset_options.h"
#include "src/io/eval_options.h"

namespace bench {

namespace {

// One block of options: its name on the command line (`bench params NAME`), its heading in the
// docs and on the terminal, a note under the heading, and its rows.
struct Block {
  std::string name, markdown_heading, text_heading, note;
  std::function<std::vector<OptionInfo>()> options;
};

std::vector<Block> blocks() {
  std::vector<Block> b;
  for (const std::string& t : pipelineTypes()) b.push_back({t, "`type: " + t + "`", "type: " + t, "", [t] { return pipelineOptions(t); }});
  b.push_back({"dataset", "`datasets:` (each entry)", "dataset:",
               "Read in this order, so that a key may depend on those above it: `source:` gives the type and the path, a type\n"
               "needs `path:` unless it is castle or synthetic.",
               describeDatasetOptions});
  b.push_back({"synthetic", "`synthetic:` (datasets of `type: synthetic`)", "synthetic:", "",
               [] { return SyntheticOptions::table().describe(SyntheticOptions()); }});
  b.push_back({"executor", "`executor:`", "executor:", "", [] { return ExecutorSpec::table().describe(ExecutorSpec()); }});
  b.push_back({"slurm", "`executor.slurm:`", "executor.slurm:", "", [] { return SlurmOptions::table().describe(SlurmOptions()); }});
  b.push_back({"evaluation", "`evaluation:`", "evaluation:",
               "`rpe.X` is `X` inside the `rpe:` block. Each option is also a flag of `bench eval` (named in its row).\n"
               "Checks across options (alignment_robust needs an alignment, say) follow the reading of each.",
               describeEvalOptions});
  return b;
}

}  // namespace

std::string paramsMarkdown() {
  std::string s =
      "# Options\n\n"
      "Every option of every pipeline type (a config's `pipelines[].params:`), of a dataset entry (`datasets:`), of the\n"
      "synthetic datasets (`datasets[].synthetic:`), of the executor (`executor:`) and of the evaluation (`evaluation:`,\n"
      "and the flags of `bench eval`), with its default, range and unit. Generated from the option tables the config\n"
      "is read and checked with: `bench params --markdown > docs/params.md` (a test fails when this file is stale);\n"
      "`bench params TYPE` prints one block on the terminal.\n";
  for (const Block& b : blocks()) s += "\n## " + b.markdown_heading + "\n\n" + (b.note.empty() ? "" : b.note + "\n\n") + optionsMarkdown(b.options());
  return s;
}

int cmdParams(int argc, char** argv) {
  if (printHelp(argc, argv, "params", {{"pipeline_types", knownPipelineTypes()}})) return 0;
  const Args a(argc, argv, 2, {"markdown"}, {});
  if (a.positional().size() > 1) throw Error("usage: bench params [TYPE] [--markdown] (bench params --help)");
  if (a.positional().empty()) {
    if (a.flag("markdown")) {
      std::printf("%s", paramsMarkdown().c_str());
    } else {
      for (const Block& b : blocks()) std::printf("%s\n%s\n", b.text_heading.c_str(), optionsText(b.options()).c_str());
    }
    return 0;
  }
  const std::string type = a.positional()[0];
  for (const Block& b : blocks())
    if (b.name == type) {
      std::printf("%s", (a.flag("markdown") ? optionsMarkdown(b.options()) : optionsText(b.options())).c_str());
      return 0;
    }
  std::vector<std::string> others;
  for (const Block& b : blocks())
    if (!isKnownPipelineType(b.name)) others.push_back(b.name);
  throw Error("unknown pipeline type '" + type + "' (" + knownPipelineTypes() + "), nor one of the other blocks (" + joinNames(others) + ")");
}

}  // namespace bench
