#pragma once
// Helpers shared by the dataset loaders.
#include <string>
#include <vector>

#include "datasets/dataset.h"
#include "datasets/loaders/number_files.h"

namespace bench {

// Fills K.width/K.height from the first frame's image header when unknown (src/io/image_file.h).
void fillImageSize(Dataset& d);
// Files in `dir` whose names end with `suffix`, sorted by name.
std::vector<std::string> listFiles(const std::string& dir, const std::string& suffix);

// Frames in the order of their numbers (frame-2 before frame-10), not of their file names.
void sortFramesById(Dataset& d);

}  // namespace bench
