#include <swath/synthetic/synthetic_dem.h>

#include <swath/error.h>
#include <swath/raster.h>
#include <swath/srs_transform.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace swath {

namespace {

constexpr double kHurst = 0.8;
constexpr double kSimpleToComplexM = 7000.0;
constexpr double kEjectaEnd = 4.0;  // radii
constexpr double kFloorFraction = 0.4;

/// SplitMix64 (Steele, Lea & Flood 2014): a counter-based hash, so that a lattice value
/// depends on its coordinates and the seed only, never on evaluation order.
constexpr std::uint64_t splitMix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// Uniform in [0, 1) from the top 53 bits (the standard library's distributions are not the
/// same on every platform; this is).
double unitFrom(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

/// The key of noise layer `layer`: each layer is an independent lattice.
std::uint64_t layerKey(std::uint64_t layer, std::uint64_t seed) {
  return splitMix(seed ^ splitMix(layer));
}

/// The lattice value in [-1, 1] at integer (i, j) of the layer with key `key`: one SplitMix64
/// round of a Weyl-style combination of the coordinates (odd 64-bit multipliers).
double latticeValue(std::int64_t i, std::int64_t j, std::uint64_t key) {
  const std::uint64_t h = splitMix(key + static_cast<std::uint64_t>(i) * 0x9e3779b97f4a7c15ULL +
                                   static_cast<std::uint64_t>(j) * 0xc2b2ae3d27d4eb4fULL);
  return 2.0 * unitFrom(h) - 1.0;
}

/// Quintic fade 6t^5 - 15t^4 + 10t^3 (Perlin 2002): continuous slope and curvature.
double fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

/// Value noise in [-1, 1] at (u, v) in lattice units.
double valueNoise(double u, double v, std::uint64_t key) {
  const double fu = std::floor(u);
  const double fv = std::floor(v);
  const auto i = static_cast<std::int64_t>(fu);
  const auto j = static_cast<std::int64_t>(fv);
  const double s = fade(u - fu);
  const double t = fade(v - fv);
  const double v00 = latticeValue(i, j, key);
  const double v10 = latticeValue(i + 1, j, key);
  const double v01 = latticeValue(i, j + 1, key);
  const double v11 = latticeValue(i + 1, j + 1, key);
  const double bottom = v00 + s * (v10 - v00);
  const double top = v01 + s * (v11 - v01);
  return bottom + t * (top - bottom);
}

/// The ratio of successive octaves' amplitudes (fractional Brownian motion).
double octaveRatio() { return std::pow(2.0, -kHurst); }

/// Octaves of value noise from `wavelengthM` down to `shortestM`, amplitude scaled by 2^-H a
/// halving (fractional Brownian motion).
double fractalNoise(double x, double y, double amplitudeM, double wavelengthM, double shortestM,
                    std::uint64_t firstLayer, std::uint64_t seed) {
  double sum = 0.0;
  double amplitude = amplitudeM;
  double wavelength = wavelengthM;
  for (std::uint64_t layer = firstLayer; wavelength >= shortestM; ++layer) {
    sum += amplitude * valueNoise(x / wavelength, y / wavelength, layerKey(layer, seed));
    amplitude *= octaveRatio();
    wavelength *= 0.5;
  }
  return sum;
}

/// The most octaves the rough terrain can have (wavelengths halve from the region's quarter
/// down to two pixels: 2^30 pixels is beyond any raster).
constexpr int kMaxOctaves = 30;

double smoothstep(double edge0, double edge1, double x) {
  const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

/// Height of a crater's profile at r radii from its centre, relative to the surroundings.
double craterProfile(const Crater& c, double r) {
  const double rim = c.rimHeightM;
  if (r >= 1.0) {
    return rim / (r * r * r) * (1.0 - smoothstep(kEjectaEnd - 1.0, kEjectaEnd, r));
  }
  const bool complex = c.diameterM >= kSimpleToComplexM;
  if (!complex) return rim - c.depthM * (1.0 - r * r);
  // A flat floor inside kFloorFraction, the bowl's walls outside it, and a central peak of
  // 30 % of the depth over a tenth of the radius.
  const double wall = std::min(1.0, (1.0 - r * r) / (1.0 - kFloorFraction * kFloorFraction));
  const double peak = 0.3 * c.depthM * std::exp(-(r / 0.1) * (r / 0.1));
  return rim - c.depthM * wall + peak;
}

/// How much of the earlier relief finer than a crater survives at r radii from its centre:
/// a fifth at the centre, all of it beyond the rim. Relief coarser than the crater is the
/// pre-impact surface the crater forms in, and stays.
double survival(double r) { return 0.2 + 0.8 * smoothstep(0.3, 1.1, r); }

std::vector<Crater> layCraters(const SyntheticDemOptions& o, const DemGrid& grid) {
  const double widthM = o.width * o.pixelSizeM;
  const double heightM = o.height * o.pixelSizeM;
  const double smallest = 8.0 * o.pixelSizeM;
  const double largest = std::max(smallest, 0.25 * std::min(widthM, heightM));
  const double ratio2 = (smallest / largest) * (smallest / largest);
  std::vector<Crater> craters;
  craters.reserve(static_cast<std::size_t>(std::max(o.craterCount, 0)));
  std::uint64_t counter = splitMix(o.seed ^ 0x637261746572ULL);  // "crater"
  const auto next = [&] { return unitFrom(counter = splitMix(counter)); };
  for (int k = 0; k < o.craterCount; ++k) {
    Crater c;
    // Inverse of the truncated Pareto law N(>D) ~ D^-2 on [smallest, largest].
    c.diameterM = smallest / std::sqrt(1.0 - next() * (1.0 - ratio2));
    // Centres over the region and a margin of a largest radius, so that rims cross the edges.
    c.centreX = grid.geoTransform.originX - 0.5 * largest + next() * (widthM + largest);
    c.centreY = grid.geoTransform.originY + 0.5 * largest - next() * (heightM + largest);
    const double dKm = c.diameterM / 1000.0;
    if (c.diameterM < kSimpleToComplexM) {
      c.depthM = 0.2 * c.diameterM;
      c.rimHeightM = 0.04 * c.diameterM;
    } else {
      c.depthM = 360.0 * std::pow(dKm, 0.49);
      c.rimHeightM = 20.0 * std::pow(dKm, 0.84);
    }
    craters.push_back(c);
  }
  // Oldest (largest) first; ties cannot reorder anything (stable on the draw order).
  std::stable_sort(craters.begin(), craters.end(),
                   [](const Crater& a, const Crater& b) { return a.diameterM > b.diameterM; });
  return craters;
}

}  // namespace

SyntheticDem makeSyntheticDem(const SyntheticDemOptions& o, Executor& executor) {
  constexpr const char* kFunction = "makeSyntheticDem";
  if (o.width < 1 || o.height < 1 || !(o.pixelSizeM > 0.0) || !std::isfinite(o.pixelSizeM)) {
    throw Error(Error::INVALID_USE,
                "a synthetic DEM needs a positive size and pixel size", kFunction);
  }
  SyntheticDem dem;
  dem.grid.width = o.width;
  dem.grid.height = o.height;
  dem.grid.srs = Srs::fromUserInput(o.srs);
  if (dem.grid.srs.kind != SrsKind::projected) {
    throw Error(Error::INVALID_USE,
                "a synthetic DEM needs a projected SRS in metres, not '" + dem.grid.srs.name + "'",
                kFunction);
  }
  // The centre's map coordinates, through the SRS's own geographic base.
  std::vector<double> cx{o.centreLongitudeDeg}, cy{o.centreLatitudeDeg};
  std::vector<PointStatus> status(1);
  SrsTransform(geographicSrsOf(dem.grid.srs), dem.grid.srs)
      .transform(XyIn{cx, cy}, XyOut{cx, cy}, status);
  if (status[0] != PointStatus::ok) {
    throw Error(Error::INVALID_USE,
                "the centre of the synthetic DEM is outside its SRS '" + dem.grid.srs.name + "'",
                kFunction);
  }
  const double widthM = o.width * o.pixelSizeM;
  const double heightM = o.height * o.pixelSizeM;
  dem.grid.geoTransform = GeoTransform{cx[0] - 0.5 * widthM, o.pixelSizeM, 0.0,
                                       cy[0] + 0.5 * heightM, 0.0, -o.pixelSizeM};
  dem.craters = layCraters(o, dem.grid);

  const double regionM = std::max(widthM, heightM);
  const double shortestM = 2.0 * o.pixelSizeM;
  const std::uint64_t seed = splitMix(o.seed);
  dem.heightsM.assign(dem.grid.pixelCount(), 0.0f);
  const GeoTransform gt = dem.grid.geoTransform;
  const auto& craters = dem.craters;
  std::uint64_t roughKeys[kMaxOctaves];
  for (int k = 0; k < kMaxOctaves; ++k) roughKeys[k] = layerKey(16 + static_cast<std::uint64_t>(k), seed);
  executor.summarise(static_cast<std::size_t>(o.height), 4, [&](std::size_t r0, std::size_t r1) {
    for (std::size_t row = r0; row < r1; ++row) {
      const double y = gt.originY + (static_cast<double>(row) + 0.5) * gt.pixelHeight;
      for (int col = 0; col < o.width; ++col) {
        const double x = gt.originX + (col + 0.5) * gt.pixelWidth;
        // Regional relief: layers 0-1; rough terrain: layers from 16 (disjoint lattices), one
        // value an octave so that each crater can erase the octaves finer than itself.
        const double regional =
            fractalNoise(x, y, o.regionalAmplitudeM, regionM, 0.5 * regionM, 0, seed);
        double octave[kMaxOctaves];
        double octaveWavelength[kMaxOctaves];
        int octaves = 0;
        double amplitude = o.roughAmplitudeM;
        for (double wl = 0.25 * regionM; wl >= shortestM && octaves < kMaxOctaves; wl *= 0.5) {
          octave[octaves] = amplitude * valueNoise(x / wl, y / wl, roughKeys[octaves]);
          octaveWavelength[octaves] = wl;
          amplitude *= octaveRatio();
          ++octaves;
        }
        double relief = 0.0;
        for (const Crater& c : craters) {
          const double radius = 0.5 * c.diameterM;
          const double dx = x - c.centreX;
          const double dy = y - c.centreY;
          const double reach = kEjectaEnd * radius;
          if (std::abs(dx) >= reach || std::abs(dy) >= reach) continue;
          const double r = std::hypot(dx, dy) / radius;
          if (r >= kEjectaEnd) continue;
          const double keep = survival(r);
          for (int k = 0; k < octaves; ++k) {
            if (octaveWavelength[k] < c.diameterM) octave[k] *= keep;
          }
          relief += craterProfile(c, r);
        }
        double local = relief;
        for (int k = 0; k < octaves; ++k) local += octave[k];
        dem.heightsM[row * static_cast<std::size_t>(o.width) + static_cast<std::size_t>(col)] =
            static_cast<float>(regional + local);
      }
    }
    return BatchSummary{};
  });
  return dem;
}

std::vector<float> shadedRelief(const DemGrid& grid, std::span<const float> heightsM,
                                const SunDirection& sun, Executor& executor) {
  constexpr const char* kFunction = "shadedRelief";
  const GeoTransform& gt = grid.geoTransform;
  if (heightsM.size() != grid.pixelCount()) {
    throw Error(Error::INVALID_USE,
                "shadedRelief: " + std::to_string(heightsM.size()) + " heights for a grid of " +
                    std::to_string(grid.pixelCount()) + " pixels",
                kFunction);
  }
  if (gt.rowRotation != 0.0 || gt.columnRotation != 0.0 || gt.pixelWidth == 0.0 ||
      gt.pixelHeight == 0.0) {
    throw Error(Error::INVALID_USE, "shadedRelief needs a north-up grid (no rotation terms)",
                kFunction);
  }
  constexpr double kDeg = std::numbers::pi / 180.0;
  const double az = sun.azimuthDeg * kDeg;
  const double el = sun.elevationDeg * kDeg;
  // Towards the sun in (east, north, up).
  const double sx = std::sin(az) * std::cos(el);
  const double sy = std::cos(az) * std::cos(el);
  const double sz = std::sin(el);
  const int w = grid.width;
  const int h = grid.height;
  std::vector<float> shade(grid.pixelCount());
  const auto at = [&](int row, int col) {
    return static_cast<double>(heightsM[static_cast<std::size_t>(row) * w + col]);
  };
  executor.summarise(static_cast<std::size_t>(h), 8, [&](std::size_t r0, std::size_t r1) {
    for (std::size_t rr = r0; rr < r1; ++rr) {
      const int row = static_cast<int>(rr);
      const int up = std::max(row - 1, 0);
      const int down = std::min(row + 1, h - 1);
      for (int col = 0; col < w; ++col) {
        const int left = std::max(col - 1, 0);
        const int right = std::min(col + 1, w - 1);
        // Map-metre slopes: dz/dx along a row (east for pixelWidth > 0), dz/dy down a column
        // (map y changes by pixelHeight a line, negative for north-up).
        const double dzdx = right > left ? (at(row, right) - at(row, left)) /
                                               ((right - left) * gt.pixelWidth)
                                         : 0.0;
        const double dzdy = down > up ? (at(down, col) - at(up, col)) /
                                            ((down - up) * gt.pixelHeight)
                                      : 0.0;
        // n = (-dz/dx, -dz/dy, 1) / |.|
        const double lit = (-dzdx * sx - dzdy * sy + sz) / std::sqrt(dzdx * dzdx + dzdy * dzdy + 1.0);
        shade[rr * static_cast<std::size_t>(w) + static_cast<std::size_t>(col)] =
            std::isnan(lit) ? std::numeric_limits<float>::quiet_NaN()
                            : static_cast<float>(std::max(0.0, lit));
      }
    }
    return BatchSummary{};
  });
  return shade;
}

}  // namespace swath
