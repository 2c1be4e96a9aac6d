#include "src/data/data_paths.h"

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "src/core/enum_names.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

// "host/a/b.zip" of "https://host/a/b.zip".
std::string hostAndPath(const std::string& url) {
  const std::size_t s = url.find("://");
  std::string rest = s == std::string::npos ? url : url.substr(s + 3);
  return rest.substr(0, rest.find_first_of("?#"));
}

bool isRemote(const std::string& base) { return startsWith(base, "http://") || startsWith(base, "https://"); }
std::string localMirror(const std::string& m) {
  if (startsWith(m, "file://")) return m.substr(7);
  return isRemote(m) ? std::string() : m;
}
}  // namespace

const char* const kFetchMeta = ".bench-fetch.json";

std::string datasetRoot(const std::string& entry_dir, const std::string& folder) {
  std::string p = (fs::path(entry_dir) / folder).lexically_normal().string();
  while (p.size() > 1 && p.back() == '/') p.pop_back();
  return p;
}

std::string urlFileName(const std::string& url) {
  std::string u = url.substr(0, url.find_first_of("?#"));
  const std::size_t slash = u.find_last_of('/');
  std::string b = slash == std::string::npos ? u : u.substr(slash + 1);
  return b.empty() ? "download" : b;
}

nlohmann::json fetchMeta(const std::string& dir) {
  const fs::path p = fs::path(dir) / kFetchMeta;
  if (!fs::exists(p)) return nullptr;
  try {
    return json::parse(readFile(p.string()));
  } catch (const std::exception&) {
    return nullptr;
  }
}

long long treeBytes(const std::string& dir) {
  long long n = 0;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); it != fs::recursive_directory_iterator(); it.increment(ec))
    if (it->is_regular_file(ec)) n += static_cast<long long>(it->file_size(ec));
  return n;
}

const char* toString(DataState s) {
  static const EnumName<DataState> names[] = {
      {DataState::Missing, "missing"}, {DataState::Partial, "partial"}, {DataState::Fetched, "fetched"}, {DataState::Mirror, "mirror"}};
  return enumName(names, s);
}

DataStore DataStore::fromEnvironment() {
  DataStore s;
  if (const char* d = std::getenv("BENCH_DATA_DIR"); d && *d) {
    s.root = d;
  } else {
    const char* xdg = std::getenv("XDG_CACHE_HOME");
    const char* home = std::getenv("HOME");
    if (xdg && *xdg)
      s.root = (fs::path(xdg) / "slam-bench").string();
    else if (home && *home)
      s.root = (fs::path(home) / ".cache" / "slam-bench").string();
    else
      throw Error("no place for the dataset cache: set BENCH_DATA_DIR (HOME is not set)");
  }
  s.root = fs::absolute(s.root).lexically_normal().string();
  if (const char* m = std::getenv("BENCH_DATA_MIRROR"); m && *m) s.mirror = m;
  return s;
}

std::string DataStore::entryDir(const CatalogEntry& e) const { return (fs::path(root) / e.name).string(); }

std::string DataStore::downloadPath(const CatalogFile& f) const {
  return (fs::path(root) / "_downloads" / (hashText(f.url).substr(0, 10) + "-" + urlFileName(f.url))).string();
}

std::string DataStore::mirrorFolder(const CatalogEntry& e) const {
  const std::string m = localMirror(mirror);
  if (m.empty() || e.mirror.empty()) return "";
  const fs::path p = fs::path(m) / e.mirror;
  return fs::is_directory(p) ? fs::absolute(p).lexically_normal().string() : "";
}

std::vector<std::string> DataStore::mirrorUrls(const CatalogFile& f) const {
  if (mirror.empty()) return {};
  std::vector<std::string> out;
  if (isRemote(mirror)) {
    std::string base = mirror;
    while (endsWith(base, "/")) base.pop_back();
    out.push_back(base + "/" + hostAndPath(f.url));
    out.push_back(base + "/" + urlFileName(f.url));
  } else {
    const fs::path m = fs::absolute(localMirror(mirror));
    for (const fs::path& p : {m / hostAndPath(f.url), m / urlFileName(f.url)})
      if (fs::is_regular_file(p)) out.push_back("file://" + p.lexically_normal().string());
  }
  return out;
}

DataStatus dataStatus(const DataStore& store, const CatalogEntry& e) {
  DataStatus s;
  const std::string dir = store.entryDir(e);
  if (fetchMeta(dir).is_object()) {
    s.state = DataState::Fetched;
    s.path = datasetRoot(dir, e.folder);
    s.bytes = treeBytes(dir);
    return s;
  }
  if (const std::string m = store.mirrorFolder(e); !m.empty()) {
    s.state = DataState::Mirror;
    s.path = m;
    return s;
  }
  for (const CatalogFile& f : e.files) {
    const std::string d = store.downloadPath(f);
    std::error_code ec;
    if (fs::exists(d + ".part", ec)) {
      s.state = DataState::Partial;
      s.bytes += static_cast<long long>(fs::file_size(d + ".part", ec));
    } else if (fs::exists(d, ec)) {
      s.state = DataState::Partial;
      s.bytes += static_cast<long long>(fs::file_size(d, ec));
    }
  }
  s.path = datasetRoot(dir, e.folder);
  return s;
}

std::string datasetPath(const DataStore& store, const CatalogEntry& e) { return dataStatus(store, e).path; }

}  // namespace bench
