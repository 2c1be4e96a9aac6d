#pragma once
// The nearest and the second nearest of candidates offered one at a time: the two distances of a
// ratio test (Lowe 2004), kept in one place.
#include <limits>

namespace bench {

struct TwoNearest {
  double nearest = std::numeric_limits<double>::infinity();
  double second = std::numeric_limits<double>::infinity();
  int index = -1;  // of the nearest; -1 while none was nearer than infinity

  void offer(double d, int i) {
    if (d < nearest) {
      second = nearest;
      nearest = d;
      index = i;
    } else if (d < second) {
      second = d;
    }
  }
};

}  // namespace bench
