// Acclaim AMC motion reader (CMU mocap), against its ASF skeleton (asf_reader.h).
//
// Layout: '#' comment lines and ':' header lines (:FULLY-SPECIFIED, :DEGREES,
// :RADIANS), then frames: a line holding only the frame number, followed by one
// line per bone, "name v1 v2 ...", the values in the bone's dof order (the root's in
// its `order`). Frame numbers must count up by one from the first (CMU starts at
// 1). Every bone with a dof must appear exactly once in every frame; a bone with no
// dof may not appear. Angles are degrees unless the file says :RADIANS (or it says
// neither and the ASF's :units angle is rad); they are stored in degrees.
// Translations (root TX TY TZ) are in the ASF's length units.
//
// Frame time: the AMC stores none. CMU captured at 120 frames per second, so the
// clip's frameTime is options.frameTime, 1/120 s by default; a note says so.
//
// Result: clipFromAsf(skeleton) with the frames filled in (the FK is C * M * C^-1
// per bone, see asf_reader.h). Bounds (io/input_bounds.h): values as written |v| <=
// 1e5 (file units for translations, degrees or radians for angles); inf and nan
// are not numbers; options.frameTime 1e-5 .. 10 s. Failure: nullopt and *error
// "FILE:LINE: what was expected, what was found" (tokens quoted at most 80
// characters long). Thread: no shared state; any thread.
#pragma once

#include "asf_reader.h"

namespace kg::mocap {

struct AmcReadOptions {
    double frameTime = 1.0 / 120.0;   // seconds; CMU's capture rate
};

std::optional<MotionClip> readAmcFile(const QString& path, const AsfSkeleton& skeleton, QString* error,
                                      const AmcReadOptions& options = {});
std::optional<MotionClip> readAmcText(const QByteArray& text, const QString& fileName, const AsfSkeleton& skeleton,
                                      QString* error, const AmcReadOptions& options = {});
// Reads both files; the error names whichever failed.
std::optional<MotionClip> readAsfAmcFiles(const QString& asfPath, const QString& amcPath, QString* error,
                                          const AmcReadOptions& options = {});

} // namespace kg::mocap
