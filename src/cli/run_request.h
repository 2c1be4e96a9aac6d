#pragma once
// `bench run`'s command line and config, read the same way by both executables: bench itself
// answers a dry run that fetches nothing (planning reads no pixels and makes no pipeline), and
// hands every other `bench run` to bench-full, which runs the matrix.
#include <string>

#include "src/cli/args.h"
#include "src/config/config.h"
#include "src/runner/run_options.h"

namespace bench {

struct RunRequest {
  Args args;
  RunConfig cfg;  // its sources' paths not yet set (config_sources.h: useSources)
  RunOptions opt;
};
// Throws naming the argument or the config's file:line:key.
RunRequest readRunRequest(int argc, char** argv);

// True when the command line is `bench run ... --dry-run` without --fetch.
bool isPlainDryRun(int argc, char** argv);

// The dry run's text on stdout (src/runner/dry_run.h); exit code 0.
int printDryRun(const RunConfig& cfg, const RunOptions& opt);

// `bench run --dry-run` in bench: help, the request, the sources where they are, the plan.
int cmdRunDry(int argc, char** argv);

}  // namespace bench
