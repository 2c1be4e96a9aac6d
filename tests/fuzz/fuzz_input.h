#pragma once
// The fuzzer's bytes as a file (the parsers read paths): one scratch file per process.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>

namespace bench {

// The process's scratch folder, removed when the fuzzer ends (a crash leaves it with its input).
struct FuzzFolder {
  std::string dir = (std::filesystem::temp_directory_path() / ("bench-fuzz-" + std::to_string(::getpid()))).string();
  FuzzFolder() { std::filesystem::create_directories(dir); }
  FuzzFolder(const FuzzFolder&) = delete;
  FuzzFolder& operator=(const FuzzFolder&) = delete;
  ~FuzzFolder() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};

inline std::string fuzzFile(const uint8_t* data, size_t size, const std::string& name) {
  static const FuzzFolder folder;
  const std::string& dir = folder.dir;
  const std::string path = dir + "/" + name;
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  return path;
}

}  // namespace bench
