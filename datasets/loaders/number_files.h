#pragma once
// The small text files of the dataset layouts: numbers (intrinsics, 4x4 poses, Strecha cameras)
// and ViSP's XML settings. No images here (fuzzed without OpenCV: tests/fuzz).
#include <string>
#include <vector>

#include "src/core/geometry.h"

namespace bench {

// Reads `count` whitespace- or comma-separated numbers from a text file (comments after '#'
// ignored); fewer, or a field that is not a number, is an error naming the file and line.
std::vector<double> readNumbers(const std::string& path, std::size_t count);

// The number inside <tag>...</tag> of an XML text (ViSP settings files), or `fallback`.
double xmlNumber(const std::string& xml, const std::string& tag, double fallback);

// A 4x4 row-major pose read from `path` (16 numbers): its rotation block must be a rotation and
// its last row 0 0 0 1; else an error naming the file. Non-finite values are returned as they
// are (some datasets mark lost tracking so; the caller decides).
Pose poseFromRows(const std::vector<double>& v, const std::string& path);

}  // namespace bench
