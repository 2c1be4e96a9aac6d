// bench bisect (#43) on a scratch git repository with a planted regression: an external
// pipeline whose error is a constant committed in the tree (offset.txt). Between the good and
// the bad commit a +0.3 % change (within the floor) and a +15 % one (the regression) were
// committed among commits that change nothing; bisect names the +15 % commit, measuring
// ceil(log2) of the candidates, without building anything (--build ""), and removes its
// worktrees. A bad end no worse than the good one is an error, never a guess.
#include <gtest/gtest.h>

#include <filesystem>

#include "src/util/subprocess.h"
#include "src/util/text.h"
#include "tests/test_cli.h"
#include "tests/test_data.h"
#include "tests/test_paths.h"

namespace bench {
namespace {
namespace fs = std::filesystem;

std::string git(const std::string& repo, const std::vector<std::string>& args) {
  std::vector<std::string> argv = {"git", "-C", repo, "-c", "user.name=t", "-c", "user.email=t@t", "-c", "commit.gpgsign=false"};
  argv.insert(argv.end(), args.begin(), args.end());
  const CommandOutput o = execCapture(argv);
  EXPECT_EQ(o.exit_code, 0) << o.err;
  return trim(o.out);
}

TEST(Bisect, FindsThePlantedRegressionWithoutBuilding) {
  const std::string d = scratchDir("bisect");
  const std::string data = generatedCorridorFolder("bisect-data", 12, 160, 120);
  const std::string repo = d + "/repo";
  fs::create_directories(repo);
  git(repo, {"init", "-q"});
  writeText(repo, "bench.yaml",
            "name: b\noutput: results\ntimeout: 600\ndatasets:\n  - name: tiny\n    type: tum\n    path: " + data +
                "\npipelines:\n  - name: p\n    type: external\n    params: {command: \"awk -v o=$(cat $BENCH_BISECT_TREE/offset.txt) "
                "'/^#/ {next} {$2 += (NR % 2 ? 1 : -1) * o; print}' " +
                data + "/groundtruth.txt > $BENCH_TRAJECTORY\"}\n  - name: other\n    type: external\n    params: {command: 'exit 1'}\n");
  std::vector<std::string> commits;
  auto commit = [&](const std::string& offset, const std::string& message) {
    if (!offset.empty()) writeText(repo, "offset.txt", offset + "\n");
    writeText(repo, "notes.txt", message + "\n");
    git(repo, {"add", "-A"});
    git(repo, {"commit", "-q", "-m", message});
    commits.push_back(git(repo, {"rev-parse", "HEAD"}));
  };
  commit("0.0200", "good: offset 0.0200");
  commit("", "notes 1");
  commit("0.02006", "offset 0.02006 (+0.3 %, within the floor)");
  commit("", "notes 2");
  commit("0.0230", "offset 0.0230 (+15 %)");
  commit("", "notes 3");
  commit("", "notes 4");
  const std::string work = d + "/work";
  const CliRun r = bench({"bisect", "--good", commits[0], "--bad", commits[6], "--config", repo + "/bench.yaml", "--cell", "tiny/p", "--repeats", "1",
                          "--build", "", "--bench", BENCH_EXE, "--repo", repo, "--work", work},
                         d + "/bisect.log");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("first bad commit: " + commits[4] + " offset 0.0230 (+15 %)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("6 commit(s) after the good one, 4 measured"), std::string::npos) << r.output;  // good, bad and 2 of the 5 between
  EXPECT_NE(r.output.find("within the floor"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("+15.0 %: beyond the floor"), std::string::npos) << r.output;
  // Its worktrees are gone, its runs and logs kept; the repository's own tree untouched.
  EXPECT_EQ(git(repo, {"worktree", "list"}).find("worktrees"), std::string::npos) << git(repo, {"worktree", "list"});
  EXPECT_TRUE(fs::exists(work + "/runs/bisect-" + commits[4].substr(0, 12) + "/runs/tiny/p/rep-0/metrics.json"));
  EXPECT_FALSE(fs::exists(work + "/runs/bisect-" + commits[4].substr(0, 12) + "/runs/tiny/other")) << "only the one cell runs";
  EXPECT_EQ(git(repo, {"status", "--porcelain"}), "");

  // Both ends at the same figure: nothing to bisect, said so.
  const CliRun same = bench({"bisect", "--good", commits[4], "--bad", commits[6], "--config", repo + "/bench.yaml", "--cell", "tiny/p", "--repeats",
                             "1", "--build", "", "--bench", BENCH_EXE, "--repo", repo, "--work", d + "/work2"},
                            d + "/same.log");
  EXPECT_EQ(same.code, 2) << same.output;
  EXPECT_NE(same.output.find("is not worse than --good"), std::string::npos) << same.output;
  // A cell the config does not have, and a work folder in use, are errors naming them.
  const CliRun cell = bench({"bisect", "--good", commits[0], "--bad", commits[6], "--config", repo + "/bench.yaml", "--cell", "tiny/q", "--build", "",
                             "--bench", BENCH_EXE, "--repo", repo, "--work", d + "/work3"},
                            d + "/cell.log");
  EXPECT_EQ(cell.code, 2);
  EXPECT_NE(cell.output.find("no pipeline 'q' (p, other)"), std::string::npos) << cell.output;
  const CliRun used = bench({"bisect", "--good", commits[0], "--bad", commits[6], "--config", repo + "/bench.yaml", "--cell", "tiny/p", "--build", "",
                             "--bench", BENCH_EXE, "--repo", repo, "--work", work},
                            d + "/used.log");
  EXPECT_NE(used.output.find("exists and is not empty"), std::string::npos) << used.output;
}

}  // namespace
}  // namespace bench
