#pragma once
/// The exposure time of image lines under one row of a line scanner's rate table (the
/// reference's getImageTime for an image of one rate): the row's start time plus its
/// integration time times the line's offset from the row's first line, at the line's centre.

#include <span>

namespace swath {

/// One row of a rate table: lines from startLine on are exposed integrationTimeS apart from
/// startTimeS (seconds; lines are image lines, 0 at the top edge of the first).
struct LineRate {
  double startLine = 0.0;
  double startTimeS = 0.0;
  double integrationTimeS = 0.0;
};

/// The time of one line, in the reference's order of operations.
inline double lineTimeOf(const LineRate& rate, double line) {
  return rate.startTimeS + rate.integrationTimeS * (line - rate.startLine + 0.5);
}

/// lineTimeOf of every line into `times` (the same bits on every SIMD target); whether every
/// line is finite. Error (INVALID_USE) unless the spans have the same length.
bool lineTimesBatch(const LineRate& rate, std::span<const double> lines, std::span<double> times);

}  // namespace swath
