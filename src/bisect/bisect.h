#pragma once
// bench bisect: the first commit between a good and a bad revision at which one cell's figure
// got worse beyond its noise (asv find, for accuracy as well as time). Each candidate is checked
// out in a git worktree, built (--build, default the project's own scripts/build.sh, ccache
// keeps it short), and the cell alone run with the candidate's own bench on a config cut down to
// that cell; the figure of its repeats is judged against the good revision's (docs/history.md,
// "bench bisect"). The worktrees are removed at the end; the runs are kept under the work folder.
#include <functional>
#include <string>
#include <vector>

#include "src/history/history_model.h"

namespace bench {

struct BisectOptions {
  std::string repo = ".";  // the git repository (its top level is found)
  std::string good, bad;   // revisions (anything git rev-parse takes)
  std::string config;      // a path inside the repository is read from each candidate's tree
  std::string dataset, pipeline;
  std::string metric = "ate_rmse";
  int repeats = 3;
  std::string build = "scripts/build.sh";  // run with /bin/sh in the worktree
  std::string bench;                       // the bench to run ("" : WORKTREE/build/bench)
  std::string work;                        // worktrees, runs and logs (must not exist yet or be empty)
  HistoryOptions tolerance;                // the floor (tol, abs_floor, time_tol, time_floor)
};

struct BisectStep {
  std::string revision, subject;
  std::vector<double> values;  // the figure of each successful repeat
  int repeats = 0, ok = 0;
  std::string failure;  // a failed repeat's reason
  bool bad = false;
  std::string why;  // "+15.0 % (z > 3.5)", "within the floor", "no repeat succeeded: ..."
};

struct BisectResult {
  BisectStep good, bad;           // the two ends as measured
  std::vector<BisectStep> steps;  // the candidates measured, in the order they were
  std::string first_bad;          // the first bad commit
  std::string first_bad_subject;
  int candidates = 0;  // commits between good (excluded) and bad (included)
};

// Whether `candidate`'s figure is worse than `reference`'s beyond both the floor tolerance and
// the noise: the medians' difference against 1.4826 x the MAD of both sets of repeats about
// their own medians (a modified z-score above 3.5; no spread: the floor alone). A candidate
// whose repeats all failed is bad. Numerics only.
bool worseBeyondNoise(const MetricDef& m, const std::vector<double>& reference, const BisectStep& candidate, const HistoryOptions& o,
                      std::string* why);

// `progress` gets a line per step. Errors (not a repository, no commits between, a build that
// fails, a bad end that is not worse than the good end) are bench::Error naming what to do.
BisectResult bisect(const BisectOptions& o, const std::function<void(const std::string&)>& progress);

std::string bisectText(const BisectOptions& o, const BisectResult& r);

}  // namespace bench
