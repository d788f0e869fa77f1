#pragma once
/// A synthetic but physically sensible DEM of a Mars-sized body, and its shaded relief: the
/// ground truth of swath's synthetic scenes (swath synth, the pipeline tests, the demo).
///
/// Relief, in metres above the SRS's sphere or ellipsoid (all evaluated at pixel centres in map
/// coordinates, so that every pixel is computed independently, in parallel, deterministically):
/// - regional relief: two octaves of value noise with wavelengths of the region's size;
/// - rough terrain: fractional Brownian motion (value noise, octaves halving in wavelength
///   down to two pixels, amplitude ratio 2^-H per octave with Hurst exponent H = 0.8, the
///   range measured on Mars by MOLA, Orosei et al. 2003, JGR 108(E4) 8023);
/// - impact craters, diameters drawn from a cumulative size-frequency law N(>D) ~ D^-2 (about
///   the slope of Martian crater populations of a few km, Hartmann 2005, Icarus 174), laid
///   down largest (oldest) first, each added to the surface it forms in and erasing, inside
///   it, the rough terrain's octaves finer than itself (four fifths at its centre). Simple craters (D < 7 km, the Martian simple-to-complex transition): a
///   paraboloidal bowl 0.2 D deep from rim crest to floor, rim 0.04 D high (after Pike 1977,
///   fresh lunar craters). Complex craters: depth 0.36 D^0.49 and rim height 0.02 D^0.84 (km,
///   after Garvin, Sakimoto & Frawley 2003, 6th Int. Conf. on Mars, abstract 3277), a flat
///   floor over 40 % of the radius and a central peak. Outside the rim an ejecta blanket
///   thinning as (r / R)^-3 (McGetchin, Settle & Head 1973, EPSL 20), tapered to nothing by 4 R.
/// Heights stay within about +-5 km for the default amplitudes.
///
/// The grid is north-up in a projected SRS in metres (equirectangular Mars sphere,
/// IAU_2015:49910, by default), centred on a given longitude and latitude.

#include <swath/execution/executor.h>
#include <swath/surface/dem_grid.h>

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace swath {

struct SyntheticDemOptions {
  int width = 1024;
  int height = 1024;
  double pixelSizeM = 100.0;  ///< square pixels, map metres
  double centreLongitudeDeg = 0.0;
  double centreLatitudeDeg = 0.0;
  /// A projected SRS in metres. Slopes are taken in map metres, which are ground metres along
  /// the standard parallel of an equirectangular projection (the equator, for the default):
  /// far from it, use an SRS whose standard parallel is the centre latitude
  /// ("+proj=eqc +lat_ts=40 +lon_0=... +R=3396190 +units=m +no_defs").
  std::string srs = "IAU_2015:49910";
  std::uint64_t seed = 1;
  int craterCount = 120;
  double regionalAmplitudeM = 1200.0;  ///< of the regional relief's first octave
  double roughAmplitudeM = 400.0;      ///< of the rough terrain's first octave
};

/// One crater of a synthetic DEM, in map coordinates.
struct Crater {
  double centreX = 0.0;
  double centreY = 0.0;
  double diameterM = 0.0;
  double depthM = 0.0;      ///< from the rim crest to the floor
  double rimHeightM = 0.0;  ///< of the rim crest above the surroundings
};

struct SyntheticDem {
  DemGrid grid;
  std::vector<float> heightsM;  ///< row-major, top row first; Float32 as written
  std::vector<Crater> craters;  ///< in the order they were laid down
};

/// The DEM for `options`. The same options give the same heights, bit for bit, whatever the
/// executor's thread count. Throws swath::Error (INVALID_USE) for a non-positive size or pixel,
/// or an SRS that is not projected.
SyntheticDem makeSyntheticDem(const SyntheticDemOptions& options, Executor& executor);

/// The sun, for shading: azimuth clockwise from north (map +y), elevation above the horizon.
/// GDAL's gdaldem hillshade defaults (315, 45): light from the north-west.
struct SunDirection {
  double azimuthDeg = 315.0;
  double elevationDeg = 45.0;
};

/// Lambertian shaded relief of `heightsM` on `grid`: max(0, n . s) for the surface normal n
/// (from central differences, one-sided at the edges, in map metres) and the unit vector s
/// towards the sun; in [0, 1], sin(elevation) on flat ground, NaN where a height needed is
/// NaN. Throws swath::Error (INVALID_USE) when the geotransform is rotated or the sizes
/// disagree.
std::vector<float> shadedRelief(const DemGrid& grid, std::span<const float> heightsM,
                                const SunDirection& sun, Executor& executor);

}  // namespace swath
