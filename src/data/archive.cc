#include "src/data/archive.h"

#include <archive.h>
#include <archive_entry.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace {
namespace fs = std::filesystem;

bool selected(const std::string& name, const std::vector<std::string>& prefixes) {
  if (prefixes.empty()) return true;
  for (std::string p : prefixes) {
    const bool folder = endsWith(p, "/");
    if (folder) p.pop_back();
    if (name == p) return true;
    if (name.size() > p.size() && startsWith(name, p) && name[p.size()] == '/') return true;
  }
  return false;
}

// The member's path, normalised: no "./" prefix, no trailing "/". Empty when unsafe.
std::string memberPath(const char* raw) {
  if (!raw) return "";
  std::string s = raw;
  while (startsWith(s, "./")) s = s.substr(2);
  while (!s.empty() && s.back() == '/') s.pop_back();
  if (s.empty() || s.front() == '/' || s.find('\\') != std::string::npos) return "";
  for (const auto& part : fs::path(s))
    if (part == "..") return "";
  return s;
}

struct ReadCloser {
  void operator()(struct archive* a) const { archive_read_free(a); }
};
struct WriteCloser {
  void operator()(struct archive* a) const { archive_write_free(a); }
};

[[noreturn]] void fail(const std::string& archive, struct archive* a, const std::string& what) {
  const int e = archive_errno(a);
  const char* msg = archive_error_string(a);
  if (e == ENOSPC || e == EDQUOT) throw Error("disk full while extracting '" + archive + "' (" + what + ")");
  throw Error("cannot extract '" + archive + "' (" + what + "): " + (msg ? msg : "corrupt or unsupported archive"));
}
}  // namespace

std::size_t extractArchive(const std::string& archive, const std::string& dest, const std::vector<std::string>& prefixes,
                           std::vector<std::string>* skipped) {
  std::unique_ptr<struct archive, ReadCloser> in(archive_read_new());
  archive_read_support_filter_all(in.get());
  archive_read_support_format_all(in.get());
  if (archive_read_open_filename(in.get(), archive.c_str(), 1 << 16) != ARCHIVE_OK) fail(archive, in.get(), "opening it");
  std::unique_ptr<struct archive, WriteCloser> out(archive_write_disk_new());
  // Member paths are checked above (memberPath) and written under dest, an absolute path.
  archive_write_disk_set_options(out.get(), ARCHIVE_EXTRACT_TIME | ARCHIVE_EXTRACT_SECURE_NODOTDOT | ARCHIVE_EXTRACT_SECURE_SYMLINKS);
  fs::create_directories(dest);
  std::size_t files = 0, members = 0;
  for (;;) {
    struct archive_entry* e = nullptr;
    const int r = archive_read_next_header(in.get(), &e);
    if (r == ARCHIVE_EOF) break;
    if (r < ARCHIVE_WARN) fail(archive, in.get(), "reading member " + std::to_string(members + 1));
    ++members;
    const std::string name = memberPath(archive_entry_pathname(e));
    if (name.empty()) {
      const char* raw = archive_entry_pathname(e);
      throw Error("'" + archive + "' has a member with an unsafe path '" + clip(raw ? raw : "") + "' (absolute or with ..): refused");
    }
    const mode_t type = archive_entry_filetype(e);
    if (!selected(name, prefixes)) continue;
    if ((type != AE_IFREG && type != AE_IFDIR) || archive_entry_hardlink(e)) {  // links, devices: never written, always said
      if (skipped)
        skipped->push_back(clip(name) + (archive_entry_hardlink(e) ? " (hard link)"
                                         : type == AE_IFLNK        ? " (symbolic link)"
                                                                   : " (device or special file)"));
      continue;
    }
    archive_entry_set_pathname(e, (fs::path(dest) / name).string().c_str());
    archive_entry_set_perm(e, type == AE_IFDIR ? 0755 : 0644);
    if (archive_write_header(out.get(), e) < ARCHIVE_WARN) fail(archive, out.get(), "writing " + name);
    if (type == AE_IFREG) {
      const void* buf;
      size_t size;
      la_int64_t offset;
      la_int64_t extent = 0;  // the data the member really holds (its last block's end)
      for (;;) {
        const int d = archive_read_data_block(in.get(), &buf, &size, &offset);
        if (d == ARCHIVE_EOF) break;
        // A warning of the reader is a member that does not check out (a zip's CRC-32 mismatch):
        // never a file written as if it did.
        if (d != ARCHIVE_OK) fail(archive, in.get(), "reading " + name);
        // A warning here is a short write (a full disk): never a file silently cut short.
        if (archive_write_data_block(out.get(), buf, size, offset) != ARCHIVE_OK) fail(archive, out.get(), "writing " + name);
        extent = std::max<la_int64_t>(extent, offset + static_cast<la_int64_t>(size));
      }
      // A header that declares more than the member holds would be padded to it by the writer (a
      // 12-byte member declaring 4 GB becomes a 4 GB file): refused before that.
      if (archive_entry_size_is_set(e) && extent != archive_entry_size(e))
        throw Error("cannot extract '" + archive + "': member " + name + " declares " + std::to_string(archive_entry_size(e)) + " bytes but holds " +
                    std::to_string(extent) + " (a damaged or forged archive)");
      ++files;
    }
    if (archive_write_finish_entry(out.get()) != ARCHIVE_OK) fail(archive, out.get(), "writing " + name);
    if (type == AE_IFREG && archive_entry_size_is_set(e)) {
      std::error_code ec;
      const auto got = fs::file_size(fs::path(dest) / name, ec);
      if (ec || got != static_cast<std::uintmax_t>(archive_entry_size(e)))
        throw Error((ec ? std::string("cannot write ") : std::string("disk full? ")) + name + " of '" + archive + "' has " +
                    std::to_string(ec ? 0 : got) + " of its " + std::to_string(archive_entry_size(e)) + " bytes on disk");
    }
  }
  if (members == 0) throw Error("cannot extract '" + archive + "': not an archive, or an empty one");
  return files;
}

std::size_t extractNestedZips(const std::string& dir, std::vector<std::string>* skipped) {
  std::vector<fs::path> zips;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && endsWith(e.path().filename().string(), ".zip")) zips.push_back(e.path());
  std::size_t files = 0;
  for (const fs::path& z : zips) {
    files += extractArchive(z.string(), z.parent_path().string(), {}, skipped);
    fs::remove(z);
  }
  return files;
}

}  // namespace bench
