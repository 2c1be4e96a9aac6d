#pragma once
// Verified pairs for the mappers' tests: views that see the same points in the same order.
#include <vector>

#include "src/sfm/tracks.h"

namespace bench {

// Every pair (a, b), a < b, of `views` views, each with the matches i <-> i for i < points.
inline std::vector<VerifiedPair> everyPairMatched(int views, int points) {
  std::vector<VerifiedPair> pairs;
  for (int a = 0; a < views; ++a)
    for (int b = a + 1; b < views; ++b) {
      VerifiedPair vp{a, b, {}};
      for (int p = 0; p < points; ++p) vp.matches.emplace_back(p, p);
      pairs.push_back(vp);
    }
  return pairs;
}

}  // namespace bench
