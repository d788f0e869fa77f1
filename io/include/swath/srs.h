#pragma once
/// A spatial reference system as swath sees it: its definition (WKT2 and PROJJSON, as GDAL and
/// PROJ export it), its kind, and the semi-axes of its ellipsoid or sphere in metres.
///
/// Anything OGRSpatialReference::SetFromUserInput accepts defines one: an authority code
/// ("IAU_2015:49900" Mars sphere, "IAU_2015:49910" Mars equirectangular, "IAU_2015:30100" Moon;
/// PROJ 9.1 ships the IAU_2015 catalogue), a PROJ string ("+proj=eqc +R=3396190 +no_defs"),
/// WKT or PROJJSON. The Srs keeps the text, not an OGR object, so it can be copied between
/// threads freely; OGR objects are rebuilt from it where needed.

#include <string>
#include <string_view>

namespace swath {

enum class SrsKind {
  geographic,  ///< longitude, latitude (degrees); a height, when there is one, is ellipsoidal
  projected,   ///< map x, y (metres) of a projection of a geographic CRS
  geocentric,  ///< body-fixed Cartesian X, Y, Z (metres)
  other,       ///< anything else OGR knows (vertical, engineering, ...); not usable as a DEM's
};

struct Srs {
  std::string wkt;       ///< WKT2_2019, multi-line
  std::string projjson;  ///< PROJJSON
  std::string name;      ///< the CRS's name ("Mars (2015) - Sphere / Ocentric")
  SrsKind kind = SrsKind::other;
  double semiMajorM = 0.0;  ///< equatorial radius of the ellipsoid or sphere
  double semiMinorM = 0.0;  ///< polar radius (== semiMajorM for a sphere)
  /// True for a geographic CRS whose longitude axis points west (IAU "Ographic" CRSs of bodies
  /// with prograde rotation, e.g. IAU_2015:49901): its longitudes increase westwards.
  bool longitudePositiveWest = false;

  bool isSphere() const { return semiMajorM == semiMinorM; }

  /// Parses `definition` (see above). Throws swath::Error (INVALID_USE) quoting the definition
  /// and GDAL's reason when OGR does not understand it or it has no ellipsoid.
  static Srs fromUserInput(std::string_view definition);
};

}  // namespace swath
