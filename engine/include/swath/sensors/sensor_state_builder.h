#pragma once
/// Building a sensor model's state from an ISD the way the reference does at construction
/// (USGSCSM 2.1.0 constructStateFromIsd on ALE 1.1.3; notes/sensor_conventions.md §1): the one
/// place where the ISD's J2000 ephemerides and rotations become body-fixed sensor states, for
/// both models.
///
/// Frame camera: the single instrument-position node, rotated into the body-fixed frame at its
/// own time (angular-velocity term in the velocity); the sensor-to-body quaternion
/// body_rotation * instrument_pointing^-1 at that node, normalised; the sun likewise.
/// Line scanner: max(25, n) equally spaced nodes over the instrument-position span, each the
/// ISD ephemeris's cubic Hermite (ALE's SPLINE) rotated at its time; quaternions at equally
/// spaced times over the union of the body and pointing node times. Push frame: as the line
/// scanner. SAR: the line scanner's positions at the ISD's node count, no attitude.

#include <swath/sensors/sensor_state.h>

namespace swath {

/// The camera interior of an ISD (detector, focal length, distortion), shared by both models.
CameraInterior cameraInteriorFromIsd(const Isd& isd);

/// The state of a frame camera. Throws swath::Error (SENSOR_MODEL_NOT_CONSTRUCTIBLE) naming the
/// ISD's source when it is not a frame ISD, or when it has more than one instrument-position
/// node or more than one sensor orientation time, as the reference refuses it.
FrameState buildFrameState(const Isd& isd);

/// The state of a line scanner. Throws swath::Error (SENSOR_MODEL_NOT_CONSTRUCTIBLE) naming the
/// ISD's source when it is not a line-scan ISD or its ephemeris cannot be resampled.
LineScanState buildLineScanState(const Isd& isd);

/// The state of a push-frame camera: the line scanner's trajectory and attitude, as the
/// reference's push-frame model builds them (the same nodes), and the ISD's framelet timing.
/// Throws as buildLineScanState.
PushFrameState buildPushFrameState(const Isd& isd);

/// The state of a projected image: the line scanner's, with the ISD's geotransform and
/// projection. Throws as buildLineScanState, and when the ISD carries no projection.
ProjectedState buildProjectedState(const Isd& isd);

/// The state of a SAR: positions and velocities at as many equally spaced nodes as the ISD's
/// instrument_position has, over its span (the reference's resampling), each the ISD's cubic
/// Hermite rotated into the body-fixed frame at its time; the radar's parameters as given; all
/// times relative to the starting time. Throws as buildLineScanState.
SarState buildSarState(const Isd& isd);

}  // namespace swath
