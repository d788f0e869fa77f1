#pragma once
// The pieces of the strict reader, one concept per file: ephemerides, distortion, parsing bytes.

#include <swath/isd_reader.h>

#include <cstddef>

#include "isd_reader_node.h"

namespace swath::isd_reader {

/// `positions` (and `velocities`) against `ephemeris_times`, in metres (m/s): `unit` when given,
/// else km as ALE writes them. At least `minPoints` times, strictly increasing.
StateTable readStateTable(const Node& node, std::size_t minPoints, bool requireVelocities);

/// `quaternions` (x, y, z, w, non-zero) against `ephemeris_times`, with the optional angular
/// velocities, frame chains and constant rotation (a proper rotation matrix). Angular velocities
/// that are null or malformed are left out with a warning in `warnings`: they only refine the
/// body-fixed velocities, and no model needs them to compute its geometry.
OrientationTable readOrientationTable(const Node& node, std::size_t minPoints,
                                      WarningList& warnings);

/// `optical_distortion`: exactly one model the catalogue knows, with a coefficient count the
/// catalogue allows.
void readDistortion(const Node& root, Isd& isd);

}  // namespace swath::isd_reader
