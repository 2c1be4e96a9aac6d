#pragma once
// Unpacking downloaded archives through libarchive (tar, tgz, tar.bz2, zip, 7z, ...).
#include <cstddef>
#include <string>
#include <vector>

namespace bench {

// Extracts the members of `archive` under `prefixes` (every member when empty; a prefix names a
// member or a folder) into `dest`. Refuses absolute paths and ".."; skips links and devices.
// Returns the number of files written. Errors name the archive and say "disk full" when it is.
std::size_t extractArchive(const std::string& archive, const std::string& dest, const std::vector<std::string>& prefixes);

// Extracts every .zip file under `dir` into the folder it lies in, then removes it.
std::size_t extractNestedZips(const std::string& dir);

}  // namespace bench
