#include "src/geo/georef.h"

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/LocalCartesian.hpp>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace bench {
namespace {

Vec3 toEnu(const GeoOrigin& o, const Vec3& p) {
  const double a = o.yaw_deg * M_PI / 180.0;
  return Vec3(std::cos(a) * p.x() - std::sin(a) * p.y(), std::sin(a) * p.x() + std::cos(a) * p.y(), p.z());
}
Vec3 fromEnu(const GeoOrigin& o, const Vec3& e) {
  const double a = -o.yaw_deg * M_PI / 180.0;
  return Vec3(std::cos(a) * e.x() - std::sin(a) * e.y(), std::sin(a) * e.x() + std::cos(a) * e.y(), e.z());
}

}  // namespace

void GeoOrigin::validate() const {
  if (!(lat >= -90 && lat <= 90)) throw std::invalid_argument("georef.lat must be within [-90, 90] degrees");
  if (!(lon >= -180 && lon <= 180)) throw std::invalid_argument("georef.lon must be within [-180, 180] degrees");
  if (!std::isfinite(height)) throw std::invalid_argument("georef.height must be a number (metres)");
  if (!std::isfinite(yaw_deg)) throw std::invalid_argument("georef.yaw must be a number (degrees)");
}

Geodetic localToGeodetic(const GeoOrigin& o, const Vec3& p) {
  const GeographicLib::LocalCartesian lc(o.lat, o.lon, o.height, GeographicLib::Geocentric::WGS84());
  const Vec3 e = toEnu(o, p);
  Geodetic g{};
  lc.Reverse(e.x(), e.y(), e.z(), g.lat, g.lon, g.height);
  return g;
}

Vec3 geodeticToLocal(const GeoOrigin& o, const Geodetic& g) {
  const GeographicLib::LocalCartesian lc(o.lat, o.lon, o.height, GeographicLib::Geocentric::WGS84());
  double x, y, z;
  lc.Forward(g.lat, g.lon, g.height, x, y, z);
  return fromEnu(o, Vec3(x, y, z));
}

Vec3 localToEcef(const GeoOrigin& o, const Vec3& p) {
  const Geodetic g = localToGeodetic(o, p);
  double X, Y, Z;
  GeographicLib::Geocentric::WGS84().Forward(g.lat, g.lon, g.height, X, Y, Z);
  return Vec3(X, Y, Z);
}

std::string trajectoriesToGeoJson(const GeoOrigin& o, const std::vector<std::pair<std::string, Trajectory>>& ts) {
  std::string s = "{\"type\": \"FeatureCollection\", \"features\": [";
  char b[128];
  for (std::size_t k = 0; k < ts.size(); ++k) {
    s += std::string(k ? "," : "") + "\n {\"type\": \"Feature\", \"properties\": {\"name\": \"" + ts[k].first +
         "\"}, \"geometry\": {\"type\": \"LineString\", \"coordinates\": [";
    for (std::size_t i = 0; i < ts[k].second.size(); ++i) {
      const Geodetic g = localToGeodetic(o, ts[k].second.position(i));
      std::snprintf(b, sizeof b, "%s[%.9f, %.9f, %.4f]", i ? ", " : "", g.lon, g.lat, g.height);
      s += b;
    }
    s += "]}}";
  }
  return s + "\n]}\n";
}

std::string trajectoriesToKml(const GeoOrigin& o, const std::vector<std::pair<std::string, Trajectory>>& ts) {
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n";
  char b[128];
  for (const auto& [name, t] : ts) {
    s += "<Placemark><name>" + name + "</name><LineString><altitudeMode>absolute</altitudeMode><coordinates>\n";
    for (std::size_t i = 0; i < t.size(); ++i) {
      const Geodetic g = localToGeodetic(o, t.position(i));
      std::snprintf(b, sizeof b, "%.9f,%.9f,%.4f\n", g.lon, g.lat, g.height);
      s += b;
    }
    s += "</coordinates></LineString></Placemark>\n";
  }
  return s + "</Document>\n</kml>\n";
}

std::string trajectoryToEcef(const GeoOrigin& o, const Trajectory& t) {
  std::string s = "# stamp X Y Z (ECEF, WGS84, metres)\n";
  char b[160];
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Vec3 e = localToEcef(o, t.position(i));
    std::snprintf(b, sizeof b, "%.9f %.4f %.4f %.4f\n", t.hasStamps() ? t.stamps[i] : static_cast<double>(i), e.x(), e.y(), e.z());
    s += b;
  }
  return s;
}

}  // namespace bench
