// Every trajectory reader (TUM, KITTI, EuRoC, COLMAP images.txt, NVM) on the same bytes: an error (bench::Error) is fine, anything else
// (a crash, a sanitizer report, another exception type) is a finding.
#include <cstddef>
#include <cstdint>

#include "src/io/trajectory_io.h"
#include "src/util/error.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace bench;
  const std::string tum = fuzzFile(data, size, "traj.txt"), csv = fuzzFile(data, size, "traj.csv"), images = fuzzFile(data, size, "images.txt");
  const std::pair<std::string, TrajectoryFormat> cases[] = {{tum, TrajectoryFormat::Tum},   {tum, TrajectoryFormat::Kitti},
                                                            {csv, TrajectoryFormat::Euroc}, {images, TrajectoryFormat::Colmap},
                                                            {tum, TrajectoryFormat::Nvm},   {tum, TrajectoryFormat::Auto}};
  for (const auto& [path, fmt] : cases) {
    try {
      const Trajectory t = readTrajectory(path, fmt, "");
      (void)formatTum(t);
    } catch (const Error&) {
    }
  }
  return 0;
}
