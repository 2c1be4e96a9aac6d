// Georeferencing: known conversions, round trips, GeoJSON/KML exports, config errors.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "src/config/config.h"
#include "src/geo/georef.h"
#include "tests/test_geodesy.h"
#include "tests/test_paths.h"

namespace bench {
namespace {

TEST(Georef, KnownConversionsAtTheEquator) {
  const GeoOrigin o{0, 0, 0, 0};
  // The tangent plane at (0, 0): East is +Y of ECEF, North +Z, Up +X (WGS84 a = 6378137 m).
  const Vec3 e = localToEcef(o, Vec3(1000, 0, 0));
  EXPECT_NEAR(e.x(), 6378137.0, 1e-6);
  EXPECT_NEAR(e.y(), 1000.0, 1e-6);
  EXPECT_NEAR(e.z(), 0.0, 1e-6);
  const GeoOrigin north{0, 0, 0, 90};  // local x points North
  const Vec3 n = localToEcef(north, Vec3(1000, 0, 0));
  EXPECT_NEAR(n.y(), 0.0, 1e-6);
  EXPECT_NEAR(n.z(), 1000.0, 1e-6);
  const Geodetic up = localToGeodetic(o, Vec3(0, 0, 10));
  EXPECT_NEAR(up.height, 10.0, 1e-9);
  EXPECT_NEAR(up.lat, 0.0, 1e-12);
}

// One point 340 m off the origin, with a heading of 33 degrees, against the textbook formulas.
TEST(Georef, OffOriginPointMatchesIndependentFormulas) {
  const GeoOrigin o{47.3769, 8.5417, 408.0, 33.0};
  for (const Vec3& local : {Vec3(300, -150, 25), Vec3(-80, 210, -3), Vec3(0, 0, 0)}) {
    const Eigen::Vector3d ecef = testgeo::localToEcef(o.lat, o.lon, o.height, o.yaw_deg, local);
    EXPECT_LT((localToEcef(o, local) - ecef).norm(), 1e-3) << local.transpose();
    const Eigen::Vector3d g = testgeo::ecefToGeodetic(ecef);
    const Geodetic ours = localToGeodetic(o, local);
    EXPECT_NEAR(ours.lat, g[0], 1e-7) << local.transpose();
    EXPECT_NEAR(ours.lon, g[1], 1e-7) << local.transpose();
    EXPECT_NEAR(ours.height, g[2], 1e-3) << local.transpose();
  }
  // A heading the wrong way round (clockwise) would put (300, -150) 160 m elsewhere: the check above can tell.
  EXPECT_GT((localToEcef(o, Vec3(300, -150, 25)) - testgeo::localToEcef(o.lat, o.lon, o.height, -o.yaw_deg, Vec3(300, -150, 25))).norm(), 100.0);
}

TEST(Georef, RoundTripAndExports) {
  const GeoOrigin o{47.3769, 8.5417, 408.0, 33.0};
  Trajectory t;
  for (int i = 0; i < 50; ++i) t.push(i * 0.1, makePose(Mat3::Identity(), Vec3(i * 2.0, std::sin(i * 0.1) * 5, 0.1 * i)));
  for (std::size_t i = 0; i < t.size(); i += 7) {
    const Vec3 back = geodeticToLocal(o, localToGeodetic(o, t.position(i)));
    EXPECT_LT((back - t.position(i)).norm(), 1e-6);
  }
  const nlohmann::json g = nlohmann::json::parse(trajectoriesToGeoJson(o, {{"est", t}}));
  ASSERT_EQ(g["features"].size(), 1u);
  const auto& c = g["features"][0]["geometry"]["coordinates"];
  ASSERT_EQ(c.size(), 50u);
  EXPECT_NEAR(c[0][0].get<double>(), 8.5417, 1e-9);  // [lon, lat, height] at the origin
  EXPECT_NEAR(c[0][1].get<double>(), 47.3769, 1e-9);
  EXPECT_NEAR(c[0][2].get<double>(), 408.0, 1e-4);
  // 98 m away: the last point's geodetic coordinates map back to the same local position.
  const Vec3 last = geodeticToLocal(o, {c[49][1].get<double>(), c[49][0].get<double>(), c[49][2].get<double>()});
  EXPECT_LT((last - t.position(49)).norm(), 1e-3);  // the export keeps 1e-9 degrees and 0.1 mm
  const std::string kml = trajectoriesToKml(o, {{"est", t}});
  EXPECT_NE(kml.find("<coordinates>"), std::string::npos);
  EXPECT_NE(kml.find("8.541700000,47.376900000,408.0000"), std::string::npos) << kml.substr(0, 400);
}

TEST(Georef, ConfigValidation) {
  const std::string base =
      "name: t\ndatasets:\n  - name: x\n    type: tum\n    path: /usr\n    georef: {lat: 47.1, lon: 8.2, height: 400, yaw: 10}\n"
      "pipelines:\n  - name: c\n    type: colmap\n";
  const RunConfig c = parseConfig(base, "c.yaml");
  ASSERT_TRUE(c.datasets[0].georef.has_value());
  EXPECT_DOUBLE_EQ((*c.datasets[0].georef)[3], 10);
  std::string bad = base;
  bad.replace(bad.find("lat: 47.1"), 9, "lat: 147");
  EXPECT_TRUE(throwsWith([&] { parseConfig(bad, "c.yaml"); }, "georef.lat must be within"));
}

}  // namespace
}  // namespace bench
