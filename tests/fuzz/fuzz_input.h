#pragma once
// The fuzzer's bytes as a file (the parsers read paths): one scratch file per process.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace bench {

inline std::string fuzzFile(const uint8_t* data, size_t size, const std::string& name) {
  const std::string dir = "/tmp/bench-fuzz-" + std::to_string(::getpid());
  static bool made = false;
  if (!made) made = (std::system(("mkdir -p " + dir).c_str()) == 0);
  const std::string path = dir + "/" + name;
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  return path;
}

}  // namespace bench
