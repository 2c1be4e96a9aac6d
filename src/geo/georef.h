#pragma once
// Georeferencing: a dataset's local frame (x, y, z with z up, metres) placed on the WGS84
// ellipsoid by its origin (latitude, longitude, ellipsoidal height) and heading (yaw: the angle
// from East to the local x axis, counter-clockwise about Up, degrees). Errors stay in local ENU
// metres; this only exports. GeographicLib does the geodesy (in this translation unit only).
#include <string>
#include <vector>

#include "src/core/geometry.h"
#include "src/core/trajectory.h"

namespace bench {

struct GeoOrigin {
  double lat = 0, lon = 0, height = 0, yaw_deg = 0;
  void validate() const;  // throws std::invalid_argument naming the field
};

struct Geodetic {
  double lat, lon, height;
};

Geodetic localToGeodetic(const GeoOrigin& o, const Vec3& local);
Vec3 geodeticToLocal(const GeoOrigin& o, const Geodetic& g);
Vec3 localToEcef(const GeoOrigin& o, const Vec3& local);

// Exports of trajectories given in the local frame (name, trajectory) pairs.
std::string trajectoriesToGeoJson(const GeoOrigin& o, const std::vector<std::pair<std::string, Trajectory>>& t);
std::string trajectoriesToKml(const GeoOrigin& o, const std::vector<std::pair<std::string, Trajectory>>& t);
std::string trajectoryToEcef(const GeoOrigin& o, const Trajectory& t);  // "stamp X Y Z" lines

}  // namespace bench
