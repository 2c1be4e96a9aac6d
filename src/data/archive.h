#pragma once
// Unpacking downloaded archives through libarchive (tar, tgz, tar.bz2, zip, 7z, ...).
#include <cstddef>
#include <string>
#include <vector>

namespace bench {

// Extracts the members of `archive` under `prefixes` (every member when empty; a prefix names a
// member or a folder) into `dest`. Refuses absolute paths and ".."; a member whose data does not
// check out (a zip member's CRC-32, a size other than its header declares, any warning of the
// reader) is an error naming it, never a file written silently; skips links and devices, naming
// them in `skipped` ("name (symbolic link)"). Returns the number of files written. Errors name
// the archive and say "disk full" when it is.
std::size_t extractArchive(const std::string& archive, const std::string& dest, const std::vector<std::string>& prefixes,
                           std::vector<std::string>* skipped = nullptr);

// Extracts every .zip file under `dir` into the folder it lies in, then removes it.
std::size_t extractNestedZips(const std::string& dir, std::vector<std::string>* skipped = nullptr);

}  // namespace bench
