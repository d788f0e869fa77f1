#pragma once
// The plumbing the line scanner's and the push frame's batch faces share: their sizes checked
// once, and a batch sliced for the Executor into the same serial call on each part. Internal
// to the engine (sensors/).

#include <swath/batch_summary.h>
#include <swath/error.h>
#include <swath/execution/executor.h>
#include <swath/soa_views.h>

#include <span>
#include <string>

namespace swath::batch_slices {

/// An optional output (empty: not written) must be empty or hold one value per point.
inline void checkOptional(const char* function, std::size_t n, std::size_t size,
                          const char* what) {
  if (size != 0 && size != n) {
    throw Error(Error::INVALID_USE,
                std::string(function) + ": " + what + " must be empty or hold " +
                    std::to_string(n) + " values, got " + std::to_string(size),
                function);
  }
}

/// imageToGround's views: pixels and ground of n points, one height or n, precision optional.
inline void checkImageToGround(const char* function, std::size_t n, LineSampleIn pixels,
                               std::span<const double> heights, XyzOut ground,
                               std::span<double> precision) {
  checkBatchSizes(function, n, pixels, ground);
  if (heights.size() != 1 && heights.size() != n) {
    throw Error(Error::INVALID_USE,
                std::string(function) + ": heights must hold one value or " +
                    std::to_string(n) + ", got " + std::to_string(heights.size()),
                function);
  }
  checkOptional(function, n, precision.size(), "precision");
}

/// Points [begin, begin + count) of an optional span; an empty one stays empty.
template <class T>
std::span<T> sliceOf(std::span<T> s, std::size_t begin, std::size_t count) {
  return s.empty() ? s : s.subspan(begin, count);
}

/// `serial(pixels, heights, ground, precision, status)` on the Executor's slices of an
/// imageToGround batch, its summaries merged into the whole batch's.
template <class Serial>
BatchSummary sliceImageToGround(Executor& executor, LineSampleIn pixels,
                                std::span<const double> heights, XyzOut ground,
                                std::span<double> precision, std::span<PointStatus> status,
                                Serial&& serial) {
  return executor.summarise(status.size(), [&](std::size_t begin, std::size_t end) {
    const std::size_t c = end - begin;
    return serial(pixels.subview(begin, c),
                  heights.size() == 1 ? heights : heights.subspan(begin, c),
                  ground.subview(begin, c), sliceOf(precision, begin, c),
                  status.subspan(begin, c))
        .offsetBy(begin);
  });
}

/// `serial(ground, pixels, precision, status, begin, count)` on the Executor's slices of a
/// groundToImage batch (begin and count for any further optional output).
template <class Serial>
BatchSummary sliceGroundToImage(Executor& executor, XyzIn ground, LineSampleOut pixels,
                                std::span<double> precision, std::span<PointStatus> status,
                                Serial&& serial) {
  return executor.summarise(status.size(), [&](std::size_t begin, std::size_t end) {
    const std::size_t c = end - begin;
    return serial(ground.subview(begin, c), pixels.subview(begin, c),
                  sliceOf(precision, begin, c), status.subspan(begin, c), begin, c)
        .offsetBy(begin);
  });
}

}  // namespace swath::batch_slices
