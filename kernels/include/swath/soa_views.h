#pragma once
/// Non-owning structure-of-arrays views over caller-owned coordinates, passed by value to batch
/// kernels (like GDAL's transformer arrays and PROJ's proj_trans_generic strides, minus the
/// strides). A view never allocates; whether its arrays agree in length is checked once, at the
/// entry of the batch call that receives it.

#include <cstddef>
#include <span>

namespace swath {

/// x[] and y[] to read.
struct XyConstView {
  std::span<const double> x;
  std::span<const double> y;

  std::size_t size() const { return x.size(); }
  bool consistent() const { return x.size() == y.size(); }
  XyConstView subview(std::size_t offset, std::size_t count) const {
    return {x.subspan(offset, count), y.subspan(offset, count)};
  }
};

/// x[] and y[] to write (may alias an XyConstView of the same arrays: kernels that take both
/// read a point before they write it).
struct XyView {
  std::span<double> x;
  std::span<double> y;

  std::size_t size() const { return x.size(); }
  bool consistent() const { return x.size() == y.size(); }
  XyView subview(std::size_t offset, std::size_t count) const {
    return {x.subspan(offset, count), y.subspan(offset, count)};
  }
  operator XyConstView() const { return {x, y}; }
};

}  // namespace swath
