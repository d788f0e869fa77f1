#pragma once
/// The line scanner's look-up table of groundToImage (built once per model by the engine's
/// LineScanModel) and its model of the detector-line residual: position and attitude linear
/// between table nodes, the distortion as the tabulated bend of the detector line. The table's
/// Newton finds the root of that model, where the exact search starts. Plain arrays, so that
/// the lanes of line_table_batch.h read the same table as the per-point functions here.

#include <swath/distortion/lanes.h>
#include <swath/pose_interpolation.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

namespace swath::line_scan {

/// One node: sensor position (body-fixed m) and the transposed attitude matrix (sensor from
/// body, row-major) at table line lambda0 + j * lineStep. Twelve doubles, contiguous: the
/// lanes index a node's values from its first.
struct LineTableNode {
  double c[3];
  double rt[9];
};
static_assert(sizeof(LineTableNode) == 12 * sizeof(double));

struct LineTable {
  double lambda0 = 0.0;
  double lineStep = 1.0;
  double invLineStep = 1.0;
  std::vector<LineTableNode> nodes;
  /// The undistorted detector line's offset (image lines) at equally spaced undistorted
  /// samples sigma0 + k * sampleStep.
  double sigma0 = 0.0;
  double sampleStep = 1.0;
  double invSampleStep = 1.0;
  std::vector<double> bend;
  /// The detector sample whose undistorted image has undistorted sample sigma, at the
  /// bend's nodes (empty without a bend): where the projector's sample search starts.
  std::vector<double> detectorSample;
  /// Line offset of an undistorted focal-plane point: (lineA + lineB x + lineC y).
  double lineA = 0.0, lineB = 0.0, lineC = 0.0;
  double sampleA = 0.0, sampleB = 0.0, sampleC = 0.0;
  /// focal length (mm) times zDirection: computeDetectorView's scale.
  double focalScale = 1.0;
  /// The sign of the sensor-frame z of the ground the camera sees (-1 when its look vectors
  /// point at the body, +1 when they point away from it, as for real ISDs): points on the
  /// other side are the imaging line's extension behind the camera, which groundToImage
  /// must not converge to.
  double viewSide = -1.0;
  /// First guess of the line of a ground point X, a quadratic in d = X - fitCentre:
  /// fitLine0 + fitGradient . d + sum_k fitQuadratic[k] m_k(u), u = d * fitScale and m_k the
  /// six monomials u0^2, u0 u1, u0 u2, u1^2, u1 u2, u2^2 (lineFirstGuess).
  std::array<double, 3> fitCentre{};
  std::array<double, 3> fitGradient{};
  double fitLine0 = 0.0;
  double fitScale = 0.0;
  std::array<double, 6> fitQuadratic{};
  /// The exact search's start (exactSearchStartOf): per node interval j, the exact model's
  /// root less the table's at the interval's middle, divided by tau (1 - tau) there (empty:
  /// none). The table interpolates the pose linearly, so its root is off the exact one by
  /// about tau (1 - tau) times the pose's curvature over the interval.
  std::vector<double> rootCorrection;
};

/// The table model of the residual and its derivative in the line, on lane type T (double
/// for one point, a SIMD vector for many: distortion/lanes.h). `valid` is false where x is
/// not on the side of the camera it images, or the model is not finite there.
template <class T>
struct TableResidualOf {
  T value;
  T slope;
  distortion::MaskOf<T> valid;
};

/// The table's line interval j (0 <= j <= last) of fractional index f, as a whole number of
/// type T: clampedIndex's clamp, then truncation (a conversion for one point, as clampedIndex,
/// which needs no libm call on the baseline target).
template <class T>
T tableIntervalOf(const T& f, double last) {
  using distortion::select;
  T c = select(f < last, f, distortion::splat<T>(last));
  c = select(c > 0.0, c, distortion::splat<T>(0.0));
  if constexpr (std::is_same_v<T, double>) {
    return static_cast<double>(static_cast<long>(c));
  } else {
    return truncOf(c);
  }
}

/// values[offset + index] per lane, `index` a whole number in range: for one point, one
/// integer conversion of the index, made once (not one a value read, as gatherOf).
template <class T>
struct TableReader {
  const double* values;
  T index;
  T at(std::size_t offset) const { return gatherOf(values + offset, index); }
};
template <>
struct TableReader<double> {
  TableReader(const double* v, double index) : values(v + static_cast<long>(index)) {}
  const double* values;
  double at(std::size_t offset) const { return values[offset]; }
};

template <class T>
TableResidualOf<T> tableResidualOf(const LineTable& t, const T x[3], const T& line) {
  const double last = static_cast<double>(t.nodes.size()) - 2.0;
  const T f = (line - t.lambda0) * t.invLineStep;
  const T j = tableIntervalOf(f, last);
  const T tau = f - j;
  // Node j's twelve values from its first (LineTableNode is contiguous), node j + 1's twelve
  // after them.
  const TableReader<T> node{t.nodes.front().c, j * 12.0};
  const auto n0 = [&](int k) { return node.at(static_cast<std::size_t>(k)); };
  const auto n1 = [&](int k) { return node.at(static_cast<std::size_t>(12 + k)); };
  const double invStep = t.invLineStep;
  T w[3], dw[3];
  for (int i = 0; i < 3; ++i) {
    const T c0 = n0(i);
    const T dc = n1(i) - c0;
    w[i] = x[i] - (c0 + tau * dc);
    dw[i] = -dc * invStep;
  }
  T v[3], dv[3];
  for (int row = 0; row < 3; ++row) {
    T vr = distortion::splat<T>(0.0), dvr = distortion::splat<T>(0.0);
    for (int i = 0; i < 3; ++i) {
      const T e0 = n0(3 + 3 * row + i);
      const T de = n1(3 + 3 * row + i) - e0;
      const T e = e0 + tau * de;
      vr = vr + e * w[i];
      dvr = dvr + (de * invStep * w[i] + e * dw[i]);
    }
    v[row] = vr;
    dv[row] = dvr;
  }
  const distortion::MaskOf<T> seen = v[2] * t.viewSide > 0.0;
  const double fz = t.focalScale;
  const T iz = 1.0 / v[2];
  const T ux = fz * v[0] * iz, uy = fz * v[1] * iz;
  const T dux = fz * (dv[0] * v[2] - v[0] * dv[2]) * iz * iz;
  const T duy = fz * (dv[1] * v[2] - v[1] * dv[2]) * iz * iz;
  const T lineOffset = t.lineA + t.lineB * ux + t.lineC * uy;
  const T dLine = t.lineB * dux + t.lineC * duy;
  const T sigma = t.sampleA + t.sampleB * ux + t.sampleC * uy;
  const T dSigma = t.sampleB * dux + t.sampleC * duy;
  const T fb = (sigma - t.sigma0) * t.invSampleStep;
  const T b = tableIntervalOf(fb, static_cast<double>(t.bend.size()) - 2.0);
  const TableReader<T> bendAt{t.bend.data(), b};
  const T b0 = bendAt.at(0);
  const T db = bendAt.at(1) - b0;
  const T bend = b0 + (fb - b) * db;
  TableResidualOf<T> out{lineOffset - bend, dLine - db * t.invSampleStep * dSigma, seen};
  // Finite: v - v is zero (not NaN) for finite v alone.
  out.valid = seen && (out.value - out.value == 0.0) && (out.slope - out.slope == 0.0);
  return out;
}

/// The detector sample of a point of undistorted sample sigma (LineTable::detectorSample,
/// linear between its nodes), on lane type T: sigma itself where the table has no bend.
template <class T>
T detectorSampleOf(const LineTable& t, const T& sigma) {
  const std::size_t nb = t.detectorSample.size();
  if (nb < 2) return sigma;
  const T fb = (sigma - t.sigma0) * t.invSampleStep;
  const T b = tableIntervalOf(fb, static_cast<double>(nb) - 2.0);
  const TableReader<T> node{t.detectorSample.data(), b};
  const T s0 = node.at(0);
  return s0 + (fb - b) * (node.at(1) - s0);
}

/// Where the exact search's sample search starts on a cold start (the engine's
/// LineScanProjector::sampleStart): the detector sample of the undistorted focal-plane point
/// (px, py) the projection gives, within a few thousandths of a pixel.
template <class T>
T coldSampleOf(const LineTable& t, const T& px, const T& py) {
  return detectorSampleOf(t, t.sampleA + t.sampleB * px + t.sampleC * py);
}

/// The fitted line of ground point x (LineTable::fitQuadratic): where the table's Newton
/// starts.
template <class T>
T lineFirstGuessOf(const LineTable& t, const T x[3]) {
  const T d[3] = {x[0] - t.fitCentre[0], x[1] - t.fitCentre[1], x[2] - t.fitCentre[2]};
  const T u[3] = {d[0] * t.fitScale, d[1] * t.fitScale, d[2] * t.fitScale};
  const auto& q = t.fitQuadratic;
  const T curved = u[0] * (q[0] * u[0] + q[1] * u[1] + q[2] * u[2]) +
                   u[1] * (q[3] * u[1] + q[4] * u[2]) + q[5] * u[2] * u[2];
  return t.fitLine0 + (t.fitGradient[0] * d[0] + t.fitGradient[1] * d[1] +
                       t.fitGradient[2] * d[2]) + curved;
}

inline double lineFirstGuess(const LineTable& t, const double x[3]) {
  return lineFirstGuessOf<double>(t, x);
}

/// The table's Newton stops once a step moves the line by at most 1e-7 lines, or once a step
/// is at most `stopStep` lines (then without evaluating again). The cold search of
/// groundToImage passes kTableAcceptStep: the error a step delta leaves is about K delta^2 (K
/// the residual's relative curvature, at most 1e-3 per line on real ISDs, the engine's
/// line_scan_projector.h), here at most 1e-5 lines, below the table model's own distance from
/// the exact root (1e-4 to 3e-3 lines) that the exact search removes anyway. The secant and
/// the pipelines' projector keep the tight root (stopStep 0).
inline constexpr double kTableAcceptStep = 0.1;

/// The table's lines [lo, hi], to which its Newton keeps the line.
inline double tableFirstLine(const LineTable& t) { return t.lambda0; }
inline double tableLastLine(const LineTable& t) {
  return t.lambda0 + t.lineStep * static_cast<double>(t.nodes.size() - 1);
}

/// std::min(std::max(line, tableFirstLine), tableLastLine), lane by lane.
template <class T>
T clampToTable(const LineTable& t, const T& line) {
  const T lo = distortion::splat<T>(tableFirstLine(t));
  const T hi = distortion::splat<T>(tableLastLine(t));
  using distortion::select;
  const T above = select(line < lo, lo, line);
  return select(hi < above, hi, above);
}

/// The table's Newton starts from the fitted line, clamped to the table; false where that is
/// not finite.
inline bool tableRootStart(const LineTable& t, const double x[3], double& line) {
  const double l = lineFirstGuess(t, x);
  if (!std::isfinite(l)) return false;
  line = clampToTable(t, l);
  return true;
}

/// Where the exact search starts from the table's root `line` (a line of the table): the root
/// moved by its interval's LineTable::rootCorrection times tau (1 - tau), tau the line's
/// fraction of the interval; `line` itself without corrections. On images whose nodes are
/// several lines apart the exact search's first Newton step is then small enough to be its
/// last (the acceptance rule of the engine's line_scan_projector.h) far more often. On lane
/// type T (double for one point, a SIMD vector for many).
template <class T>
T exactSearchStartOf(const LineTable& t, const T& line) {
  if (t.rootCorrection.empty()) return line;
  const T f = (line - t.lambda0) * t.invLineStep;
  const T j = tableIntervalOf(f, static_cast<double>(t.rootCorrection.size()) - 1.0);
  const T tau = f - j;
  const TableReader<T> correction{t.rootCorrection.data(), j};
  return line + tau * (1.0 - tau) * correction.at(0);
}

inline double exactSearchStart(const LineTable& t, double line) {
  return exactSearchStartOf<double>(t, line);
}

/// Steps of the table's Newton before its line is taken as it is.
inline constexpr int kMaxTableSteps = 16;

/// One step of the table's Newton from `line`, on lane type T: the next line (clamped to the
/// table) and the table's slope at `line`; `found` once it stops (see kTableAcceptStep),
/// `failed` where the table model gives no usable root (no valid residual, a zero slope, or
/// pinned at an end of the table); running otherwise.
template <class T>
struct TableStepOf {
  T next;
  T slope;
  distortion::MaskOf<T> found;
  distortion::MaskOf<T> failed;
};

template <class T>
TableStepOf<T> tableRootStepOf(const LineTable& t, const T x[3], double stopStep,
                               const T& line) {
  using distortion::absOf;
  const TableResidualOf<T> r = tableResidualOf(t, x, line);
  const distortion::MaskOf<T> unusable = !r.valid || r.slope == 0.0;
  const T step = -r.value / r.slope;
  const T next = clampToTable(t, line + step);
  const distortion::MaskOf<T> found =
      !unusable && (absOf(next - line) <= 1.0e-7 || absOf(step) <= stopStep);
  return {next, r.slope, found, unusable || (!found && next == line)};
}

enum class TableStep { running, found, failed };

/// One step of the table's Newton from `line` (moved to the next line; `slope` set to the
/// table's slope there): tableRootStepOf for one point.
inline TableStep tableRootStep(const LineTable& t, const double x[3], double stopStep,
                               double& line, double& slope) {
  const TableStepOf<double> s = tableRootStepOf<double>(t, x, stopStep, line);
  if (s.failed) return TableStep::failed;
  slope = s.slope;
  line = s.next;
  return s.found ? TableStep::found : TableStep::running;
}

/// The first guess: the root of the table model, by Newton from the fitted line, clamped to
/// the table. Returns false when the table model gives no usable root.
inline bool tableRoot(const LineTable& t, const double x[3], double& line, double& slope,
                      double stopStep = 0.0) {
  double l = 0.0;
  if (!tableRootStart(t, x, l)) return false;
  for (int it = 0; it < kMaxTableSteps; ++it) {
    const TableStep step = tableRootStep(t, x, stopStep, l, slope);
    if (step == TableStep::failed) return false;
    if (step == TableStep::found) break;
  }
  line = l;
  return true;
}

}  // namespace swath::line_scan
