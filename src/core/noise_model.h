#pragma once
// How much a benchmark cell's figure moves by itself: its noise, from its history (one value per
// session, oldest first: the mean of the session's repeats) and the newest session's repeats,
// and whether a new value moved beyond it. The stated test (docs/metrics.md, "The gate and
// noise"): the spread is 1.4826 x the median absolute deviation (MAD) of the history, a robust
// standard deviation that one wild night does not inflate; a change is beyond the noise when
// its modified z-score (Iglewicz and Hoaglin: |x - reference| / (1.4826 MAD)) exceeds 3.5. A
// history whose values fall into two groups far apart (the gap between them more than 4 x the
// spread inside each) that alternate in time is bimodal: the cell is unstable, and no single
// new value can be called a regression or a pass. Two groups one after the other are a step,
// not noise: the spread is then measured within the groups. Numerics only.
#include <map>
#include <string>
#include <vector>

namespace bench {

struct NoiseModel {
  int points = 0;     // history values used
  double centre = 0;  // their median (of the latest group after a step)
  double sigma = 0;   // 1.4826 MAD (within the groups after a step); 0: the cell is deterministic
  bool bimodal = false;
  bool step = false;  // two groups one after the other
  int step_at = -1;   // the index of the first value of the later group
  // The two groups (bimodal or step): their medians and sizes, low first.
  double low = 0, high = 0;
  int low_n = 0, high_n = 0;
};

// The noise of a history; values must be finite.
NoiseModel fitNoise(const std::vector<double>& history);

// The modified z-score of a change `delta` against the model (infinite for a deterministic cell
// and a non-zero change; 0 for no change).
double noiseZ(double delta, const NoiseModel& m);
constexpr double kNoiseZ = 3.5;

// Repeats of one session that disagree: the largest more than twice the smallest (of positive
// figures) and apart by more than `floor`: one setting giving results that far apart is not one
// result.
bool repeatsDisagree(const std::vector<double>& repeats, double floor);

// The median absolute deviation from the median (not scaled).
double medianAbsoluteDeviation(const std::vector<double>& v);
// 1.4826 x the MAD: the robust standard deviation every noise rule here uses.
double robustSigma(const std::vector<double>& v);

// What a results database knows of a cell figure's noise (src/history/noise_gate.h fills it from
// the sessions before a new one; the regression gate reads it): with it, a change beyond the
// floor tolerance is a regression only when it is also beyond the noise, and an unstable cell is
// reported as such instead of passing or failing.
struct CellNoise {
  NoiseModel model;      // of the figure's last sessions before the new one (model.points of them)
  std::string unstable;  // why the cell is unstable ("" when it is not)
};
// By "DATASET/PIPELINE/KEY"; KEY "status" for the cell's failures.
using NoiseTable = std::map<std::string, CellNoise>;
constexpr int kMinNoiseHistory = 3;  // sessions a noise model needs before it is used

}  // namespace bench
