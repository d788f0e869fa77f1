#pragma once
/// The batch face of line_table.h: the table's root of many ground points, as SIMD lanes across
/// points, each lane stepping tableRootStepOf until the one-point tableRoot would stop (its
/// operations, so every target gives its bits); the exact search's starts of many points
/// (exactSearchStartOf, coldSampleOf) likewise.

#include <swath/line_table.h>
#include <swath/soa_views.h>

#include <cstddef>
#include <span>

namespace swath::line_scan {

/// tableRoot(t, ground point k, line, slope, stopStep) for every k: lines[k] its line where it
/// returns true (a line of the table, finite), NaN where it returns false (no usable root, or
/// a non-finite point). Sizes must agree (swath::Error otherwise).
void tableRootsBatch(const LineTable& t, XyzIn ground, double stopStep,
                     std::span<double> lines);

/// exactSearchStart(t, lines[k]) into starts[k] for k < n (NaN stays NaN).
void exactSearchStartsBatch(const LineTable& t, const double* lines, double* starts,
                            std::size_t n);

/// Where each point's sample search starts: samples[k] where finite, else coldSampleOf(t,
/// px[k], py[k]), into starts[k] for k < n.
void sampleStartsBatch(const LineTable& t, const double* px, const double* py,
                       const double* samples, double* starts, std::size_t n);

}  // namespace swath::line_scan
