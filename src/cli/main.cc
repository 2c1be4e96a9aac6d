// bench: the benchmark harness command line. Thin: each subcommand parses its arguments and
// calls the library.
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <stdexcept>
#include <string>

#include "build_info.h"
#include "src/cli/commands.h"
#include "src/util/error.h"
#include "src/util/text.h"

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
               "  synth OUT_DIR [options]                generate the synthetic corridor dataset\n"
               "  summary RESULTS_DIR                    rebuild the summary tables of a results folder\n"
               "  c2m --cloud C --mesh M [options]       cloud-to-mesh distances (CloudCompare's C2M)\n"
               "  compare BASELINE NEW [--tol-...]       regression gate between two results (exit 1 on regression)\n"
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
  try {
    if (cmd == "run") return bench::cmdRun(argc, argv);
    if (cmd == "eval") return bench::cmdEval(argc, argv);
    if (cmd == "synth") return bench::cmdSynth(argc, argv);
    if (cmd == "summary") return bench::cmdSummary(argc, argv);
    if (cmd == "c2m") return bench::cmdC2M(argc, argv);
    if (cmd == "compare") return bench::cmdCompare(argc, argv);
    if (cmd == "report") return bench::cmdReport(argc, argv);
    if (cmd == "model") return bench::cmdModel(argc, argv);
    if (cmd == "data") return bench::cmdData(argc, argv);
    if (cmd == "features-compare") return bench::cmdFeatures(argc, argv);
    if (cmd == "collect") return bench::cmdCollect(argc, argv);
    if (cmd == "_cell") return bench::cmdCell(argc, argv);
    if (cmd == "_task") return bench::cmdTask(argc, argv);
    if (cmd == "--version") {
      std::printf("bench %s (%s)\n", BENCH_VERSION, BENCH_GIT_REVISION);
      return 0;
    }
  } catch (const bench::Error& e) {
    std::fprintf(stderr, "bench %s: error: %s\n", cmd.c_str(), bench::clip(e.what(), 4000).c_str());
    return 2;
  } catch (const std::bad_alloc&) {
    // A library's own words ("std::bad_alloc", "vector::_M_default_append") never reach the user.
    std::fprintf(stderr, "bench %s: error: out of memory (an input larger than this machine can hold, or a corrupt size in one)\n",
                 cmd.c_str());
    return 2;
  } catch (const std::length_error&) {
    std::fprintf(stderr, "bench %s: error: an input declares a size too large to hold (corrupt file?)\n", cmd.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench %s: error: %s\n", cmd.c_str(), bench::clip(e.what(), 4000).c_str());
    return 2;
  }
  std::fprintf(stderr, "bench: unknown command '%s'\n\n", cmd.c_str());
  usage();
  return 2;
}
