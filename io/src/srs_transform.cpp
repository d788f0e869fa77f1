#include <swath/srs_transform.h>

#include <swath/error.h>

#include <ogr_spatialref.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "gdal_support.h"

namespace swath {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

Srs bodyFixedSrsOf(const Srs& srs) {
  detail::ensureGdalRegistered();
  const auto ogr = detail::makeOgrSrs(srs);
  if (ogr->IsGeocentric()) return srs;
  std::unique_ptr<OGRSpatialReference> geographic(ogr->CloneGeogCS());
  detail::GdalErrorCapture errors;
  OGRSpatialReference geocentric;
  const char* datum = ogr->GetAttrValue("DATUM");
  const std::string name = std::string(datum != nullptr ? datum : "unknown") + " / body-fixed";
  // The datum (and so the ellipsoid and the body) is copied, not rebuilt from the radii: PROJ
  // then sees one datum on both sides and converts, with no datum shift to look for.
  if (geographic == nullptr || geocentric.SetGeocCS(name.c_str()) != OGRERR_NONE ||
      geocentric.CopyGeogCSFrom(geographic.get()) != OGRERR_NONE) {
    throw Error(Error::INVALID_USE,
                "no body-fixed frame for the spatial reference system '" + srs.name +
                    "': " + errors.message("it has no geographic base"),
                "bodyFixedSrsOf");
  }
  return detail::srsFromOgr(geocentric, "the body-fixed frame of '" + srs.name + "'");
}

Srs geographicSrsOf(const Srs& srs) {
  if (srs.kind == SrsKind::geographic) return srs;
  detail::ensureGdalRegistered();
  const auto ogr = detail::makeOgrSrs(srs);
  detail::GdalErrorCapture errors;
  std::unique_ptr<OGRSpatialReference> geographic(ogr->CloneGeogCS());
  if (geographic == nullptr) {
    throw Error(Error::INVALID_USE,
                "the spatial reference system '" + srs.name +
                    "' has no geographic base: " + errors.message("none"),
                "geographicSrsOf");
  }
  return detail::srsFromOgr(*geographic, "the geographic base of '" + srs.name + "'");
}

SrsTransform::SrsTransform(const Srs& source, const Srs& target)
    : source_(source), target_(target) {
  detail::ensureGdalRegistered();
  const auto from = detail::makeOgrSrs(source_);
  const auto to = detail::makeOgrSrs(target_);
  detail::GdalErrorCapture errors;
  ct_.reset(OGRCreateCoordinateTransformation(from.get(), to.get()));
  if (ct_ == nullptr) {
    throw Error(Error::INVALID_USE,
                "no coordinate transformation from '" + source_.name + "' to '" + target_.name +
                    "': " + errors.message("PROJ found none"),
                "SrsTransform::SrsTransform");
  }
}

SrsTransform::SrsTransform(Srs source, Srs target,
                           std::unique_ptr<OGRCoordinateTransformation> ct)
    : source_(std::move(source)), target_(std::move(target)), ct_(std::move(ct)) {}

SrsTransform::~SrsTransform() = default;
SrsTransform::SrsTransform(SrsTransform&&) noexcept = default;
SrsTransform& SrsTransform::operator=(SrsTransform&&) noexcept = default;

SrsTransform SrsTransform::bodyFromMap(const Srs& map) {
  return SrsTransform(map, bodyFixedSrsOf(map));
}

SrsTransform SrsTransform::mapFromBody(const Srs& map) {
  return SrsTransform(bodyFixedSrsOf(map), map);
}

SrsTransform SrsTransform::clone() const {
  detail::GdalErrorCapture errors;
  std::unique_ptr<OGRCoordinateTransformation> copy(ct_->Clone());
  if (copy == nullptr) {
    throw Error(Error::INVALID_USE,
                "cannot copy the coordinate transformation from '" + source_.name + "' to '" +
                    target_.name + "': " + errors.message("OGR refused"),
                "SrsTransform::clone");
  }
  return SrsTransform(source_, target_, std::move(copy));
}

BatchSummary SrsTransform::transform(XyzIn in, XyzOut out, std::span<PointStatus> status) const {
  checkBatchSizes("SrsTransform::transform", status.size(), in, XyzIn(out));
  const std::size_t n = status.size();
  for (std::size_t i = 0; i < n; ++i) {
    status[i] = std::isfinite(in.x[i]) && std::isfinite(in.y[i]) && std::isfinite(in.z[i])
                    ? PointStatus::ok
                    : PointStatus::invalidInput;
  }
  // OGR transforms in place: copy unless `out` is `in`.
  if (out.x.data() != in.x.data()) std::copy(in.x.begin(), in.x.end(), out.x.begin());
  if (out.y.data() != in.y.data()) std::copy(in.y.begin(), in.y.end(), out.y.begin());
  if (out.z.data() != in.z.data()) std::copy(in.z.begin(), in.z.end(), out.z.begin());
  return run(n, out.x.data(), out.y.data(), out.z.data(), status);
}

BatchSummary SrsTransform::transform(XyIn in, XyOut out, std::span<PointStatus> status) const {
  checkBatchSizes("SrsTransform::transform", status.size(), in, XyIn(out));
  const std::size_t n = status.size();
  for (std::size_t i = 0; i < n; ++i) {
    status[i] = std::isfinite(in.x[i]) && std::isfinite(in.y[i]) ? PointStatus::ok
                                                                  : PointStatus::invalidInput;
  }
  if (out.x.data() != in.x.data()) std::copy(in.x.begin(), in.x.end(), out.x.begin());
  if (out.y.data() != in.y.data()) std::copy(in.y.begin(), in.y.end(), out.y.begin());
  return run(n, out.x.data(), out.y.data(), nullptr, status);
}

BatchSummary SrsTransform::run(std::size_t n, double* x, double* y, double* z,
                               std::span<PointStatus> status) const {
  if (n == 0) return {};
  success_.assign(n, 0);
  {
    // A batch with failed points makes OGR return FALSE and post an error: the per-point
    // flags say which, and nothing is printed.
    detail::GdalErrorCapture quiet;
    // OGR takes an int count: go through very large batches in pieces.
    constexpr std::size_t kMaxPiece = 1u << 30;
    for (std::size_t begin = 0; begin < n; begin += kMaxPiece) {
      const std::size_t count = std::min(kMaxPiece, n - begin);
      ct_->Transform(static_cast<int>(count), x + begin, y + begin,
                     z != nullptr ? z + begin : nullptr, nullptr, success_.data() + begin);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const bool finite = std::isfinite(x[i]) && std::isfinite(y[i]) &&
                        (z == nullptr || std::isfinite(z[i]));
    if (status[i] == PointStatus::ok && (success_[i] == 0 || !finite)) {
      status[i] = PointStatus::outOfDomain;
    }
    if (status[i] != PointStatus::ok) {
      x[i] = kNaN;
      y[i] = kNaN;
      if (z != nullptr) z[i] = kNaN;
    }
  }
  return BatchSummary::of(status);
}

std::optional<SeparableGeodeticGrid> separableGeodeticGrid(const Srs& map, const GeoTransform& gt,
                                                           int width, int height) {
  if (width < 1 || height < 1 || gt.rowRotation != 0.0 || gt.columnRotation != 0.0) {
    return std::nullopt;
  }
  const Srs geographic = geographicSrsOf(map);
  if (geographic.kind != SrsKind::geographic) return std::nullopt;
  const double lonSign = geographic.longitudePositiveWest ? -1.0 : 1.0;
  const auto columnX = [&](double col) { return gt.originX + (col + 0.5) * gt.pixelWidth; };
  const auto rowY = [&](double row) { return gt.originY + (row + 0.5) * gt.pixelHeight; };

  SeparableGeodeticGrid grid;
  grid.longitudeDeg.resize(static_cast<std::size_t>(width));
  grid.latitudeDeg.resize(static_cast<std::size_t>(height));
  const SrsTransform toGeographic(map, geographic);
  // The middle row's columns and the middle column's rows.
  {
    std::vector<double> x(grid.longitudeDeg.size());
    std::vector<double> y(x.size(), rowY(height / 2));
    for (int c = 0; c < width; ++c) x[static_cast<std::size_t>(c)] = columnX(c);
    std::vector<PointStatus> status(x.size());
    if (!toGeographic.transform(XyIn{x, y}, XyOut{x, y}, status).allOk()) return std::nullopt;
    for (std::size_t c = 0; c < x.size(); ++c) grid.longitudeDeg[c] = lonSign * x[c];
  }
  {
    std::vector<double> y(grid.latitudeDeg.size());
    std::vector<double> x(y.size(), columnX(width / 2));
    for (int r = 0; r < height; ++r) y[static_cast<std::size_t>(r)] = rowY(r);
    std::vector<PointStatus> status(y.size());
    if (!toGeographic.transform(XyIn{x, y}, XyOut{x, y}, status).allOk()) return std::nullopt;
    grid.latitudeDeg = y;
  }
  // The check: corners, centre and a diagonal, each through OGR on its own.
  std::vector<int> cols, rows;
  for (int k = 0; k <= 8; ++k) {
    cols.push_back(static_cast<int>((static_cast<long long>(width - 1) * k) / 8));
    rows.push_back(static_cast<int>((static_cast<long long>(height - 1) * k) / 8));
  }
  cols.insert(cols.end(), {0, width - 1, width - 1});
  rows.insert(rows.end(), {height - 1, 0, height - 1});
  std::vector<double> x(cols.size()), y(rows.size());
  for (std::size_t k = 0; k < cols.size(); ++k) {
    x[k] = columnX(cols[k]);
    y[k] = rowY(rows[k]);
  }
  std::vector<PointStatus> status(x.size());
  if (!toGeographic.transform(XyIn{x, y}, XyOut{x, y}, status).allOk()) return std::nullopt;
  constexpr double kToleranceDeg = 1e-9;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double dLon = std::remainder(
        lonSign * x[k] - grid.longitudeDeg[static_cast<std::size_t>(cols[k])], 360.0);
    const double dLat = y[k] - grid.latitudeDeg[static_cast<std::size_t>(rows[k])];
    if (!(std::abs(dLon) <= kToleranceDeg && std::abs(dLat) <= kToleranceDeg)) {
      return std::nullopt;
    }
  }
  return grid;
}

RadiiComparison compareRadii(const Srs& dem, double isdSemiMajorM, double isdSemiMinorM,
                             double toleranceM) {
  RadiiComparison c;
  c.semiMajorDifferenceM = dem.semiMajorM - isdSemiMajorM;
  c.semiMinorDifferenceM = dem.semiMinorM - isdSemiMinorM;
  // Written so that a NaN radius disagrees.
  c.agree = std::abs(c.semiMajorDifferenceM) <= toleranceM &&
            std::abs(c.semiMinorDifferenceM) <= toleranceM;
  if (!c.agree) {
    char line[320];
    std::snprintf(line, sizeof line,
                  "the DEM's radii (%.3f, %.3f m, '%s') differ from the ISD's (%.3f, %.3f m) "
                  "by (%+.3f, %+.3f m): heights are taken above the DEM's own ellipsoid",
                  dem.semiMajorM, dem.semiMinorM, dem.name.c_str(), isdSemiMajorM,
                  isdSemiMinorM, c.semiMajorDifferenceM, c.semiMinorDifferenceM);
    c.warning = line;
  }
  return c;
}

}  // namespace swath
