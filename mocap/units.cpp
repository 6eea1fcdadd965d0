#include "units.h"

#include "motion_clip.h"

#include <cmath>

namespace kg::mocap {

namespace {
constexpr double kTypicalFigureMetres = 1.7;

struct Candidate {
    double metresPerUnit;
    const char* name;
};
constexpr Candidate kCandidates[] = {
    {1.0, "metres"},
    {0.01, "centimetres"},
    {0.001, "millimetres"},
    {kMetresPerInch, "inches"},
    {kCmuMetresPerUnit, "CMU units (1/0.45 inch)"},
};

double poseExtent(const std::vector<Transform>& pose)
{
    if (pose.empty())
        return 0.0;
    Vec3 lo = pose.front().position, hi = lo;
    for (const Transform& t : pose) {
        lo = lo.cwiseMin(t.position);
        hi = hi.cwiseMax(t.position);
    }
    return (hi - lo).maxCoeff();
}
} // namespace

QString UnitGuess::note() const
{
    return QStringLiteral("units guessed: %1 (%2 m per unit): the figure spans %3 file units, %4 m")
        .arg(unitName)
        .arg(metresPerUnit, 0, 'g', 6)
        .arg(extentUnits, 0, 'g', 4)
        .arg(extentUnits * metresPerUnit, 0, 'g', 3);
}

UnitGuess guessUnits(const MotionClip& clip)
{
    MotionClip unitClip;            // same skeleton, measured in file units
    unitClip.joints = clip.joints;
    unitClip.channelCount = clip.channelCount;
    unitClip.eulerConvention = clip.eulerConvention;
    unitClip.metresPerUnit = 1.0;

    double extent = 0.0;
    std::vector<Transform> pose;
    const int frames = clip.frameCount();
    if (frames == 0) {
        unitClip.worldTransforms(std::span<const double>(), pose);
        extent = poseExtent(pose);
    } else {
        const int samples = std::min(frames, 16);
        for (int s = 0; s < samples; ++s) {
            const int f = samples == 1 ? 0 : int((long long)s * (frames - 1) / (samples - 1));
            unitClip.worldTransforms(clip.frame(f), pose);
            extent = std::max(extent, poseExtent(pose));
        }
    }

    UnitGuess guess;
    guess.extentUnits = extent;
    if (!(extent > 0.0) || !std::isfinite(extent)) {
        guess.metresPerUnit = 1.0;
        guess.unitName = QStringLiteral("metres (the figure has no size; nothing to guess from)");
        return guess;
    }
    double bestScore = INFINITY;
    for (const Candidate& c : kCandidates) {
        const double score = std::abs(std::log(extent * c.metresPerUnit / kTypicalFigureMetres));
        if (score < bestScore) {
            bestScore = score;
            guess.metresPerUnit = c.metresPerUnit;
            guess.unitName = QString::fromLatin1(c.name);
        }
    }
    return guess;
}

} // namespace kg::mocap
