#include "src/runner/versions.h"

#include <unistd.h>

#include <Eigen/Core>
#include <fstream>
#include <opencv2/core/version.hpp>
#include <string>
#include <thread>

#include "build_info.h"
#include "build_revision.h"
#include "src/util/subprocess.h"

namespace bench {

namespace {
// The installed Debian package's version ("" when not installed).
std::string packageVersion(const std::string& pkg) {
  std::string v = captureCommand({"dpkg-query", "-W", "-f", "${Version}", pkg}, 256);
  if (v.find("no packages found") != std::string::npos || v.find("dpkg-query") != std::string::npos) return "";
  while (!v.empty() && (v.back() == '\n' || v.back() == ' ')) v.pop_back();
  return v;
}
}  // namespace

nlohmann::json packageVersions() {
  nlohmann::json j = nlohmann::json::object();
  for (const char* p : {"libopencv-dev", "libceres-dev", "libeigen3-dev", "libpcl-dev", "libvisp-dev", "colmap", "cloudcompare",
                        "libgeographiclib-dev", "libyaml-cpp-dev"})
    j[p] = packageVersion(p);
  return j;
}

nlohmann::json harnessVersions() {
  return {{"harness", BENCH_VERSION},
          {"git_revision", BENCH_GIT_REVISION},
          {"opencv", CV_VERSION},
          {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." + std::to_string(EIGEN_MINOR_VERSION)},
          {"compiler", __VERSION__}};
}

nlohmann::json machineInfo() {
  std::string cpu;
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  return {{"cpu", cpu},
          {"cores", std::thread::hardware_concurrency()},
          {"memory_gb", static_cast<double>(pages) * static_cast<double>(page) / (1024.0 * 1024.0 * 1024.0)},
          {"host", host}};
}

}  // namespace bench
