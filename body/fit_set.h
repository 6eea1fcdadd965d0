// Fitting a RegressionSet from training frames: one polynomial per (group, state,
// travel) case and limb, on the variable the case names, by least squares
// (fitting/least_squares.h). The full statistical workflow (correlations, stepwise, degree
// selection, reports) builds on this; here the variable and degree are given.
// Thread: any; allocates (not for the frame path).
#pragma once

#include "regression.h"

#include <algorithm>
#include <vector>

namespace kg::body {

// One training frame: the channels (in the set's origin), each group's state and
// travel, and each limb's measured UA (degrees; NaN = not usable this frame).
struct FitFrame {
    ChannelValues x;
    std::array<QString, 2> state;       // [upper, lower]
    std::array<Travel, 2> travel{Travel::Any, Travel::Any};
    std::array<double, kLimbCount> ua{};
};

struct CaseSpec {
    Group group = Group::Upper;
    QString state;
    Travel travel = Travel::Any;        // Any: frames of every travel
    Variable variable;
    int degree = 2;
    QString motion;
};

struct FitCaseResult {
    CaseSpec spec;
    std::array<int, 2> frames{0, 0};    // used, [left, right] limb of the group
    std::array<double, 2> r2{-1, -1};
    std::array<double, 2> residualSd{0, 0};
    std::array<QString, 2> error;       // why a limb was not fitted (too few frames...)
};

// The frames a case's formula for one limb of its group (side 0: left, 1: right) is
// fitted on: the case's state (and travel unless Any) and a finite UA for that limb.
std::vector<int> caseFrameIndices(const std::vector<FitFrame>& frames, const CaseSpec& spec, int side);

// The fewest usable frames a polynomial of `degree` is fitted from: with
// minFrames 0 (the default, kMinFramesPerCoefficient) 10 per coefficient,
// 10 x (degree + 1), the rule of thumb for a regression's events per variable; else
// minFrames, but never fewer than degree + 2 (one residual degree of freedom).
inline constexpr int kMinFramesPerCoefficient = 10;
inline int minimumFitFrames(int degree, int minFrames)
{
    return minFrames > 0 ? std::max(minFrames, degree + 2) : kMinFramesPerCoefficient * (degree + 1);
}
// What a reader is told of that minimum: "30 (10 x 3 coefficients)" or "25 (--min-frames)".
QString minimumFitFramesText(int degree, int minFrames);

// Fits every case for both limbs of its group (mirror = false: each side its own
// formula). A case/limb with fewer than minimumFitFrames(degree, minFrames) usable
// frames gets a constant instead: the mean UA of its frames, 0 (the calibration
// swivel) when it has none; FitCaseResult::error and the case's motion text say
// so, so a set covers every state its state machine produces. The set's origin must
// match how FitFrame::x was computed.
RegressionSet fitRegressionSet(const std::vector<FitFrame>& frames, const std::vector<CaseSpec>& cases,
                               const QString& sport, const QString& origin, std::vector<FitCaseResult>* results,
                               int minFrames = 0);

// The case lists of the built-in sports ("sword", "bat", "golf") after METHOD.md
// section 4: the paper's variables and degrees.
bool sportCases(const QString& sport, std::vector<CaseSpec>* out);

} // namespace kg::body
