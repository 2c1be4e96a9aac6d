#include "src/io/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "src/util/error.h"

namespace bench {

void writeFileAtomic(const std::string& path, const std::function<void(std::ostream&)>& fill) {
  const std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  // The system's reason (ENOSPC: "No space left on device") is named in the error.
  auto reason = [](int e) { return std::string(e ? std::strerror(e) : "write failed"); };
  {
    errno = 0;
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw fileError(path, 0, "cannot write file (" + reason(errno) + ")");
    fill(out);
    out.flush();
    if (out) out.close();
    if (!out) {
      const int e = errno;
      std::remove(tmp.c_str());
      throw fileError(path, 0, "cannot write file (" + reason(e) + ")");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    std::remove(tmp.c_str());
    throw fileError(path, 0, "cannot rename temporary file into place (" + reason(e) + ")");
  }
}

void writeFileAtomic(const std::string& path, const std::string& content) {
  writeFileAtomic(path, [&](std::ostream& o) { o.write(content.data(), static_cast<std::streamsize>(content.size())); });
}

}  // namespace bench
