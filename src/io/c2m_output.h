#pragma once
// C2M results to files: the statistics as JSON (the "c2m" block of metrics.json) and the cloud
// written back as PLY with the distance as a scalar field, plus a colour-mapped copy.
#include <nlohmann/json.hpp>
#include <string>

#include "src/c2m/c2m.h"
#include "src/io/ply.h"

namespace bench {

nlohmann::json c2mToJson(const C2MStats& s, bool signed_distance);
std::string c2mToText(const C2MStats& s);
// `path`: cloud with the scalar field "C2M_distance"; `colored_path` (optional): colours from blue
// (on the mesh) to red (at `color_max` metres or more).
void writeC2MClouds(const std::string& path, const std::string& colored_path, const std::vector<Eigen::Vector3f>& points,
                    const std::vector<float>& distances, double color_max);

}  // namespace bench
