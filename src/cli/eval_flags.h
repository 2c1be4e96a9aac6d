#pragma once
// The options of `bench eval`, shared by its two forms: two trajectory files (cmd_eval.cc, in the
// light `bench`) and a finished run folder (cmd_eval_run.cc, in bench-full: it needs the loaders).
#include "src/cli/args.h"
#include "src/core/evaluate.h"

#include <string>

namespace bench {
Args evalArgs(int argc, char** argv);
// The evaluation flags over `o` (the defaults, or the options a run was made with).
void applyEvalFlags(const Args& a, EvalOptions& o);
// The evaluation flags of `bench eval --help`, from the options' table.
std::string evalFlagsHelp();
// `bench eval --run DIR`: re-evaluating a run folder.
bool evalOfARun(int argc, char** argv);
}  // namespace bench
