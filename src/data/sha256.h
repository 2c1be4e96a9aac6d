#pragma once
// SHA-256 of a file (OpenSSL's EVP), for the catalogue's checksums.
#include <string>

namespace bench {

// Lower-case hex SHA-256 of a file's bytes; throws naming the file when it cannot be read.
std::string sha256File(const std::string& path);

}  // namespace bench
