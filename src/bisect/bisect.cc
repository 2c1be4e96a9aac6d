#include "src/bisect/bisect.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "src/core/noise_model.h"
#include "src/core/stats.h"
#include "src/io/atomic_file.h"
#include "src/io/json_file.h"
#include "src/results/metric_defs.h"
#include "src/util/error.h"
#include "src/util/subprocess.h"
#include "src/util/text.h"

namespace bench {
namespace {
namespace fs = std::filesystem;

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string git(const std::string& repo, const std::vector<std::string>& args, int* code = nullptr) {
  std::vector<std::string> argv = {"git", "-C", repo};
  argv.insert(argv.end(), args.begin(), args.end());
  const CommandOutput out = execCapture(argv);
  if (code) {
    *code = out.exit_code;
    return trim(out.out);
  }
  if (out.exit_code != 0) {
    std::string cmd = "git";
    for (const std::string& a : args) cmd += " " + a;
    throw Error(cmd + " in " + repo + " failed (exit " + std::to_string(out.exit_code) + "): " + clip(trim(out.err), 400));
  }
  return trim(out.out);
}

double medianOf(const std::vector<double>& v) { return percentile(v, 50); }

std::string figure(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.5g", v);
  return b;
}

// The config cut down to the one cell, its repeats and its output in the work folder.
std::string cutConfig(const std::string& file, const BisectOptions& o, const std::string& name, const std::string& output, const std::string& rev) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw Error(file + " (at " + rev + "): " + e.what());
  }
  auto pick = [&](const char* list, const std::string& wanted) {
    YAML::Node keep(YAML::NodeType::Sequence);
    std::vector<std::string> names;
    if (root[list] && root[list].IsSequence())
      for (const YAML::Node& n : root[list]) {
        const std::string nm = n.IsMap() && n["name"] ? n["name"].as<std::string>() : "";
        names.push_back(nm);
        if (nm == wanted) keep.push_back(n);
      }
    if (keep.size() != 1)
      throw Error(file + " at " + rev + ": no " + std::string(list).substr(0, std::string(list).size() - 1) + " '" + wanted + "' (" +
                  joinNames(names) + ")");
    root[list] = keep;
  };
  pick("datasets", o.dataset);
  pick("pipelines", o.pipeline);
  root["name"] = name;
  root["output"] = output;
  root["repeats"] = o.repeats;
  for (const char* other : {"sweeps", "sweep", "robustness"}) root.remove(other);  // of other cells
  YAML::Emitter e;
  e << root;
  return std::string(e.c_str()) + "\n";
}

}  // namespace

bool worseBeyondNoise(const MetricDef& m, const std::vector<double>& reference, const BisectStep& c, const HistoryOptions& o, std::string* why) {
  if (c.values.empty()) {
    if (why) *why = "no repeat succeeded" + (c.failure.empty() ? std::string() : ": " + clip(c.failure, 160));
    return true;
  }
  if (reference.empty()) throw Error("the good revision has no figure to compare with");
  const double ref = medianOf(reference), cur = medianOf(c.values);
  const double worse = m.higher_is_better ? ref - cur : cur - ref;
  std::vector<double> dev;
  for (double v : reference) dev.push_back(v - ref);
  for (double v : c.values) dev.push_back(v - cur);
  NoiseModel noise;
  noise.points = static_cast<int>(dev.size());
  noise.sigma = robustSigma(dev);
  const double z = noiseZ(worse, noise);
  const double floor = floorFor(m, ref, o);
  char b[200];
  const double rel = ref != 0 ? (cur - ref) / std::abs(ref) * 100 : 0;
  const bool bad = worse > floor && z > kNoiseZ;
  if (worse <= floor)
    std::snprintf(b, sizeof b, "%+.1f %%: within the floor (%s)", rel, figure(floor).c_str());
  else if (std::isinf(z))
    std::snprintf(b, sizeof b, "%+.1f %%: beyond the floor, and the repeats have no spread", rel);
  else
    std::snprintf(b, sizeof b, "%+.1f %%: beyond the floor, z %.1f %s 3.5", rel, z, bad ? ">" : "<=");
  if (why) *why = b;
  return bad;
}

BisectResult bisect(const BisectOptions& o, const std::function<void(const std::string&)>& progress) {
  const MetricDef* m = findMetric(o.metric);
  if (!m) throw Error("--metric: no figure '" + clip(o.metric) + "' (bench db query figures lists the keys)");
  if (o.repeats < 1) throw Error("--repeats must be at least 1");
  const std::string top = git(o.repo, {"rev-parse", "--show-toplevel"});
  const std::string good = git(top, {"rev-parse", "--verify", o.good + "^{commit}"});
  const std::string bad = git(top, {"rev-parse", "--verify", o.bad + "^{commit}"});
  int code = 0;
  git(top, {"merge-base", "--is-ancestor", good, bad}, &code);
  if (code != 0) throw Error("--good " + o.good + " is not an ancestor of --bad " + o.bad + ": nothing to bisect between them");
  const std::vector<std::string> revs = splitFields(git(top, {"rev-list", "--reverse", "--ancestry-path", good + ".." + bad}));
  if (revs.empty()) throw Error("no commits between " + o.good + " and " + o.bad);

  const fs::path work = fs::absolute(o.work).lexically_normal();
  if (fs::exists(work) && !fs::is_empty(work)) throw Error(work.string() + ": exists and is not empty (bench bisect --work takes a new folder)");
  fs::create_directories(work / "logs");
  const fs::path cfg = fs::absolute(o.config).lexically_normal();
  if (!fs::is_regular_file(cfg)) throw Error(o.config + ": no such config");
  const fs::path rel = cfg.lexically_relative(fs::path(top));
  const bool in_tree = !rel.empty() && *rel.begin() != "..";

  auto measure = [&](const std::string& rev, const char* role) {
    BisectStep s;
    s.revision = rev;
    s.subject = git(top, {"log", "-1", "--format=%s", rev});
    const std::string tag = rev.substr(0, 12);
    const fs::path tree = work / "worktrees" / tag;
    git(top, {"worktree", "add", "--detach", "--force", tree.string(), rev});
    struct Remove {
      std::string top, tree;
      ~Remove() { execCapture({"git", "-C", top, "worktree", "remove", "--force", tree}); }
    } remove{top, tree.string()};
    if (!o.build.empty()) {
      const std::string log = (work / "logs" / (tag + "-build.log")).string();
      if (runCommand({"/bin/sh", "-c", "cd " + quote(tree.string()) + " && " + o.build}, log) != 0)
        throw Error("the build failed at " + tag + " (" + s.subject + "): " + log + "\n" + tailOfFile(log, 15));
    }
    const std::string config_file = in_tree ? (tree / rel).string() : cfg.string();
    if (!fs::exists(config_file)) throw Error(config_file + ": the config is not in the tree at " + tag);
    const std::string name = "bisect-" + tag;
    const fs::path cut = work / "configs" / (name + ".yaml");
    fs::create_directories(cut.parent_path());
    writeFileAtomic(cut.string(), cutConfig(config_file, o, name, (work / "runs").string(), tag));
    const std::string exe = o.bench.empty() ? (tree / "build" / "bench").string() : o.bench;
    const std::string log = (work / "logs" / (tag + "-run.log")).string();
    const int rc = runCommand(
        {"/bin/sh", "-c",
         "cd " + quote(top) + " && BENCH_BISECT_TREE=" + quote(tree.string()) + " exec " + quote(exe) + " run --quiet " + quote(cut.string())},
        log);
    if (rc != 0 && rc != 1) throw Error("bench run failed at " + tag + " (exit " + std::to_string(rc) + "): " + log + "\n" + tailOfFile(log, 15));
    const fs::path cell = work / "runs" / name / "runs" / o.dataset / o.pipeline;
    for (int k = 0; k < o.repeats; ++k) {
      const fs::path f = cell / ("rep-" + std::to_string(k)) / "metrics.json";
      ++s.repeats;
      if (!fs::exists(f)) {
        s.failure = "no metrics.json in " + f.parent_path().string();
        continue;
      }
      const nlohmann::json j = readJsonFile(f.string());
      if (j.value("status", "") != "ok") {
        s.failure = j.value("error", std::string("failed"));
        continue;
      }
      ++s.ok;
      const nlohmann::json::json_pointer p(m->pointer);
      if (j.contains(p) && j.at(p).is_number()) s.values.push_back(j.at(p).get<double>());
    }
    std::string line = std::string("[") + role + "] " + tag + " " + clip(s.subject, 60) + ": " + m->key + " ";
    if (s.values.empty())
      line += "FAILED (" + std::to_string(s.ok) + "/" + std::to_string(s.repeats) + ")" + (s.failure.empty() ? "" : ": " + clip(s.failure, 120));
    else
      line += figure(medianOf(s.values)) + " (median of " + std::to_string(s.values.size()) + "/" + std::to_string(s.repeats) + ")";
    progress(line);
    return s;
  };

  BisectResult r;
  r.candidates = static_cast<int>(revs.size());
  r.good = measure(good, "good");
  if (r.good.values.empty()) throw Error("the good revision " + o.good + " has no " + m->key + ": " + r.good.failure);
  r.bad = measure(bad, "bad");
  r.bad.bad = worseBeyondNoise(*m, r.good.values, r.bad, o.tolerance, &r.bad.why);
  if (!r.bad.bad)
    throw Error("--bad " + o.bad + " is not worse than --good " + o.good + " beyond the floor and the noise (" + r.bad.why + "): nothing to bisect");
  long lo = -1, hi = static_cast<long>(revs.size()) - 1;  // revs[hi] is bad; before lo+1 all good
  while (hi - lo > 1) {
    const long mid = (lo + hi) / 2;
    BisectStep s = measure(revs[static_cast<std::size_t>(mid)], "test");
    s.bad = worseBeyondNoise(*m, r.good.values, s, o.tolerance, &s.why);
    progress("       " + std::string(s.bad ? "bad" : "good") + ": " + s.why);
    r.steps.push_back(s);
    (s.bad ? hi : lo) = mid;
  }
  r.first_bad = revs[static_cast<std::size_t>(hi)];
  r.first_bad_subject = git(top, {"log", "-1", "--format=%s", r.first_bad});
  execCapture({"git", "-C", top, "worktree", "prune"});
  return r;
}

std::string bisectText(const BisectOptions& o, const BisectResult& r) {
  const BisectStep* first = r.first_bad == r.bad.revision ? &r.bad : nullptr;
  for (const BisectStep& s : r.steps)
    if (s.revision == r.first_bad) first = &s;
  std::string t = "first bad commit: " + r.first_bad + " " + r.first_bad_subject + "\n";
  t += "  cell " + o.dataset + "/" + o.pipeline + ", " + o.metric + ", " + std::to_string(o.repeats) + " repeat(s) per revision, " +
       std::to_string(r.candidates) + " commit(s) after the good one, " + std::to_string(r.steps.size() + 2) + " measured\n";
  t += "  good " + r.good.revision.substr(0, 12) + ": " + figure(medianOf(r.good.values)) + "\n";
  if (first) {
    t += "  " + first->revision.substr(0, 12) + ": " +
         (first->values.empty() ? std::string("FAILED: ") + first->failure : figure(medianOf(first->values))) + " (" + first->why + ")\n";
  }
  return t;
}

}  // namespace bench
