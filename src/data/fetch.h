#pragma once
// What `bench data` does with the cache: fetch (download, verify, extract, atomically), verify,
// rm, pin.
#include <string>
#include <vector>

#include "src/data/catalog.h"
#include "src/data/data_paths.h"
#include "src/data/download.h"

namespace bench {

struct FetchOptions {
  DownloadOptions download;
  bool force = false;  // fetch again even when present
  // Retries and back-off from BENCH_DATA_RETRIES and BENCH_DATA_BACKOFF; a progress bar when
  // stderr is a terminal.
  static FetchOptions fromEnvironment();
};
// Downloads (or reuses) every file of the entry, checks the checksums (the catalogue's, else the
// one recorded at the first download), extracts into ROOT/_tmp and renames into place. Two
// fetches of one dataset wait for each other. Returns the dataset's path.
std::string fetchDataset(const DataStore& store, const CatalogEntry& e, const FetchOptions& o);

// What is wrong with a fetched dataset: archives whose checksum changed, extracted files that
// are missing or of another size. Empty: verified.
std::vector<std::string> verifyDataset(const DataStore& store, const CatalogEntry& e);

// Removes the extracted dataset and the archives no other fetched entry uses. Returns bytes freed.
long long removeDataset(const DataStore& store, const Catalog& c, const CatalogEntry& e);

// Writes the checksums and sizes recorded at download into the catalogue file (entries whose
// files are all pinned are left alone). Returns the number of files pinned.
int pinDataset(const DataStore& store, const Catalog& c, const CatalogEntry& e);

}  // namespace bench
