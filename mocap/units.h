// Length units of mocap files and the guess used when a file does not say.
//
// BVH stores no unit. A reader given none guesses from the figure's size: the
// largest extent of the posed skeleton (the biggest side of its bounding box, over
// up to 16 frames spread through the clip, or the rest pose without frames) is taken
// as a person of about 1.7 m, and the candidate unit that makes it nearest to that
// (ratio in log scale) wins. Candidates: metre, centimetre, millimetre, inch and
// the CMU unit (1/0.45 inch, used by the CMU ASF files and by cgspeed's BVH
// conversions of them). The choice and the extent go into MotionClip::notes.
// Neighbouring candidates differ by a factor of 2.2 or more, so a figure between
// about 1.15 m and 2.5 m tall in its true unit is guessed right. Pass the unit
// explicitly whenever it is known.
#pragma once

#include <QString>

namespace kg::mocap {

struct MotionClip;

inline constexpr double kMetresPerInch = 0.0254;
// CMU ASF ":units length 0.45": 0.45 file units per inch, so 1 unit = 1/0.45 inch.
inline constexpr double kCmuMetresPerUnit = kMetresPerInch / 0.45;

struct UnitGuess {
    double metresPerUnit = 1.0;
    QString unitName;        // "centimetres", "CMU units (1/0.45 inch)", ...
    double extentUnits = 0;  // the measured figure size, file units
    QString note() const;    // one line for MotionClip::notes
};

// Uses clip.joints, clip.values and the FK; ignores clip.metresPerUnit.
UnitGuess guessUnits(const MotionClip& clip);

} // namespace kg::mocap
