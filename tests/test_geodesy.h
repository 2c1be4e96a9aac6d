#pragma once
// WGS84 conversions written out from the textbook formulas, independent of GeographicLib, for
// checking the georeferencing against something it does not share code with.
#include <cmath>

#include <Eigen/Core>

namespace bench::testgeo {

constexpr double kA = 6378137.0;            // WGS84 semi-major axis (m)
constexpr double kF = 1.0 / 298.257223563;  // flattening
constexpr double kE2 = kF * (2.0 - kF);     // first eccentricity squared
constexpr double kRad = M_PI / 180.0;

inline Eigen::Vector3d geodeticToEcef(double lat_deg, double lon_deg, double h) {
  const double phi = lat_deg * kRad, lam = lon_deg * kRad;
  const double N = kA / std::sqrt(1.0 - kE2 * std::sin(phi) * std::sin(phi));
  return {(N + h) * std::cos(phi) * std::cos(lam), (N + h) * std::cos(phi) * std::sin(lam), (N * (1.0 - kE2) + h) * std::sin(phi)};
}

// Local (x, y, z up) at an origin whose x axis is `yaw_deg` counter-clockwise from East.
inline Eigen::Vector3d localToEcef(double lat_deg, double lon_deg, double h, double yaw_deg, const Eigen::Vector3d& x) {
  const double phi = lat_deg * kRad, lam = lon_deg * kRad, psi = yaw_deg * kRad;
  const double e = x.x() * std::cos(psi) - x.y() * std::sin(psi);
  const double n = x.x() * std::sin(psi) + x.y() * std::cos(psi);
  const double u = x.z();
  const Eigen::Vector3d d(-std::sin(lam) * e - std::sin(phi) * std::cos(lam) * n + std::cos(phi) * std::cos(lam) * u,
                          std::cos(lam) * e - std::sin(phi) * std::sin(lam) * n + std::cos(phi) * std::sin(lam) * u,
                          std::cos(phi) * n + std::sin(phi) * u);
  return geodeticToEcef(lat_deg, lon_deg, h) + d;
}

// ECEF to (lat deg, lon deg, height m) by fixed-point iteration on the latitude.
inline Eigen::Vector3d ecefToGeodetic(const Eigen::Vector3d& X) {
  const double lam = std::atan2(X.y(), X.x());
  const double p = std::hypot(X.x(), X.y());
  double phi = std::atan2(X.z(), p * (1.0 - kE2)), h = 0;
  for (int i = 0; i < 50; ++i) {
    const double N = kA / std::sqrt(1.0 - kE2 * std::sin(phi) * std::sin(phi));
    h = p / std::cos(phi) - N;
    phi = std::atan2(X.z(), p * (1.0 - kE2 * N / (N + h)));
  }
  return {phi / kRad, lam / kRad, h};
}

}  // namespace bench::testgeo
