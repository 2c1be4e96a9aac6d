#pragma once
// The dataset catalogue (datasets/catalog.yaml): one entry per downloadable sequence, with its
// loader type, the official URL(s) of its archive(s), checksums where pinned, the folder inside
// the archive, licence and citation. Parsed and checked once; errors name file:line.
#include <string>
#include <vector>

namespace bench {

struct CatalogFile {
  std::string url;
  std::string sha256;   // pinned (lower-case hex); empty: recorded at the first download
  long long bytes = 0;  // pinned size; 0: unknown until downloaded
  // Archive members to extract (path prefixes); empty: the entry's folder (or everything).
  std::vector<std::string> extract;
  bool archive = true;               // false: a plain file, copied into the entry's folder as its own name
  int url_line = 0, url_column = 0;  // where `url:` is in the catalogue (1-based), for `pin`
};

struct CatalogEntry {
  std::string name;    // e.g. tum/fr1_xyz
  std::string loader;  // a dataset type (datasets/dataset_types.h)
  std::string folder;  // the dataset's root inside the extracted tree ("" = the tree itself)
  std::string licence, citation, homepage, note;
  std::string mirror;   // the dataset already extracted in a local mirror, relative to it
  bool nested = false;  // zip archives inside the extracted folder are extracted in place
  std::vector<CatalogFile> files;
  int line = 0;
  bool pinned() const;  // every file has a checksum in the catalogue
};

struct Catalog {
  std::string file;  // where it was read from
  std::string text;  // as written (its hash keys CI caches)
  std::vector<CatalogEntry> entries;
  const CatalogEntry* find(const std::string& name) const;
  // The entry, or an error naming the nearest names ("did you mean ...").
  const CatalogEntry& at(const std::string& name) const;
  // Up to n names nearest to `name` (edit distance; prefix matches first).
  std::vector<std::string> nearest(const std::string& name, std::size_t n = 3) const;
};

Catalog parseCatalog(const std::string& yaml_text, const std::string& file);
Catalog loadCatalog(const std::string& path);
// $BENCH_CATALOG, else the repository's datasets/catalog.yaml.
std::string defaultCatalogPath();
// The default catalogue, read once per process.
const Catalog& defaultCatalog();

}  // namespace bench
