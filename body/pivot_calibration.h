// Pivot calibration of a foot sensor: the ankle joint in the sensor's frame, from a
// short recording in which the shank is held still and the foot is circled (up,
// down, in, out), so the sensor turns about the ankle. What a still pose cannot give
// (body.foot_lock's sensor_offset: the lever from a sensor on the laces to the
// ankle) a turning one does. The standard pivot calibration of tracked tools: with
// sample i's rotation R_i and position t_i, find p_s (the pivot in the sensor's
// frame) and p_w (in the world) minimising sum_i |R_i p_s + t_i - p_w|^2: the
// stacked system [R_i  -I] (p_s, p_w) = -t_i, solved by QR.
//
// A turn about one axis leaves the pivot free along that axis (a hinge does not say
// where along it the point is), so the fit asks for turning about a second axis:
// the rotation vectors of R_i R_0^-1 (log map, degrees) have a covariance whose
// square-rooted eigenvalues are the turn's spread about its main axis and about the
// best second one; the second must reach minSecondAxisDeg. The real ankle is two
// joints (talocrural, subtalar) with axes some centimetres apart, so the residual
// (the fitted point's RMS wander, metres) is part of the report: above maxRmsM the
// fit is refused (the shank moved, or the sensor slipped).
//
// Units: metres, degrees. Thread: pure, any thread; allocates (not the frame path).
#pragma once

#include "graph/value_types.h"

#include <QString>

#include <span>

namespace kg::body {

struct PivotLimits {
    int minSamples = 30;
    double minMainAxisDeg = 15.0;       // spread (RMS) of the turn about its main axis
    double minSecondAxisDeg = 5.0;      // ... and about the best second axis
    double maxRmsM = 0.015;             // the fitted pivot's RMS wander
};

struct PivotFit {
    bool ok = false;
    QString error;                      // why not, one line
    Vec3 offset = Vec3::Zero();         // the pivot in the sensor's frame (sensor_offset)
    Vec3 pivot = Vec3::Zero();          // the pivot in the world
    double rmsM = 0.0, maxM = 0.0;      // |R_i offset + t_i - pivot| over the used samples
    double mainAxisDeg = 0.0, secondAxisDeg = 0.0;
    int used = 0, total = 0;            // usable samples (valid, finite, non-degenerate) / offered
};

PivotFit fitPivot(std::span<const TrackerSample> samples, const PivotLimits& limits = {});

} // namespace kg::body
