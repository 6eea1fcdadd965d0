// Fitting a learned swivel model (body/swivel_model.h) on training takes, every
// choice made by leave-one-take-out inside the training takes only.
//
// Per limb, candidates (w: weight on a feature, lambda: the ridge penalty of
// fitting/ridge.h, per row and unit-free):
//   zero; constant (the training mean);
//   cues as they are: arms hanging, hanging abs; legs foot, mix (foot 0.5 + pelvis
//     0.5), pelvis, and the same three absolute (body/swivel_features.h);
//   residual CUE: that cue with weight 1 plus ridge on the non-cue features;
//   ridge: every feature, cues included;
//   poly FEATURE: the paper's single-variable form, c0 + c1 x + c2 x^2, on each
//     non-cue (body-relative) feature;
//   each residual and ridge at lambda 0.001, 0.01, 0.1 and 1 (poly: 1e-4, which
//   only steadies a near-constant x).
// Sides (mirrored, SwivelFitRule::Mirrored*): the features are mirrored
// (x outward, yaw and roll toward the limb's own side), so the left and the right
// limb of a pair are fitted together, on both sides' rows, as one model for both:
// twice the frames for every candidate, and one side's choice is not made on half
// the evidence. SeparateBest fits each limb on its own rows.
// Rows are weighted r^2 (least squares in displacement, not in degrees) / the
// take's usable frames of that side: each training take (and side) weighs the same,
// so a long take does not outvote a short one. Inner folds: each training take with
// at least kMinFoldFrames usable frames is predicted by the candidate fitted on the
// others; its error is the mean displacement of the mid joint that the UA error
// causes, 2 r |sin(error / 2)| (r: the swivel radius), in centimetres: what eval
// measures, so errors on a straight limb, which move nothing, do not count; and
// the candidate's score the mean over folds of (its error / the zero candidate's
// error on that fold, at least 0.5 cm). A candidate other than zero is eligible
// only with at least kMinFolds inner folds and an error within kMaxFoldRatio of
// zero's on every one of them (never much worse than holding the calibration swivel
// on any training take).
// Choice, *Best: the lowest score among the eligible (zero when none is). *Mean:
// the mean of the eligible candidates the folds cannot tell from that best, those
// whose mean excess ratio over it (per fold, (error - best's) / zero's) is within
// one standard error of that excess, each refitted on all training takes (kind
// "average"; the best alone when it has no such company). With a handful of takes
// the inner folds cannot rank close candidates reliably, and one picked on its
// score alone carries its own fit's error to the take never seen; the mean of the
// close ones hedges that, while a candidate the folds do rank first by a clear
// margin stands alone. Its inner-fold errors (the mean of the members' fold models)
// are reported.
//
// Fits come from weighted moments (fitting::fitRidgeMoments) summed over a fold's
// takes and sides; each (take, limb, cue) is accumulated once per fitSwivelModel
// call, so the nested choice of the rule costs about as much as one fit per fold.
//
// Thread: pure, any thread; allocates (not for the frame path).
#pragma once

#include "swivel_model.h"

#include <QString>
#include <QStringList>

#include <vector>

namespace kg::body {

inline constexpr int kMinFoldFrames = 20;
inline constexpr int kMinFolds = 3;
inline constexpr double kMaxFoldRatio = 1.1;

// One training take: per limb, per frame, the features, the measured UA (degrees,
// relative to the calibration swivel; NaN: not usable, e.g. arms off the tool) and
// the swivel radius: the mid joint's distance from the root -> effector axis
// (metres; body::limbRadius of swivel.h), which turns a UA error into the mid joint's displacement.
struct SwivelTrainingTake {
    QString label;
    std::array<std::vector<SwivelFeatures>, kLimbCount> x;
    std::array<std::vector<double>, kLimbCount> ua;
    std::array<std::vector<double>, kLimbCount> radius;
};


struct SwivelCandidateScore {
    QString name;              // "residual mix, lambda 0.01"
    double score = 0.0;        // mean error ratio to zero over the inner folds
    std::vector<double> foldErrorCm;
    bool eligible = false;
};

struct LimbSwivelFitReport {
    QString chosen;
    QStringList folds;                       // the inner folds' takes
    std::vector<double> zeroErrorCm;         // the zero candidate's error per fold
    std::vector<SwivelCandidateScore> candidates;
    std::vector<double> averageFoldErrorCm;  // average: the mean model's error per fold
    QStringList members;                     // average: the candidates averaged
    QString rule;                            // the rule it was fitted by (swivelFitRuleName)
    std::vector<double> ruleScores;          // Auto: each fixed rule's score, in enum order from SeparateBest
    QString note;                            // no folds, too few takes, sides fitted together...
};

// The rule a limb pair is fitted by: sides separate or mirrored (together), the best
// candidate alone or the mean of the close ones; Auto (the default) chooses among
// the three below per limb pair by leave-one-take-out over the training takes: each
// rule fitted (with its own inner folds) on all but one take and scored on that one,
// as the mean over takes and sides of its error / zero's (at least 0.5 cm); the
// lowest wins (ties: the later in the list, the more pooled), and with fewer than
// kMinFolds takes it is MirroredMean.
enum class SwivelFitRule { Auto, SeparateBest, MirroredBest, MirroredMean };
const char* swivelFitRuleName(SwivelFitRule r);   // "auto", "separate-best", ...
bool parseSwivelFitRule(const QString& name, SwivelFitRule* out);

struct SwivelFitOptions {
    SwivelFitRule rule = SwivelFitRule::Auto;
};

SwivelModel fitSwivelModel(const std::vector<SwivelTrainingTake>& takes,
                           std::array<LimbSwivelFitReport, kLimbCount>* report, const SwivelFitOptions& options = {});

} // namespace kg::body
