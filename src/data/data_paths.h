#pragma once
// The local dataset cache ($BENCH_DATA_DIR, default ~/.cache/slam-bench) and its mirror: where a
// catalogue entry's files and data are, and whether they are there. Filesystem only (the
// config reads it to resolve `source:`); fetching is src/data/fetch.h.
// Layout: ROOT/NAME/ the extracted dataset (+ .bench-fetch.json: where each file came from, its
// SHA-256, the extracted files and sizes), ROOT/_downloads/ the archives (and their recorded
// checksums), ROOT/_locks/, ROOT/_tmp/ (extractions in progress).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/data/catalog.h"

namespace bench {

struct DataStore {
  std::string root;
  // A mirror of the publishers' files (BENCH_DATA_MIRROR): a folder, a file:// or an http(s)://
  // base. An archive https://host/a/b.zip is looked for at MIRROR/host/a/b.zip, then MIRROR/b.zip;
  // a local mirror may also hold the dataset already extracted at MIRROR/<entry's mirror>.
  std::string mirror;
  static DataStore fromEnvironment();

  std::string entryDir(const CatalogEntry& e) const;      // ROOT/NAME
  std::string downloadPath(const CatalogFile& f) const;   // ROOT/_downloads/<hash>-<file name>
  std::string mirrorFolder(const CatalogEntry& e) const;  // the extracted copy in a local mirror, or ""
  std::vector<std::string> mirrorUrls(const CatalogFile& f) const;
};

enum class DataState { Missing, Partial, Fetched, Mirror };
const char* toString(DataState s);

struct DataStatus {
  DataState state = DataState::Missing;
  std::string path;     // the dataset's root folder (where a config's source: points)
  long long bytes = 0;  // on disk (fetched) or downloaded so far (partial)
};

DataStatus dataStatus(const DataStore& store, const CatalogEntry& e);
// Where the dataset's data is (or will be once fetched): its cache folder, or the mirror's copy.
std::string datasetPath(const DataStore& store, const CatalogEntry& e);

// The name of the metadata file in a fetched entry's folder, and its content (null when absent
// or unreadable: the entry is not fetched).
extern const char* const kFetchMeta;
nlohmann::json fetchMeta(const std::string& entry_dir);
// "b.zip" of "https://host/a/b.zip?x".
std::string urlFileName(const std::string& url);
// The dataset's root: the entry's folder inside its cache folder (no trailing slash).
std::string datasetRoot(const std::string& entry_dir, const std::string& folder);
// Bytes of the regular files under dir.
long long treeBytes(const std::string& dir);

}  // namespace bench
