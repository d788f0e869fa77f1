// SrsTransform between DEM SRSs of Mars and the Moon and their body-fixed frames, against the
// closed forms: bodyFromGeodetic (kernels/ellipsoid.h) for geographic coordinates, x / R for
// the equirectangular projection on a sphere, and the spherical polar stereographic formula
// rho = 2 R tan(pi/4 -+ lat/2) (Snyder, "Map Projections: A Working Manual", USGS PP 1395,
// eqs. 21-1 to 21-4 with k0 = 1).

#include <swath/ellipsoid.h>
#include <swath/error.h>
#include <swath/srs_transform.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace swath {
namespace {

constexpr double kMarsA = 3396190.0;
constexpr double kMarsB = 3376200.0;
constexpr double kMoonR = 1737400.0;
constexpr double kDeg = std::numbers::pi / 180.0;

/// Points as three arrays plus their statuses.
struct Points {
  std::vector<double> x, y, z;
  std::vector<PointStatus> status;

  void add(double a, double b, double c) {
    x.push_back(a);
    y.push_back(b);
    z.push_back(c);
    status.push_back(PointStatus::invalidInput);
  }
  XyzIn in() const { return {x, y, z}; }
  XyzOut out() { return {x, y, z}; }
  std::size_t size() const { return x.size(); }
};

/// Longitudes, latitudes (degrees) and heights over the globe, poles and the date line
/// included.
Points geographicGrid() {
  Points p;
  for (double lat = -90.0; lat <= 90.0; lat += 15.0) {
    for (double lon = -180.0; lon <= 180.0; lon += 22.5) {
      for (double h : {-8000.0, 0.0, 2500.5, 21000.0}) p.add(lon, lat, h);
    }
  }
  return p;
}

/// How closely PROJ 9.1 inverts body-fixed to geodetic. On a sphere it is exact to rounding.
/// On an ellipsoid PROJ's "cart" inverse is Bowring's (1976) closed-form approximation, not an
/// iteration: measured here on the Mars ellipsoid, up to 4.5e-5 m in height and 4.3e-10 deg
/// (2.6e-5 m) in latitude at -8 km and +21 km. The forward direction is exact to 1e-6 m.
struct BackTolerance {
  double latitudeDeg;
  double heightM;
};
constexpr BackTolerance kOnSphere{1e-10, 1e-6};
constexpr BackTolerance kOnEllipsoid{1e-9, 1e-4};

/// Each point of `p` (lon, lat, h degrees/metres) to body-fixed through `srs`, checked
/// against bodyFromGeodetic on (a, b), and back; `lonSign` -1 for a west-positive longitude.
void expectBodyFixedMatchesClosedForm(const std::string& definition, double a, double b,
                                      BackTolerance back, double lonSign = 1.0) {
  SCOPED_TRACE(definition);
  const Srs srs = Srs::fromUserInput(definition);
  EXPECT_EQ(srs.semiMajorM, a);
  EXPECT_EQ(srs.semiMinorM, b);
  const Points in = geographicGrid();
  Points body = in;
  const SrsTransform toBody = SrsTransform::bodyFromMap(srs);
  const BatchSummary summary = toBody.transform(in.in(), body.out(), body.status);
  EXPECT_TRUE(summary.allOk());
  EXPECT_EQ(summary.count(PointStatus::ok), in.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const EcefVector e =
        bodyFromGeodetic(in.y[i] * kDeg, lonSign * in.x[i] * kDeg, in.z[i], a, b);
    worst = std::max({worst, std::abs(body.x[i] - e.x), std::abs(body.y[i] - e.y),
                      std::abs(body.z[i] - e.z)});
    ASSERT_NEAR(body.x[i], e.x, 1e-6) << "point " << i;
    ASSERT_NEAR(body.y[i], e.y, 1e-6) << "point " << i;
    ASSERT_NEAR(body.z[i], e.z, 1e-6) << "point " << i;
  }
  ::testing::Test::RecordProperty("worst_m", std::to_string(worst));

  // And back: longitudes are only defined off the poles.
  Points again = body;
  const SrsTransform toMap = SrsTransform::mapFromBody(srs);
  EXPECT_TRUE(toMap.transform(body.in(), again.out(), again.status).allOk());
  double worstHeight = 0.0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    SCOPED_TRACE("point " + std::to_string(i));
    worstHeight = std::max(worstHeight, std::abs(again.z[i] - in.z[i]));
    EXPECT_NEAR(again.y[i], in.y[i], back.latitudeDeg);
    EXPECT_NEAR(again.z[i], in.z[i], back.heightM);
    if (std::abs(in.y[i]) < 90.0) {
      const double dLon = std::remainder(again.x[i] - in.x[i], 360.0);
      EXPECT_NEAR(dLon, 0.0, 1e-10);
    }
  }
  ::testing::Test::RecordProperty("worst_back_height_m", std::to_string(worstHeight));
}

TEST(SrsTransform, MarsEllipsoidLongLatMatchesBodyFromGeodetic) {
  expectBodyFixedMatchesClosedForm("+proj=longlat +a=3396190 +b=3376200 +no_defs", kMarsA,
                                   kMarsB, kOnEllipsoid);
}

TEST(SrsTransform, MarsSphereIauCodeMatchesBodyFromGeodetic) {
  expectBodyFixedMatchesClosedForm("IAU_2015:49900", kMarsA, kMarsA, kOnSphere);
}

TEST(SrsTransform, MoonSphereIauCodeMatchesBodyFromGeodetic) {
  expectBodyFixedMatchesClosedForm("IAU_2015:30100", kMoonR, kMoonR, kOnSphere);
}

TEST(SrsTransform, WestPositiveOgraphicLongitudeComesFirstAndPointsWest) {
  // IAU_2015:49901 (Mars ellipsoid, planetographic) is (latitude, west longitude) in its
  // definition; GDAL's traditional order leaves it latitude first. swath's arrays are
  // longitude first for every geographic CRS, and the longitude keeps its west-positive sign.
  EXPECT_TRUE(Srs::fromUserInput("IAU_2015:49901").longitudePositiveWest);
  EXPECT_FALSE(Srs::fromUserInput("IAU_2015:49900").longitudePositiveWest);
  expectBodyFixedMatchesClosedForm("IAU_2015:49901", kMarsA, kMarsB, kOnEllipsoid, -1.0);
}

TEST(SrsTransform, PlanetocentricLatitudeOnTheEllipsoidIsConvertedToGeodetic) {
  // IAU_2015:49902: Mars ellipsoid with planetocentric latitude psi. PROJ converts psi to the
  // geodetic latitude phi (tan phi = (a/b)^2 tan psi) and takes the height along the normal.
  const Srs srs = Srs::fromUserInput("IAU_2015:49902");
  Points p;
  p.add(10.0, 45.0, 0.0);
  p.add(-120.0, -60.0, 1000.0);
  Points body = p;
  ASSERT_TRUE(SrsTransform::bodyFromMap(srs).transform(p.in(), body.out(), body.status).allOk());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double psi = p.y[i] * kDeg;
    const double phi = std::atan(kMarsA * kMarsA / (kMarsB * kMarsB) * std::tan(psi));
    const EcefVector e = bodyFromGeodetic(phi, p.x[i] * kDeg, p.z[i], kMarsA, kMarsB);
    EXPECT_NEAR(body.x[i], e.x, 1e-6);
    EXPECT_NEAR(body.y[i], e.y, 1e-6);
    EXPECT_NEAR(body.z[i], e.z, 1e-6);
  }
  // On the surface, the body-fixed direction has latitude psi itself.
  EXPECT_NEAR(std::atan2(body.z[0], std::hypot(body.x[0], body.y[0])), 45.0 * kDeg, 1e-14);
}

/// Map points of an equirectangular or polar grid, with heights.
Points mapGrid(double halfWidthM, double stepM) {
  Points p;
  for (double y = -halfWidthM; y <= halfWidthM; y += stepM) {
    for (double x = -halfWidthM; x <= halfWidthM; x += stepM) {
      p.add(x, y, 1000.0 * std::sin(x / 1e5) + 250.0);
    }
  }
  return p;
}

void expectMapRoundTrip(const Srs& srs, const Points& map, double toleranceM) {
  Points body = map;
  EXPECT_TRUE(SrsTransform::bodyFromMap(srs).transform(map.in(), body.out(), body.status).allOk());
  Points back = body;
  EXPECT_TRUE(SrsTransform::mapFromBody(srs).transform(body.in(), back.out(), back.status).allOk());
  for (std::size_t i = 0; i < map.size(); ++i) {
    ASSERT_NEAR(back.x[i], map.x[i], toleranceM) << "point " << i;
    ASSERT_NEAR(back.y[i], map.y[i], toleranceM) << "point " << i;
    ASSERT_NEAR(back.z[i], map.z[i], toleranceM) << "point " << i;
  }
}

TEST(SrsTransform, EquirectangularOnTheMarsSphereIsXOverR) {
  for (const char* definition : {"IAU_2015:49910", "+proj=eqc +R=3396190 +no_defs"}) {
    SCOPED_TRACE(definition);
    const Srs srs = Srs::fromUserInput(definition);
    EXPECT_EQ(srs.kind, SrsKind::projected);
    // 3000 km either way: +-50.6 degrees of latitude and longitude.
    const Points map = mapGrid(3.0e6, 2.5e5);
    Points body = map;
    ASSERT_TRUE(
        SrsTransform::bodyFromMap(srs).transform(map.in(), body.out(), body.status).allOk());
    for (std::size_t i = 0; i < map.size(); ++i) {
      const EcefVector e =
          bodyFromGeodetic(map.y[i] / kMarsA, map.x[i] / kMarsA, map.z[i], kMarsA, kMarsA);
      ASSERT_NEAR(body.x[i], e.x, 1e-6) << "point " << i;
      ASSERT_NEAR(body.y[i], e.y, 1e-6) << "point " << i;
      ASSERT_NEAR(body.z[i], e.z, 1e-6) << "point " << i;
    }
    expectMapRoundTrip(srs, map, 1e-6);
  }
}

TEST(SrsTransform, EquirectangularOnTheMarsEllipsoidRoundTrips) {
  expectMapRoundTrip(Srs::fromUserInput("IAU_2015:49911"), mapGrid(3.0e6, 2.5e5),
                     kOnEllipsoid.heightM);
}

TEST(SrsTransform, PolarStereographicMatchesSnyderAndRoundTrips) {
  struct Case {
    const char* definition;
    double radius;
    double pole;  // +1 north, -1 south
  };
  for (const Case& c : {Case{"IAU_2015:49930", kMarsA, 1.0}, Case{"IAU_2015:49935", kMarsA, -1.0},
                        Case{"+proj=stere +lat_0=-90 +R=1737400 +no_defs", kMoonR, -1.0}}) {
    SCOPED_TRACE(c.definition);
    const Srs srs = Srs::fromUserInput(c.definition);
    // 800 km around the pole.
    const Points map = mapGrid(8.0e5, 5.0e4);
    Points body = map;
    ASSERT_TRUE(
        SrsTransform::bodyFromMap(srs).transform(map.in(), body.out(), body.status).allOk());
    for (std::size_t i = 0; i < map.size(); ++i) {
      // Snyder 21-2 to 21-4 (north): x = rho sin lon, y = -rho cos lon; south: y = +rho cos lon,
      // rho = 2 R tan(pi/4 - |lat|/2) from the pole.
      const double rho = std::hypot(map.x[i], map.y[i]);
      const double colat = 2.0 * std::atan(rho / (2.0 * c.radius));
      const double lat = c.pole * (std::numbers::pi / 2.0 - colat);
      const double lon = std::atan2(map.x[i], -c.pole * map.y[i]);
      const EcefVector e = bodyFromGeodetic(lat, lon, map.z[i], c.radius, c.radius);
      ASSERT_NEAR(body.x[i], e.x, 1e-6) << "point " << i;
      ASSERT_NEAR(body.y[i], e.y, 1e-6) << "point " << i;
      ASSERT_NEAR(body.z[i], e.z, 1e-6) << "point " << i;
    }
    expectMapRoundTrip(srs, map, 1e-6);
  }
}

TEST(SrsTransform, FailedPointsGetNaNAndAStatusTheOthersAreKept) {
  const Srs srs = Srs::fromUserInput("IAU_2015:49900");
  Points p;
  p.add(10.0, 20.0, 0.0);                                         // ok
  p.add(10.0, 95.0, 0.0);                                         // latitude past the pole
  p.add(std::numeric_limits<double>::quiet_NaN(), 20.0, 0.0);     // not finite
  p.add(-30.0, -40.0, 100.0);                                     // ok
  Points body = p;
  const BatchSummary s = SrsTransform::bodyFromMap(srs).transform(p.in(), body.out(), body.status);
  EXPECT_EQ(s.count(PointStatus::ok), 2u);
  EXPECT_EQ(s.count(PointStatus::outOfDomain), 1u);
  EXPECT_EQ(s.count(PointStatus::invalidInput), 1u);
  EXPECT_EQ(s.firstFailureIndex, 1u);
  EXPECT_EQ(body.status[1], PointStatus::outOfDomain);
  EXPECT_EQ(body.status[2], PointStatus::invalidInput);
  for (std::size_t i : {1u, 2u}) {
    EXPECT_TRUE(std::isnan(body.x[i]) && std::isnan(body.y[i]) && std::isnan(body.z[i]));
  }
  const EcefVector e = bodyFromGeodetic(-40.0 * kDeg, -30.0 * kDeg, 100.0, kMarsA, kMarsA);
  EXPECT_NEAR(body.x[3], e.x, 1e-6);
  EXPECT_NEAR(body.z[3], e.z, 1e-6);
}

TEST(SrsTransform, InPlaceEqualsOutOfPlace) {
  const Srs srs = Srs::fromUserInput("IAU_2015:49910");
  Points in = mapGrid(1.0e6, 1.0e5);
  Points separate = in;
  const SrsTransform t = SrsTransform::bodyFromMap(srs);
  t.transform(in.in(), separate.out(), separate.status);
  t.transform(in.in(), in.out(), in.status);
  EXPECT_EQ(in.x, separate.x);
  EXPECT_EQ(in.y, separate.y);
  EXPECT_EQ(in.z, separate.z);
}

TEST(SrsTransform, CloneGivesTheSameResults) {
  const SrsTransform t = SrsTransform::bodyFromMap(Srs::fromUserInput("IAU_2015:49935"));
  const SrsTransform copy = t.clone();
  EXPECT_EQ(copy.source().name, t.source().name);
  const Points in = mapGrid(5.0e5, 1.0e5);
  Points a = in, b = in;
  t.transform(in.in(), a.out(), a.status);
  copy.transform(in.in(), b.out(), b.status);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.z, b.z);
}

TEST(SrsTransform, TwoDimensionalEquirectangularToLongLat) {
  const Srs eqc = Srs::fromUserInput("IAU_2015:49910");
  const Srs geographic = Srs::fromUserInput("IAU_2015:49900");
  const SrsTransform t(eqc, geographic);
  std::vector<double> x{0.0, 1.0e5, -2.5e6}, y{0.0, -3.0e5, 1.2e6};
  std::vector<double> lon(3), lat(3);
  std::vector<PointStatus> status(3);
  ASSERT_TRUE(t.transform(XyIn{x, y}, XyOut{lon, lat}, status).allOk());
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_NEAR(lon[i], x[i] / kMarsA / kDeg, 1e-12);
    EXPECT_NEAR(lat[i], y[i] / kMarsA / kDeg, 1e-12);
  }
}

TEST(SrsTransform, BodyFixedFrameKeepsTheDatum) {
  const Srs body = bodyFixedSrsOf(Srs::fromUserInput("IAU_2015:49911"));
  EXPECT_EQ(body.kind, SrsKind::geocentric);
  EXPECT_EQ(body.semiMajorM, kMarsA);
  EXPECT_EQ(body.semiMinorM, kMarsB);
  EXPECT_NE(body.wkt.find("Mars (2015)"), std::string::npos) << body.wkt;
}

TEST(SrsTransform, GeographicBaseOfAProjectedCrs) {
  const Srs polar = Srs::fromUserInput("IAU_2015:49935");
  const Srs base = geographicSrsOf(polar);
  EXPECT_EQ(base.kind, SrsKind::geographic);
  EXPECT_EQ(base.semiMajorM, kMarsA);
  // The base's (longitude, latitude) of the map's origin is the south pole.
  std::vector<double> x{0.0}, y{0.0};
  std::vector<PointStatus> status(1);
  ASSERT_TRUE(SrsTransform(polar, base).transform(XyIn{x, y}, XyOut{x, y}, status).allOk());
  EXPECT_NEAR(y[0], -90.0, 1e-12);
  EXPECT_EQ(geographicSrsOf(base).wkt, base.wkt);
}

TEST(SeparableGeodeticGrid, EquirectangularColumnsAndRowsAreXAndYOverR) {
  const Srs srs = Srs::fromUserInput("IAU_2015:49910");
  const GeoTransform gt{8.1e6, 100.0, 0.0, 3.0e5, 0.0, -100.0};
  const auto grid = separableGeodeticGrid(srs, gt, 300, 200);
  ASSERT_TRUE(grid.has_value());
  ASSERT_EQ(grid->longitudeDeg.size(), 300u);
  ASSERT_EQ(grid->latitudeDeg.size(), 200u);
  for (int c = 0; c < 300; c += 37) {
    EXPECT_NEAR(grid->longitudeDeg[c], (8.1e6 + (c + 0.5) * 100.0) / kMarsA / kDeg, 1e-11);
  }
  for (int r = 0; r < 200; r += 23) {
    EXPECT_NEAR(grid->latitudeDeg[r], (3.0e5 - (r + 0.5) * 100.0) / kMarsA / kDeg, 1e-11);
  }
}

TEST(SeparableGeodeticGrid, GeographicAndWestPositiveGrids) {
  const GeoTransform gt{100.0, 0.01, 0.0, 20.0, 0.0, -0.01};
  const auto east = separableGeodeticGrid(Srs::fromUserInput("IAU_2015:49900"), gt, 50, 40);
  ASSERT_TRUE(east.has_value());
  EXPECT_NEAR(east->longitudeDeg[3], 100.035, 1e-12);
  EXPECT_NEAR(east->latitudeDeg[2], 19.975, 1e-12);
  // IAU_2015:49901 counts longitude westwards: 100 W is -100 E in the body-fixed frame.
  const auto west = separableGeodeticGrid(Srs::fromUserInput("IAU_2015:49901"), gt, 50, 40);
  ASSERT_TRUE(west.has_value());
  EXPECT_NEAR(west->longitudeDeg[3], -100.035, 1e-12);
  EXPECT_NEAR(west->latitudeDeg[2], 19.975, 1e-12);
}

TEST(SeparableGeodeticGrid, PolarStereographicAndRotatedGridsAreNot) {
  const GeoTransform gt{-4.0e5, 100.0, 0.0, 4.0e5, 0.0, -100.0};
  EXPECT_FALSE(separableGeodeticGrid(Srs::fromUserInput("IAU_2015:49935"), gt, 80, 80));
  GeoTransform rotated = gt;
  rotated.rowRotation = 1.0;
  EXPECT_FALSE(separableGeodeticGrid(Srs::fromUserInput("IAU_2015:49910"), rotated, 80, 80));
}

TEST(SeparableGeodeticGrid, AgreesWithTransformingEveryPixel) {
  const Srs srs = Srs::fromUserInput("IAU_2015:49911");  // Mars ellipsoid, equirectangular
  const GeoTransform gt{-2.0e5, 250.0, 0.0, 1.5e6, 0.0, -250.0};
  const int w = 64, h = 48;
  const auto grid = separableGeodeticGrid(srs, gt, w, h);
  ASSERT_TRUE(grid.has_value());
  Points map;
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      map.add(gt.originX + (c + 0.5) * gt.pixelWidth, gt.originY + (r + 0.5) * gt.pixelHeight, 300.0);
    }
  }
  Points body = map;
  ASSERT_TRUE(SrsTransform::bodyFromMap(srs).transform(map.in(), body.out(), body.status).allOk());
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * w + c;
      const EcefVector e = bodyFromGeodetic(grid->latitudeDeg[r] * kDeg,
                                            grid->longitudeDeg[c] * kDeg, 300.0, kMarsA, kMarsB);
      ASSERT_NEAR(body.x[i], e.x, 1e-6) << "row " << r << " column " << c;
      ASSERT_NEAR(body.y[i], e.y, 1e-6) << "row " << r << " column " << c;
      ASSERT_NEAR(body.z[i], e.z, 1e-6) << "row " << r << " column " << c;
    }
  }
}

TEST(SrsTransform, DifferentBodiesHaveNoTransformation) {
  try {
    SrsTransform t(Srs::fromUserInput("IAU_2015:49900"), Srs::fromUserInput("IAU_2015:30100"));
    FAIL() << "transformed Mars into the Moon";
  } catch (const Error& e) {
    EXPECT_EQ(e.getError(), Error::INVALID_USE);
    EXPECT_NE(std::string(e.what()).find("Mars"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Moon"), std::string::npos) << e.what();
  }
}

TEST(SrsTransform, ArraysOfDifferentLengthsAreRefused) {
  const SrsTransform t = SrsTransform::bodyFromMap(Srs::fromUserInput("IAU_2015:49900"));
  std::vector<double> a(3), b(3), c(2);
  std::vector<PointStatus> status(3);
  EXPECT_THROW(t.transform(XyzIn{a, b, c}, XyzOut{a, b, b}, status), Error);
}

TEST(Srs, UnknownDefinitionIsQuoted) {
  try {
    (void)Srs::fromUserInput("IAU_2015:12345678");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'IAU_2015:12345678'"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)Srs::fromUserInput(""), Error);
}

TEST(Srs, KindsAndRadii) {
  const Srs moon = Srs::fromUserInput("IAU_2015:30100");
  EXPECT_EQ(moon.kind, SrsKind::geographic);
  EXPECT_TRUE(moon.isSphere());
  EXPECT_EQ(moon.semiMajorM, kMoonR);
  EXPECT_NE(moon.name.find("Moon"), std::string::npos);
  const Srs ellipsoid = Srs::fromUserInput("+proj=longlat +a=3396190 +b=3376200 +no_defs");
  EXPECT_FALSE(ellipsoid.isSphere());
  EXPECT_EQ(ellipsoid.semiMinorM, kMarsB);
  // The WKT rebuilds the same SRS.
  const Srs again = Srs::fromUserInput(ellipsoid.wkt);
  EXPECT_EQ(again.semiMajorM, kMarsA);
  EXPECT_EQ(again.semiMinorM, kMarsB);
}

TEST(CompareRadii, EqualRadiiAgreeOthersWarnWithBoth) {
  const Srs sphere = Srs::fromUserInput("IAU_2015:49910");
  const RadiiComparison same = compareRadii(sphere, kMarsA, kMarsA);
  EXPECT_TRUE(same.agree);
  EXPECT_TRUE(same.warning.empty());
  EXPECT_EQ(same.semiMinorDifferenceM, 0.0);

  const RadiiComparison oblate = compareRadii(sphere, kMarsA, kMarsB);
  EXPECT_FALSE(oblate.agree);
  EXPECT_EQ(oblate.semiMajorDifferenceM, 0.0);
  EXPECT_EQ(oblate.semiMinorDifferenceM, kMarsA - kMarsB);
  EXPECT_NE(oblate.warning.find("3396190.000"), std::string::npos) << oblate.warning;
  EXPECT_NE(oblate.warning.find("3376200.000"), std::string::npos) << oblate.warning;
  EXPECT_NE(oblate.warning.find("+19990.000"), std::string::npos) << oblate.warning;

  EXPECT_TRUE(compareRadii(sphere, kMarsA + 5e-4, kMarsA - 5e-4).agree);
  EXPECT_FALSE(compareRadii(sphere, kMarsA + 2e-3, kMarsA).agree);
  EXPECT_FALSE(compareRadii(sphere, std::numeric_limits<double>::quiet_NaN(), kMarsA).agree);
}

}  // namespace
}  // namespace swath
