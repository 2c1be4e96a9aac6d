#pragma once
// Helpers shared by the dataset loaders.
#include <string>
#include <vector>

#include "datasets/dataset.h"

namespace bench {

// Width and height of an image file (reads the header through OpenCV); throws naming the file.
void imageSize(const std::string& path, int& width, int& height);
// Fills K.width/K.height from the first frame's image when unknown.
void fillImageSize(Dataset& d);
// Files in `dir` whose names end with `suffix`, sorted by name.
std::vector<std::string> listFiles(const std::string& dir, const std::string& suffix);
// Reads `count` whitespace-separated numbers from a text file (comments after '#' ignored).
// The number inside <tag>...</tag> of an XML text (ViSP settings files), or `fallback`.
double xmlNumber(const std::string& xml, const std::string& tag, double fallback);

std::vector<double> readNumbers(const std::string& path, std::size_t count);

// A 4x4 row-major pose read from `path` (16 numbers): its rotation block must be a rotation and
// its last row 0 0 0 1; else an error naming the file. Non-finite values are returned as they
// are (some datasets mark lost tracking so; the caller decides).
Pose poseFromRows(const std::vector<double>& v, const std::string& path);

// Frames in the order of their numbers (frame-2 before frame-10), not of their file names.
void sortFramesById(Dataset& d);

}  // namespace bench
