#pragma once
/// Non-owning structure-of-arrays views that the batch kernels take and return: one contiguous
/// array per coordinate, passed by value. A view does not own or allocate; the caller's buffers
/// (a tile's scratch, a GDAL block) outlive the call. Lengths are checked once, at the entry of
/// the batch call (checkBatchSizes), never per point.

#include <swath/error.h>

#include <cstddef>
#include <span>
#include <string>
#include <utility>

namespace swath {

/// Image coordinates: lines and samples (pixels).
template <class T>
struct LineSampleViewT {
  std::span<T> line;
  std::span<T> sample;
  std::size_t size() const { return line.size(); }
  bool sizesAgree() const { return line.size() == sample.size(); }
  /// The two arrays, in order, as raw pointers for a loop.
  std::pair<T*, T*> arrays() const { return {line.data(), sample.data()}; }
  LineSampleViewT subview(std::size_t offset, std::size_t count) const {
    return {line.subspan(offset, count), sample.subspan(offset, count)};
  }
  operator LineSampleViewT<const T>() const { return {line, sample}; }
};

/// Two-dimensional coordinates: focal-plane x, y (mm) or map x, y.
template <class T>
struct XyViewT {
  std::span<T> x;
  std::span<T> y;
  std::size_t size() const { return x.size(); }
  bool sizesAgree() const { return x.size() == y.size(); }
  std::pair<T*, T*> arrays() const { return {x.data(), y.data()}; }
  XyViewT subview(std::size_t offset, std::size_t count) const {
    return {x.subspan(offset, count), y.subspan(offset, count)};
  }
  operator XyViewT<const T>() const { return {x, y}; }
};

/// Three-dimensional coordinates: body-fixed points (m), look vectors, directions.
template <class T>
struct XyzViewT {
  std::span<T> x;
  std::span<T> y;
  std::span<T> z;
  std::size_t size() const { return x.size(); }
  bool sizesAgree() const { return x.size() == y.size() && x.size() == z.size(); }
  XyzViewT subview(std::size_t offset, std::size_t count) const {
    return {x.subspan(offset, count), y.subspan(offset, count), z.subspan(offset, count)};
  }
  operator XyzViewT<const T>() const { return {x, y, z}; }
};

using LineSampleIn = LineSampleViewT<const double>;
using LineSampleOut = LineSampleViewT<double>;
using XyIn = XyViewT<const double>;
using XyOut = XyViewT<double>;
using XyzIn = XyzViewT<const double>;
using XyzOut = XyzViewT<double>;

/// Throws swath::Error (INVALID_USE) naming `function` unless every view's coordinate arrays
/// agree among themselves and with `n` (the length of the batch's status array). Called once
/// per batch.
template <class... Views>
void checkBatchSizes(const char* function, std::size_t n, const Views&... views) {
  const bool ok = (... && (views.sizesAgree() && views.size() == n));
  if (!ok) {
    std::string sizes;
    ((sizes += (sizes.empty() ? "" : ", ") + std::to_string(views.size())), ...);
    throw Error(Error::INVALID_USE,
                std::string(function) + ": every array of a batch must hold " +
                    std::to_string(n) + " points (sizes seen: " + sizes + ")",
                function);
  }
}

}  // namespace swath
