#include "datasets/perturbation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>

#include "src/util/grid.h"
#include "src/util/option_error.h"
#include "src/util/text.h"

namespace bench {

const std::vector<PerturbAxis>& perturbAxes() {
  static const std::vector<PerturbAxis> axes = {
      {"image_noise", &Perturbation::image_noise, 0, 0, 100, false, "Gaussian image noise, sigma in grey levels (0-255)"},
      {"blur", &Perturbation::blur, 0, 0, 50, false, "Gaussian blur, sigma in pixels of the image as loaded"},
      {"brightness", &Perturbation::brightness, 1, 0, 10, true, "intensities multiplied by this factor, clipped to 0-255"},
      {"depth_noise", &Perturbation::depth_noise, 0, 0, 1, false, "Gaussian depth noise, metres at 1 m (grows with depth squared)"},
      {"drop_frames", &Perturbation::drop_frames, 0, 0, 0.95, false, "share of the frames dropped at random (the others keep their stamps)"},
      {"resolution", &Perturbation::resolution, 1, 0.05, 1, false, "images, depth and intrinsics scaled by this factor"},
  };
  return axes;
}

const PerturbAxis* findPerturbAxis(const std::string& name) {
  for (const PerturbAxis& a : perturbAxes())
    if (name == a.name) return &a;
  return nullptr;
}

std::string perturbAxisNames() {
  std::vector<const char*> names;
  for (const PerturbAxis& a : perturbAxes()) names.push_back(a.name);
  return joinNames(names);
}

bool Perturbation::any() const {
  for (const PerturbAxis& a : perturbAxes())
    if (this->*a.field != a.identity) return true;
  return false;
}

nlohmann::json Perturbation::toJson() const {
  nlohmann::json j = nlohmann::json::object();
  for (const PerturbAxis& a : perturbAxes())
    if (this->*a.field != a.identity) j[a.name] = this->*a.field;
  if (!j.empty()) j["seed"] = seed;
  return j;
}

Perturbation Perturbation::fromJson(const nlohmann::json& j) {
  Perturbation p;
  for (const PerturbAxis& a : perturbAxes()) p.*a.field = j.value(a.name, a.identity);
  p.seed = j.value("seed", 0u);
  return p;
}

std::string Perturbation::set(const std::string& name, double level) {
  const PerturbAxis* a = findPerturbAxis(name);
  if (!a) return "unknown perturbation '" + name + "' (" + perturbAxisNames() + ")";
  if (!std::isfinite(level) || level > a->hi || level < a->lo || (a->lo_open && level == a->lo)) {
    char b[160];
    std::snprintf(b, sizeof b, "level %g is outside %s%g, %g] (%s)", level, a->lo_open ? "(" : "[", a->lo, a->hi, a->what);
    return b;
  }
  this->*a->field = level;
  return "";
}

std::uint64_t perturbationSeed(const Perturbation& p, std::uint64_t frame, std::uint64_t use) {
  std::uint64_t z = p.seed * 0x9E3779B97F4A7C15ULL ^ (frame + 0x632BE59BD9B4E019ULL) * 0xBF58476D1CE4E5B9ULL ^ use * 0x94D049BB133111EBULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return (z ^ (z >> 31)) | 1;  // never 0 (cv::RNG treats 0 as "pick a default")
}

std::vector<std::size_t> keptFrames(std::size_t n, const Perturbation& p) {
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::size_t drop = static_cast<std::size_t>(std::llround(p.drop_frames * static_cast<double>(n)));
  if (n < 2)
    drop = 0;
  else
    drop = std::min(drop, n - 2);
  // Fisher-Yates with the generator's raw numbers (std::shuffle's algorithm is the library's).
  std::mt19937_64 rng(perturbationSeed(p, 0, 3));
  for (std::size_t i = 0; i < drop; ++i) {
    const std::size_t j = i + static_cast<std::size_t>(rng() % (n - i));
    std::swap(order[i], order[j]);
  }
  std::vector<std::size_t> keep(order.begin() + static_cast<std::ptrdiff_t>(drop), order.end());
  std::sort(keep.begin(), keep.end());
  return keep;
}

std::vector<nlohmann::json> perturbationLevels(const nlohmann::json& axes, bool grid) {
  if (!axes.is_object() || axes.empty()) throw std::invalid_argument("must be a mapping of perturbation: [levels] (" + perturbAxisNames() + ")");
  nlohmann::json identity = nlohmann::json::object();
  for (const auto& [k, v] : axes.items()) {
    const PerturbAxis* a = findPerturbAxis(k);
    // The axis's own problems name it (its line in a config).
    if (!a) throw OptionError(k, k + ": unknown perturbation (" + perturbAxisNames() + ")");
    if (!v.is_array() || v.empty()) throw OptionError(k, k + ": must be a non-empty list of levels");
    if (v.size() > 1000) throw OptionError(k, k + ": at most 1000 levels");
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!v[i].is_number()) throw OptionError(k, k + ": levels must be numbers");
      Perturbation p;
      const std::string why = p.set(k, v[i].get<double>());
      if (!why.empty()) throw OptionError(k, k + ": " + why);
      for (std::size_t j = 0; j < i; ++j)
        if (v[j].get<double>() == v[i].get<double>()) throw OptionError(k, k + ": level " + v[i].dump() + " is listed twice");
    }
    identity[k] = a->identity;
  }
  if (grid) return gridCombinations(axes, {nlohmann::json::object()}, 10000);
  // One axis at a time; an axis' identity level is the unperturbed copy, made once.
  std::vector<nlohmann::json> out;
  bool clean = false;
  for (const auto& [k, v] : axes.items())
    for (const auto& x : v) {
      const bool is_identity = x.get<double>() == identity[k].get<double>();
      if (is_identity && clean) continue;
      clean = clean || is_identity;
      nlohmann::json l = identity;
      l[k] = x;
      out.push_back(std::move(l));
    }
  return out;
}

std::string perturbationName(const std::string& base, const nlohmann::json& levels) {
  std::string s;
  for (const auto& [k, v] : levels.items()) {  // nlohmann's objects iterate in name order
    const PerturbAxis* a = findPerturbAxis(k);
    if (a && v.get<double>() == a->identity) continue;
    s += (s.empty() ? "" : ",") + k + "=" + v.dump();
  }
  return s.empty() ? base : base + "[" + s + "]";
}

}  // namespace bench
