#pragma once
// What changed between two recorded runs of a cell, in a reader's words: "pipeline params: ratio
// 0.75 -> 0.8", "revision 1a2b3c4 -> 5d6e7f8", "data (its frames or ground truth)", "colmap 3.8 ->
// 3.9", "evaluation: alignment se3 -> sim3". Why a number moved, next to the number.
#include <string>
#include <vector>

#include "src/db/results_db.h"

namespace bench {

std::vector<std::string> identityChanges(const StoredRun& before, const StoredRun& after);

}  // namespace bench
