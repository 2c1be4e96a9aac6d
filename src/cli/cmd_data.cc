// bench data: the dataset catalogue and the local cache (list, fetch, verify, path, rm, pin).
#include <cstdio>
#include <cstdlib>

#include "src/cli/args.h"
#include "src/cli/commands.h"
#include "src/cli/help.h"
#include "src/config/config.h"
#include "src/config/config_sources.h"
#include "src/data/fetch.h"

namespace bench {
namespace {

FetchOptions fetchOptions(const Args& a) {
  FetchOptions o = FetchOptions::fromEnvironment();
  o.download.retries = static_cast<int>(a.integer("retries", o.download.retries, 0, 100));
  o.download.quiet = a.flag("quiet");
  o.force = a.flag("force");
  return o;
}

std::vector<const CatalogEntry*> selected(const Catalog& c, const DataStore& s, const std::vector<std::string>& names, bool fetched_only) {
  std::vector<const CatalogEntry*> out;
  for (std::size_t i = 1; i < names.size(); ++i) out.push_back(&c.at(names[i]));
  if (names.size() <= 1)
    for (const CatalogEntry& e : c.entries)
      if (!fetched_only || dataStatus(s, e).state == DataState::Fetched) out.push_back(&e);
  return out;
}

int list(const Catalog& c, const DataStore& s, bool remote) {
  std::printf("%-40s %-8s %10s  %-8s %s\n", "name", "loader", "size", "status", "path");
  int fetched = 0;
  for (const CatalogEntry& e : c.entries) {
    const DataStatus st = dataStatus(s, e);
    long long pinned = 0;
    bool all = true;
    for (const CatalogFile& f : e.files) {
      pinned += f.bytes;
      all = all && f.bytes > 0;
    }
    std::string size = all ? humanBytes(static_cast<double>(pinned)) : "?";
    if (!all && remote) {
      long long sum = 0;
      bool known = true;
      for (const CatalogFile& f : e.files) {
        const long long n = remoteSize(f.url);
        known = known && n >= 0;
        sum += n;
      }
      if (known) size = "~" + humanBytes(static_cast<double>(sum));
    }
    if (st.state == DataState::Fetched) {
      ++fetched;
      if (!all) size = humanBytes(static_cast<double>(st.bytes)) + "*";
    }
    std::string status = toString(st.state);
    if (st.state == DataState::Partial) status += " (" + humanBytes(static_cast<double>(st.bytes)) + ")";
    const bool here = st.state == DataState::Fetched || st.state == DataState::Mirror;
    std::printf("%-40s %-8s %10s  %-8s %s\n", e.name.c_str(), e.loader.c_str(), size.c_str(), status.c_str(), here ? st.path.c_str() : "");
  }
  std::printf(
      "\n%zu entries, %d fetched; cache %s%s\nsize: pinned in the catalogue; * extracted size on disk (not pinned); "
      "~ announced by the server; ? unknown until fetched or --remote\n",
      c.entries.size(), fetched, s.root.c_str(), s.mirror.empty() ? "" : ("; mirror " + s.mirror).c_str());
  return 0;
}

int info(const CatalogEntry& e, const DataStore& s) {
  const DataStatus st = dataStatus(s, e);
  std::printf("name:     %s\nloader:   %s\nstatus:   %s\npath:     %s\nlicence:  %s\ncitation: %s\n", e.name.c_str(), e.loader.c_str(),
              toString(st.state), st.path.c_str(), e.licence.c_str(), e.citation.c_str());
  if (!e.homepage.empty()) std::printf("homepage: %s\n", e.homepage.c_str());
  if (!e.note.empty()) std::printf("note:     %s\n", e.note.c_str());
  for (const CatalogFile& f : e.files)
    std::printf("file:     %s\n          sha256 %s%s\n", f.url.c_str(), f.sha256.empty() ? "not pinned" : f.sha256.c_str(),
                f.bytes ? (", " + std::to_string(f.bytes) + " bytes").c_str() : "");
  return 0;
}
}  // namespace

int cmdData(int argc, char** argv) {
  if (argc < 3 || wantsHelp(argc, argv)) {
    std::fputs(commandHelp("data").c_str(), stdout);
    return argc < 3 ? 2 : 0;
  }
  const std::string sub = argv[2];
  const Args a(argc, argv, 3, {"remote", "force", "quiet"}, {"config", "retries"});
  const Catalog& c = defaultCatalog();
  const DataStore s = DataStore::fromEnvironment();
  std::vector<std::string> names = {sub};
  for (const std::string& p : a.positional()) names.push_back(p);
  if (sub == "list") return list(c, s, a.flag("remote"));
  if (sub == "info" || sub == "path") {
    if (names.size() != 2) throw Error("bench data " + sub + " takes one NAME");
    const CatalogEntry& e = c.at(names[1]);
    if (sub == "info") return info(e, s);
    const DataStatus st = dataStatus(s, e);
    if (st.state != DataState::Fetched && st.state != DataState::Mirror) {
      std::fprintf(stderr, "bench data path: %s is not fetched (it would be at %s): bench data fetch %s\n", e.name.c_str(), st.path.c_str(),
                   e.name.c_str());
      return 1;
    }
    std::printf("%s\n", st.path.c_str());
    return 0;
  }
  if (sub == "fetch") {
    if (a.has("config")) {
      for (const std::string& src : configSources(loadConfig(a.text("config", "")))) names.push_back(src);
    }
    if (names.size() <= 1) throw Error("bench data fetch: name the datasets (bench data list), or --config CONFIG.yaml");
    const FetchOptions o = fetchOptions(a);
    for (std::size_t i = 1; i < names.size(); ++i) {
      fetchDataset(s, c.at(names[i]), o);
      const std::vector<std::string> problems = verifyDataset(s, c.at(names[i]));
      if (!problems.empty()) throw Error(names[i] + ": fetched but does not verify: " + problems.front());
    }
    return 0;
  }
  if (sub == "verify") {
    int bad = 0;
    const auto entries = selected(c, s, names, true);
    for (const CatalogEntry* e : entries) {
      if (dataStatus(s, *e).state == DataState::Mirror) {
        std::printf("%s: the mirror's copy, used in place (nothing recorded to verify it against)\n", e->name.c_str());
        continue;
      }
      const std::vector<std::string> problems = verifyDataset(s, *e);
      std::printf("%s: %s\n", e->name.c_str(), problems.empty() ? "verified" : "FAILED");
      for (const std::string& p : problems) std::printf("  %s\n", p.c_str());
      bad += !problems.empty();
    }
    if (entries.empty()) std::printf("nothing fetched in %s\n", s.root.c_str());
    return bad ? 1 : 0;
  }
  if (sub == "rm") {
    if (names.size() <= 1) throw Error("bench data rm: name the datasets to remove");
    for (const CatalogEntry* e : selected(c, s, names, false))
      std::printf("%s: removed (%s freed)\n", e->name.c_str(), humanBytes(static_cast<double>(removeDataset(s, c, *e))).c_str());
    return 0;
  }
  if (sub == "pin") {
    int n = 0;
    for (const CatalogEntry* e : selected(c, s, names, true)) {
      const Catalog now = loadCatalog(c.file);  // each pin rewrites the file: read its lines again
      const int k = pinDataset(s, now, now.at(e->name));
      if (k) std::printf("%s: pinned %d file(s) in %s\n", e->name.c_str(), k, c.file.c_str());
      n += k;
    }
    if (n == 0) std::printf("nothing to pin\n");
    return 0;
  }
  throw Error("bench data: unknown command '" + sub + "' (list, fetch, verify, path, info, rm, pin)");
}

}  // namespace bench
