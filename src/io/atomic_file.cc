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
  auto failure = [&](int e, const std::string& what) {
    const Error x = fileError(path, 0, what + " (" + reason(e) + ")");
    if (isDiskErrno(e)) throw DiskError(x.what());
    throw x;
  };
  {
    errno = 0;
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) failure(errno, "cannot write file");
    fill(out);
    out.flush();
    if (out) out.close();
    if (!out) {
      const int e = errno;
      std::remove(tmp.c_str());
      failure(e, "cannot write file");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    std::remove(tmp.c_str());
    failure(e, "cannot rename temporary file into place");
  }
}

void writeFileAtomic(const std::string& path, const std::string& content) {
  writeFileAtomic(path, [&](std::ostream& o) { o.write(content.data(), static_cast<std::streamsize>(content.size())); });
}

}  // namespace bench
