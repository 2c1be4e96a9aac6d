#include "src/data/catalog.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <set>

#include "datasets/dataset_types.h"
#include "src/io/yaml_reader.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace {

std::vector<std::string> splitPath(const std::string& s) {
  std::vector<std::string> out(1);
  for (char c : s) {
    if (c == '/')
      out.emplace_back();
    else
      out.back() += c;
  }
  return out;
}

bool safeEntryName(const std::string& s) {
  if (s.empty() || s.size() > 120 || s.front() == '/' || s.back() == '/') return false;
  for (unsigned char c : s)
    if (!std::isalnum(c) && c != '_' && c != '.' && c != '-' && c != '/' && c != '+') return false;
  for (const std::string& part : splitPath(s))
    if (part.empty() || part == "." || part == ".." || part.front() == '_') return false;  // "_..." is the cache's own
  return true;
}

// A relative path without ".." (a folder inside an archive, a mirror folder).
bool safeRelative(const std::string& s) {
  if (s.empty()) return true;
  if (s.front() == '/') return false;
  for (const std::string& part : splitPath(s))
    if (part == "..") return false;
  return s.find('\\') == std::string::npos;
}

bool isHex64(const std::string& s) {
  return s.size() == 64 && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c) || (c >= 'a' && c <= 'f'); });
}

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (std::tolower(a[i - 1]) == std::tolower(b[j - 1]) ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

CatalogFile parseFile(const YamlReader& r, const std::string& url_key) {
  CatalogFile f;
  f.url = r.requiredText(url_key);
  if (!startsWith(f.url, "https://") && !startsWith(f.url, "http://") && !startsWith(f.url, "file://"))
    r.fail(url_key, "must be an http://, https:// or file:// URL");
  const YAML::Mark m = r.mark(url_key);
  f.url_line = m.line + 1;
  f.url_column = m.column;
  f.sha256 = r.text("sha256", "");
  if (!f.sha256.empty() && !isHex64(f.sha256)) r.fail("sha256", "must be 64 lower-case hexadecimal digits");
  f.bytes = r.integer("bytes", 0, 0, 1LL << 50);
  if (r.has("extract")) {
    f.extract = r.texts("extract");
    for (const std::string& e : f.extract)
      if (e.empty() || !safeRelative(e)) r.fail("extract", "members are relative paths without '..'");
  }
  f.archive = r.boolean("archive", true);
  return f;
}

CatalogEntry parseEntry(const YamlReader& r, const YamlReader& group) {
  r.allowKeys({"name", "loader", "url", "sha256", "bytes", "extract", "archive", "files", "folder", "nested", "mirror", "note", "licence", "citation",
               "homepage"});
  CatalogEntry e;
  e.line = r.mark("").line + 1;
  e.name = r.requiredText("name");
  if (!safeEntryName(e.name)) r.fail("name", "'" + clip(e.name) + "': letters, digits, _ . - + and / between parts");
  e.loader = r.text("loader", group.text("loader", ""));
  if (e.loader.empty()) r.fail("loader", "is required (in the entry or its group)");
  if (!isKnownDatasetType(e.loader) || e.loader == "synthetic" || e.loader == "castle")
    r.fail("loader", "unknown loader '" + e.loader + "' (" + knownDatasetTypes() + ")");
  e.folder = r.text("folder", "");
  if (!safeRelative(e.folder)) r.fail("folder", "must be a relative path without '..'");
  e.mirror = r.text("mirror", "");
  if (!safeRelative(e.mirror)) r.fail("mirror", "must be a relative path without '..'");
  e.nested = r.boolean("nested", false);
  e.note = r.text("note", "");
  e.licence = r.text("licence", group.text("licence", ""));
  e.citation = r.text("citation", group.text("citation", ""));
  e.homepage = r.text("homepage", group.text("homepage", ""));
  if (e.licence.empty()) r.fail("licence", "is required (in the entry or its group)");
  if (e.citation.empty()) r.fail("citation", "is required (in the entry or its group)");
  if (r.has("url") == r.has("files")) r.fail("url", "give either url (one archive) or files (a list of them)");
  if (r.has("url")) {
    e.files.push_back(parseFile(r, "url"));
  } else {
    for (const char* k : {"sha256", "bytes", "extract", "archive"})
      if (r.has(k)) r.fail(k, "belongs to each of the entry's files");
    const YamlReader fs = r.child("files");
    if (!fs.isSequence() || fs.size() == 0) r.fail("files", "must be a list of {url, sha256, bytes, extract, archive}");
    for (std::size_t i = 0; i < fs.size(); ++i) {
      const YamlReader fr = fs.item(i);
      fr.allowKeys({"url", "sha256", "bytes", "extract", "archive"});
      e.files.push_back(parseFile(fr, "url"));
    }
  }
  return e;
}

}  // namespace

bool CatalogEntry::pinned() const {
  return std::all_of(files.begin(), files.end(), [](const CatalogFile& f) { return !f.sha256.empty(); });
}

const CatalogEntry* Catalog::find(const std::string& name) const {
  for (const CatalogEntry& e : entries)
    if (e.name == name) return &e;
  return nullptr;
}

const CatalogEntry& Catalog::at(const std::string& name) const {
  if (const CatalogEntry* e = find(name)) return *e;
  std::string msg = "unknown dataset '" + clip(name) + "' (not in the catalogue " + file + ")";
  const std::vector<std::string> near = nearest(name);
  if (!near.empty()) {
    msg += "; did you mean ";
    for (std::size_t i = 0; i < near.size(); ++i) msg += (i ? ", " : "") + near[i];
  }
  throw Error(msg + "? ('bench data list' shows them all)");
}

std::vector<std::string> Catalog::nearest(const std::string& name, std::size_t n) const {
  std::vector<std::pair<std::size_t, std::string>> scored;
  for (const CatalogEntry& e : entries) {
    // The part after the group counts as much as the whole name: "fr1_xyz" finds tum/fr1_xyz.
    const std::string tail = e.name.substr(e.name.find('/') + 1);
    std::size_t d = std::min(editDistance(name, e.name), editDistance(name, tail));
    if (startsWith(e.name, name) || startsWith(tail, name)) d = 0;
    scored.push_back({d, e.name});
  }
  std::stable_sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> out;
  const std::size_t limit = std::max<std::size_t>(3, name.size() / 2);
  for (const auto& s : scored)
    if (out.size() < n && s.first <= limit) out.push_back(s.second);
  return out;
}

Catalog parseCatalog(const std::string& yaml_text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw fileError(file, e.mark.line + 1, "not valid YAML: " + e.msg);
  }
  checkYamlDocument(root, file);
  if (!root.IsMap()) throw fileError(file, 1, "a catalogue is a mapping with version and groups");
  const YamlReader r(root, file, "");
  r.allowKeys({"version", "groups"});
  if (r.integer("version", 1, 1, 1) != 1) r.fail("version", "must be 1");
  Catalog c;
  c.file = file;
  c.text = yaml_text;
  if (!r.has("groups")) r.fail("groups", "is required (a list of groups)");
  const YamlReader groups = r.child("groups");
  if (!groups.isSequence()) r.fail("groups", "must be a list of groups");
  std::set<std::string> seen;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const YamlReader gr = groups.item(g);
    gr.allowKeys({"group", "loader", "licence", "citation", "homepage", "entries"});
    if (!gr.has("entries")) gr.fail("entries", "is required (a list of entries)");
    const YamlReader es = gr.child("entries");
    if (!es.isSequence()) gr.fail("entries", "must be a list of entries");
    for (std::size_t i = 0; i < es.size(); ++i) {
      const YamlReader er = es.item(i);
      CatalogEntry e = parseEntry(er, gr);
      if (!seen.insert(e.name).second) er.fail("name", "'" + e.name + "' is in the catalogue twice");
      c.entries.push_back(std::move(e));
    }
  }
  return c;
}

Catalog loadCatalog(const std::string& path) { return parseCatalog(readFile(path), path); }

std::string defaultCatalogPath() {
  if (const char* p = std::getenv("BENCH_CATALOG"); p && *p) return p;
#ifdef BENCH_DEFAULT_CATALOG
  return BENCH_DEFAULT_CATALOG;
#else
  return "datasets/catalog.yaml";
#endif
}

const Catalog& defaultCatalog() {
  static const Catalog c = loadCatalog(defaultCatalogPath());
  return c;
}

}  // namespace bench
