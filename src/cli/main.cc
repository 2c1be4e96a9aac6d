// bench-full: every bench command, with the pipelines' libraries (OpenCV, Ceres, PCL, ViSP)
// linked. Users call `bench` (main_lean.cc), which runs the light commands itself and hands the
// others to this executable. Thin: each subcommand parses its arguments and calls the library.
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>

#include "build_info.h"
#include "build_revision.h"
#include "src/cli/commands.h"
#include "src/cli/eval_flags.h"
#include "src/cli/run_command.h"

namespace {
void usage() {
  std::fprintf(stderr,
               "bench %s (%s) - offline SfM/SLAM benchmark harness\n\n"
               "usage: bench COMMAND [options]\n\n"
               "  run CONFIG.yaml [--resume] [--jobs N]  run every pipeline on every dataset, evaluate, write tables\n"
               "      [--fetch]                          ... fetching the datasets it names by catalogue entry first\n"
               "      [--executor local|slurm] [--dry-run]  ... here, or as one SLURM array job (dry run: print the script)\n"
               "  data list|fetch|verify|path|rm|pin    the public datasets by name: download, verify, cache\n"
               "  collect RUN_DIR                        merge a SLURM run's tasks (failures with SLURM's reason), write tables\n"
               "  eval --gt FILE --est FILE [options]    evaluate one trajectory against ground truth\n"
               "  synth OUT_DIR [options]                generate a synthetic dataset (the corridor, the courtyard)\n"
               "  params [TYPE] [--markdown]             every option of a pipeline type or of synthetic data: default, range, doc\n"
               "  summary RESULTS_DIR                    rebuild the summary tables of a results folder\n"
               "  c2m --cloud C --mesh M [options]       cloud-to-mesh distances (CloudCompare's C2M)\n"
               "  compare BASELINE NEW [--tol-...]       regression gate between two results (exit 1 on regression)\n"
               "  db import|query|info                   the results database: every run over sessions and commits\n"
               "  history [--cell D/P] [--html FILE]     each cell's figure over its sessions: steps, and what changed at each\n"
               "  bisect --good R --bad R --config C --cell D/P   the first commit at which a cell got worse beyond its noise\n"
               "  report RESULTS_DIR [--format ...]      the paper's tables (md, csv, latex, json), relative table, Wilcoxon\n"
               "  model tin2poly IN OUT.cao              triangulated model to polygon faces (ViSP CAO / WRL)\n"
               "  features-compare --type T --path P     in-house SURF against OpenCV SIFT on image pairs\n\n"
               "'bench COMMAND --help' describes a command's options.\n",
               BENCH_VERSION, BENCH_GIT_REVISION);
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    usage();
    return argc < 2 ? 2 : 0;
  }
  const std::string cmd = argv[1];
  const std::pair<const char*, bench::CommandFunction> commands[] = {{"run", bench::cmdRun},         {"eval", bench::cmdEval},
                                                                     {"synth", bench::cmdSynth},     {"summary", bench::cmdSummary},
                                                                     {"c2m", bench::cmdC2M},         {"compare", bench::cmdCompare},
                                                                     {"report", bench::cmdReport},   {"model", bench::cmdModel},
                                                                     {"data", bench::cmdData},       {"features-compare", bench::cmdFeatures},
                                                                     {"collect", bench::cmdCollect}, {"params", bench::cmdParams},
                                                                     {"db", bench::cmdDb},           {"history", bench::cmdHistory},
                                                                     {"bisect", bench::cmdBisect},   {"_cell", bench::cmdCell},
                                                                     {"_task", bench::cmdTask}};
  for (const auto& [name, fn] : commands)
    if (cmd == name) return bench::runCommand(name, cmd == "eval" && bench::evalOfARun(argc, argv) ? bench::cmdEvalRun : fn, argc, argv);
  if (cmd == "--version") {
    std::printf("bench %s (%s)\n", BENCH_VERSION, BENCH_GIT_REVISION);
    return 0;
  }
  std::fprintf(stderr, "bench: unknown command '%s'\n\n", cmd.c_str());
  usage();
  return 2;
}
