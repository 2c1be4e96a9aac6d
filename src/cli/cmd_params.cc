// bench params [TYPE] [--markdown]: every option a config can give a pipeline (`params:`), a
// synthetic dataset (`synthetic:`) or the evaluation (`evaluation:`), with its default, range, unit and what it does, from the
// option tables the config is read with. docs/params.md is `bench params --markdown`.
#include <cstdio>

#include "datasets/synthetic/synthetic_options.h"
#include "pipelines/registry.h"
#include "src/cli/args.h"
#include "src/cli/commands.h"
#include "src/config/config.h"
#include "src/io/eval_options.h"

namespace bench {

std::string paramsMarkdown() {
  std::string s =
      "# Options\n\n"
      "Every option of every pipeline type (a config's `pipelines[].params:`), of the synthetic datasets\n"
      "(`datasets[].synthetic:`), of the executor (`executor:`) and of the evaluation (`evaluation:`, and the flags\n"
      "of `bench eval`), with its default, range and unit. Generated from the option tables the config\n"
      "is read and checked with: `bench params --markdown > docs/params.md` (a test fails when this file is stale);\n"
      "`bench params TYPE` prints one block on the terminal.\n";
  for (const std::string& t : pipelineTypes()) s += "\n## `type: " + t + "`\n\n" + optionsMarkdown(pipelineOptions(t));
  s += "\n## `synthetic:` (datasets of `type: synthetic`)\n\n" + optionsMarkdown(SyntheticOptions::table().describe(SyntheticOptions()));
  s += "\n## `executor:`\n\n" + optionsMarkdown(ExecutorSpec::table().describe(ExecutorSpec()));
  s += "\n## `executor.slurm:`\n\n" + optionsMarkdown(SlurmOptions::table().describe(SlurmOptions()));
  s += "\n## `evaluation:`\n\n"
       "`rpe.X` is `X` inside the `rpe:` block. Each option is also a flag of `bench eval` (named in its row).\n"
       "Checks across options (alignment_robust needs an alignment, say) follow the reading of each.\n\n" +
       optionsMarkdown(describeEvalOptions());
  return s;
}

int cmdParams(int argc, char** argv) {
  if (wantsHelp(argc, argv)) {
    std::printf(
        "bench params [TYPE] [--markdown]\n\n"
        "The options of a pipeline type (%s), of synthetic datasets (synthetic), of the evaluation\n"
        "(evaluation) or of the executor (executor, slurm): default, range, unit\n"
        "and what each does. Without TYPE: all of them. --markdown: as docs/params.md.\n",
        knownPipelineTypes().c_str());
    return 0;
  }
  const Args a(argc, argv, 2, {"markdown"}, {});
  if (a.positional().size() > 1) throw Error("usage: bench params [TYPE] [--markdown] (bench params --help)");
  if (a.positional().empty()) {
    if (a.flag("markdown")) {
      std::printf("%s", paramsMarkdown().c_str());
    } else {
      for (const std::string& t : pipelineTypes()) std::printf("type: %s\n%s\n", t.c_str(), optionsText(pipelineOptions(t)).c_str());
      std::printf("synthetic:\n%s\n", optionsText(SyntheticOptions::table().describe(SyntheticOptions())).c_str());
      std::printf("executor:\n%s\n", optionsText(ExecutorSpec::table().describe(ExecutorSpec())).c_str());
      std::printf("executor.slurm:\n%s\n", optionsText(SlurmOptions::table().describe(SlurmOptions())).c_str());
      std::printf("evaluation:\n%s", optionsText(describeEvalOptions()).c_str());
    }
    return 0;
  }
  const std::string type = a.positional()[0];
  const std::vector<OptionInfo> o = type == "synthetic"    ? SyntheticOptions::table().describe(SyntheticOptions())
                                    : type == "evaluation" ? describeEvalOptions()
                                    : type == "executor"   ? ExecutorSpec::table().describe(ExecutorSpec())
                                    : type == "slurm"      ? SlurmOptions::table().describe(SlurmOptions())
                                                           : pipelineOptions(type);
  std::printf("%s", (a.flag("markdown") ? optionsMarkdown(o) : optionsText(o)).c_str());
  return 0;
}

}  // namespace bench
