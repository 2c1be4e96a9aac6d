#include "src/data/fetch.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "src/data/archive.h"
#include "src/data/sha256.h"
#include "src/io/atomic_file.h"
#include "src/io/json_file.h"
#include "src/io/folder_lock.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

std::string flat(const std::string& name) {
  std::string s = name;
  for (char& c : s)
    if (c == '/') c = '_';
  return s;
}

// The checksum recorded next to a download: "sha256 bytes".
std::pair<std::string, long long> recorded(const std::string& download) {
  std::ifstream in(download + ".sha256");
  std::string sha;
  long long bytes = 0;
  if (in >> sha >> bytes) return {sha, bytes};
  return {"", 0};
}

std::string nowIso() { return utcTimestamp(std::time(nullptr)); }

// Gets one file into the download cache, checked; returns {sha256, bytes, where it came from}.
json obtain(const DataStore& store, const CatalogEntry& e, const CatalogFile& f, const FetchOptions& o) {
  const std::string dest = store.downloadPath(f);
  const FolderLock lock((fs::path(store.root) / "_locks" / ("dl-" + fs::path(dest).filename().string())).string(), "downloading " + f.url, true);
  std::string from = "cache";
  if (o.force && fs::exists(dest)) {  // --force: the publisher's file again, never the cached copy
    std::error_code ec;
    for (const std::string& p : {dest, dest + ".sha256", dest + ".part"}) fs::remove(p, ec);
  }
  if (fs::exists(dest)) {
    const auto [sha, bytes] = recorded(dest);
    const std::string actual = sha.empty() || o.force ? sha256File(dest) : sha;
    if (!f.sha256.empty() && actual != f.sha256) {
      std::fprintf(stderr, "  %s: the cached %s does not match the catalogue's checksum: downloading it again\n", e.name.c_str(),
                   fs::path(dest).filename().c_str());
      fs::remove(dest);
      fs::remove(dest + ".sha256");
    } else {
      if (sha.empty()) writeFileAtomic(dest + ".sha256", actual + " " + std::to_string(fs::file_size(dest)) + "\n");
      return {{"url", f.url}, {"from", from}, {"sha256", actual}, {"bytes", static_cast<long long>(fs::file_size(dest))}};
    }
  }
  DownloadOptions d = o.download;
  d.label = e.name + " " + urlFileName(f.url);
  std::string problems;
  bool done = false;
  for (const std::string& u : store.mirrorUrls(f)) {
    try {
      download(u, dest, d);
      from = u;
      done = true;
      break;
    } catch (const NotFound& nf) {
      problems += std::string("; ") + nf.what();
    } catch (const Error& x) {  // a mirror that fails is passed over, never the end of the fetch
      if (!o.download.quiet) std::fprintf(stderr, "  %s: the mirror failed (%s); trying the next source\n", e.name.c_str(), x.what());
      problems += std::string("; ") + x.what();
    }
  }
  if (!done) {
    try {
      download(f.url, dest, d);
      from = f.url;
    } catch (const NotFound& nf) {
      throw Error(e.name + ": " + nf.what() + problems + " (the publisher may have moved it: see " + e.homepage + ")");
    }
  }
  const std::string sha = sha256File(dest);
  const long long bytes = static_cast<long long>(fs::file_size(dest));
  if (!f.sha256.empty() && sha != f.sha256) {
    fs::remove(dest);
    throw Error(e.name + ": checksum mismatch for " + f.url + " (from " + from + "): the catalogue pins sha256 " + f.sha256 + ", the " +
                "download has " + sha + " (" + std::to_string(bytes) + " bytes); the file was removed, nothing was extracted");
  }
  if (f.bytes > 0 && bytes != f.bytes) {
    fs::remove(dest);
    throw Error(e.name + ": " + f.url + " has " + std::to_string(bytes) + " bytes, the catalogue pins " + std::to_string(f.bytes) +
                "; the file was removed, nothing was extracted");
  }
  writeFileAtomic(dest + ".sha256", sha + " " + std::to_string(bytes) + "\n");
  if (f.sha256.empty() && !o.download.quiet)
    std::fprintf(stderr, "  %s: recorded sha256 %s of %s (the catalogue pins none; 'bench data pin %s' writes it there)\n", e.name.c_str(),
                 sha.c_str(), urlFileName(f.url).c_str(), e.name.c_str());
  return {{"url", f.url}, {"from", from}, {"sha256", sha}, {"bytes", bytes}};
}

json manifestOf(const std::string& dir) {
  json m = json::object();
  for (const auto& it : fs::recursive_directory_iterator(dir))
    if (it.is_regular_file() && it.path().filename() != kFetchMeta) m[fs::relative(it.path(), dir).string()] = it.file_size();
  return m;
}
}  // namespace

FetchOptions FetchOptions::fromEnvironment() {
  FetchOptions o;
  if (const char* r = std::getenv("BENCH_DATA_RETRIES"); r && *r) {
    long long v;
    if (!parseLong(r, v) || v < 0 || v > 100) throw Error("BENCH_DATA_RETRIES: a whole number in [0, 100], not '" + clip(r) + "'");
    o.download.retries = static_cast<int>(v);
  }
  if (const char* b = std::getenv("BENCH_DATA_BACKOFF"); b && *b) {
    double v;
    if (!parseDouble(b, v) || !(v >= 0 && v <= 600)) throw Error("BENCH_DATA_BACKOFF: seconds in [0, 600], not '" + clip(b) + "'");
    o.download.backoff_seconds = v;
  }
  // The slowest rate a download may keep up (bytes/s, over DownloadOptions::stall_seconds) and one
  // file's total time (seconds, all attempts): a trickling or endless server is cut.
  if (const char* r = std::getenv("BENCH_DATA_MIN_RATE"); r && *r) {
    long long v;
    if (!parseLong(r, v) || v < 1 || v > 1000000000) throw Error("BENCH_DATA_MIN_RATE: bytes per second, a whole number >= 1, not '" + clip(r) + "'");
    o.download.min_rate = static_cast<long>(v);
  }
  if (const char* t = std::getenv("BENCH_DATA_TIMEOUT"); t && *t) {
    long long v;
    if (!parseLong(t, v) || v < 1 || v > 31536000) throw Error("BENCH_DATA_TIMEOUT: seconds, a whole number >= 1, not '" + clip(t) + "'");
    o.download.max_seconds = static_cast<long>(v);
  }
  if (const char* st = std::getenv("BENCH_DATA_STALL"); st && *st) {
    long long v;
    if (!parseLong(st, v) || v < 1 || v > 86400) throw Error("BENCH_DATA_STALL: seconds, a whole number >= 1, not '" + clip(st) + "'");
    o.download.stall_seconds = static_cast<long>(v);
  }
  o.download.terminal = ::isatty(2);
  return o;
}

std::string fetchDataset(const DataStore& store, const CatalogEntry& e, const FetchOptions& o) {
  const std::string dir = store.entryDir(e);
  const FolderLock lock((fs::path(store.root) / "_locks" / flat(e.name)).string(), "fetching " + e.name, true);
  if (!o.force) {
    const DataStatus s = dataStatus(store, e);
    if (s.state == DataState::Fetched || s.state == DataState::Mirror) {
      if (!o.download.quiet)
        std::fprintf(stderr, "%s: %s at %s\n", e.name.c_str(), s.state == DataState::Fetched ? "present" : "the mirror's copy", s.path.c_str());
      return s.path;
    }
  }
  if (!o.download.quiet) std::fprintf(stderr, "%s: fetching %zu file(s)\n", e.name.c_str(), e.files.size());
  json files = json::array();
  for (const CatalogFile& f : e.files) files.push_back(obtain(store, e, f, o));
  const fs::path tmp = fs::path(store.root) / "_tmp" / (flat(e.name) + "." + std::to_string(::getpid()));
  std::error_code ec;
  fs::remove_all(tmp, ec);
  std::vector<std::string> skipped;
  try {
    std::size_t n = 0;
    for (std::size_t i = 0; i < e.files.size(); ++i) {
      const CatalogFile& f = e.files[i];
      const std::string archive = store.downloadPath(f);
      if (!f.archive) {
        fs::create_directories(tmp / e.folder);
        fs::copy_file(archive, tmp / e.folder / urlFileName(f.url));
        ++n;
        continue;
      }
      std::vector<std::string> prefixes = f.extract;
      if (prefixes.empty() && !e.folder.empty()) prefixes.push_back(e.folder + "/");
      const std::size_t k = extractArchive(archive, tmp.string(), prefixes, &skipped);
      if (k == 0)
        throw Error(e.name + ": " + urlFileName(f.url) + " has no file under " + (prefixes.empty() ? std::string("its root") : prefixes[0]) +
                    " (the publisher changed its layout? the catalogue's folder/extract need an update)");
      n += k;
    }
    if (e.nested) n += extractNestedZips(tmp.string(), &skipped);
    if (!skipped.empty() && !o.download.quiet) {
      std::string list;
      for (std::size_t k = 0; k < skipped.size() && k < 5; ++k) list += (k ? ", " : "") + skipped[k];
      std::fprintf(stderr, "  %s: %zu member(s) not extracted (links and devices are never written): %s%s\n", e.name.c_str(), skipped.size(),
                   list.c_str(), skipped.size() > 5 ? ", ..." : "");
    }
    if (!fs::is_directory(tmp / e.folder)) throw Error(e.name + ": the archive has no folder '" + e.folder + "' (the publisher changed its layout?)");
    const json meta = {{"name", e.name},      {"folder", e.folder}, {"loader", e.loader},
                       {"fetched", nowIso()}, {"files", files},     {"manifest", manifestOf(tmp.string())}};
    writeJsonFile((tmp / kFetchMeta).string(), meta, 1);
    if (fs::exists(dir)) fs::remove_all(dir);
    fs::create_directories(fs::path(dir).parent_path());
    fs::rename(tmp, dir);
    if (!o.download.quiet)
      std::fprintf(stderr, "%s: %zu files, %s, at %s\n", e.name.c_str(), n, humanBytes(static_cast<double>(treeBytes(dir))).c_str(),
                   datasetRoot(dir, e.folder).c_str());
  } catch (const std::exception& x) {
    fs::remove_all(tmp, ec);
    const std::string w = x.what();
    const auto* fe = dynamic_cast<const fs::filesystem_error*>(&x);
    const bool full = (fe && fe->code() == std::errc::no_space_on_device) || w.find("No space left") != std::string::npos ||
                      w.find("disk full") != std::string::npos;
    // An archive that did not extract (for another reason than the disk) is not kept for the next
    // fetch, nor pinned: unless the catalogue's checksum vouches for it, it may be an error page or
    // a mirror's garbage copy.
    if (!full)
      for (const CatalogFile& f : e.files)
        if (f.sha256.empty())
          for (const std::string& p : {store.downloadPath(f), store.downloadPath(f) + ".sha256"}) fs::remove(p, ec);
    if (full)
      throw Error(e.name + ": disk full while extracting into " + store.root + " (" + w + "); nothing was left half-extracted, the " +
                  "downloaded archives are kept: free some space and fetch again");
    if (fe || !dynamic_cast<const Error*>(&x)) throw Error(e.name + ": cannot extract (" + w + "); nothing was left half-extracted");
    throw;
  }
  return datasetRoot(dir, e.folder);
}

std::vector<std::string> verifyDataset(const DataStore& store, const CatalogEntry& e) {
  std::vector<std::string> problems;
  const std::string dir = store.entryDir(e);
  const json meta = fetchMeta(dir);
  if (!meta.is_object()) {
    if (!store.mirrorFolder(e).empty()) return {};  // a mirror's copy is the mirror's to keep
    return {"not fetched ('bench data fetch " + e.name + "')"};
  }
  for (std::size_t i = 0; i < e.files.size(); ++i) {
    const CatalogFile& f = e.files[i];
    std::string want = f.sha256;
    if (meta.contains("files") && i < meta["files"].size()) {
      const std::string got = meta["files"][i].value("sha256", "");
      if (!want.empty() && got != want) problems.push_back(f.url + ": fetched with sha256 " + got + ", the catalogue now pins " + want);
      if (want.empty()) want = got;
    }
    const std::string d = store.downloadPath(f);
    if (fs::exists(d)) {
      const std::string sha = sha256File(d);
      if (sha != want) problems.push_back(d + ": sha256 " + sha + ", expected " + want);
    }
  }
  const json manifest = meta.value("manifest", json::object());
  for (const auto& [rel, size] : manifest.items()) {
    const fs::path p = fs::path(dir) / rel;
    std::error_code ec;
    if (!fs::is_regular_file(p, ec))
      problems.push_back(p.string() + ": missing");
    else if (fs::file_size(p, ec) != size.get<std::uintmax_t>())
      problems.push_back(p.string() + ": " + std::to_string(fs::file_size(p, ec)) + " bytes, extracted with " +
                         std::to_string(size.get<long long>()));
  }
  return problems;
}

long long removeDataset(const DataStore& store, const Catalog& c, const CatalogEntry& e) {
  const FolderLock lock((fs::path(store.root) / "_locks" / flat(e.name)).string(), "removing " + e.name, true);
  long long freed = 0;
  const std::string dir = store.entryDir(e);
  if (fs::exists(dir)) {
    // Only what the fetch wrote (its manifest, and the metadata): anything else in the folder
    // (a user's file, a results folder put there) stays, and is named.
    const json meta = fetchMeta(dir);
    std::vector<std::string> kept;
    if (meta.is_object() && meta.contains("manifest") && meta["manifest"].is_object()) {
      for (auto it = meta["manifest"].begin(); it != meta["manifest"].end(); ++it) {
        const fs::path f = fs::path(dir) / it.key();
        std::error_code ec;
        if (!fs::is_regular_file(fs::symlink_status(f, ec))) continue;
        freed += static_cast<long long>(fs::file_size(f, ec));
        fs::remove(f, ec);
      }
      std::error_code ec;
      fs::remove(fs::path(dir) / kFetchMeta, ec);
    }
    // Folders left empty go, deepest first; a folder still holding something is kept.
    std::vector<fs::path> dirs;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
      if (it->is_directory(ec))
        dirs.push_back(it->path());
      else
        kept.push_back(fs::relative(it->path(), dir).string());
    std::sort(dirs.rbegin(), dirs.rend());
    for (const fs::path& d : dirs) fs::remove(d, ec);  // fails (and keeps it) when not empty
    fs::remove(dir, ec);
    if (!kept.empty())
      std::fprintf(stderr, "%s: kept %zu file(s) in %s that the cache did not write (e.g. %s)\n", e.name.c_str(), kept.size(), dir.c_str(),
                   clip(kept.front()).c_str());
  }
  for (const CatalogFile& f : e.files) {
    bool shared = false;  // another fetched entry keeps using this archive
    for (const CatalogEntry& o : c.entries)
      if (o.name != e.name && fetchMeta(store.entryDir(o)).is_object())
        for (const CatalogFile& g : o.files) shared = shared || g.url == f.url;
    if (shared) continue;
    const std::string d = store.downloadPath(f);
    for (const std::string& p : {d, d + ".part", d + ".sha256"}) {
      std::error_code ec;
      if (fs::exists(p, ec)) {
        freed += static_cast<long long>(fs::file_size(p, ec));
        fs::remove(p, ec);
      }
    }
  }
  return freed;
}

int pinDataset(const DataStore& store, const Catalog& c, const CatalogEntry& e) {
  const json meta = fetchMeta(store.entryDir(e));
  std::vector<std::pair<int, std::string>> inserts;  // after line (1-based), the text
  for (std::size_t i = 0; i < e.files.size(); ++i) {
    const CatalogFile& f = e.files[i];
    if (!f.sha256.empty()) continue;
    std::string sha;
    long long bytes = 0;
    // Only what a fetch downloaded and extracted: a download that did not extract pins nothing.
    if (meta.is_object() && i < meta.value("files", json::array()).size()) {
      sha = meta["files"][i].value("sha256", "");
      bytes = meta["files"][i].value("bytes", 0LL);
    }
    if (sha.empty())
      throw Error(e.name + ": nothing to pin for " + f.url + ": it was not fetched and extracted ('bench data fetch " + e.name + "' first)");
    const std::string indent(static_cast<std::size_t>(f.url_column), ' ');
    std::string text = indent + "sha256: " + sha + "\n";
    if (f.bytes == 0) text += indent + "bytes: " + std::to_string(bytes) + "\n";
    inserts.push_back({f.url_line, text});
  }
  if (inserts.empty()) return 0;
  // The catalogue as written, with the lines inserted after each url (bottom up).
  std::vector<std::string> lines;
  {
    std::string cur;
    for (char ch : c.text) {
      cur += ch;
      if (ch == '\n') {
        lines.push_back(cur);
        cur.clear();
      }
    }
    if (!cur.empty()) lines.push_back(cur + "\n");
  }
  std::sort(inserts.begin(), inserts.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (const auto& [line, text] : inserts) {
    if (line < 1 || line > static_cast<int>(lines.size())) throw Error(c.file + ": the catalogue changed since it was read");
    lines.insert(lines.begin() + line, text);
  }
  std::string out;
  for (const std::string& l : lines) out += l;
  parseCatalog(out, c.file);  // still a valid catalogue
  writeFileAtomic(c.file, out);
  return static_cast<int>(inserts.size());
}

}  // namespace bench
