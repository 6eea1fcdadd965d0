// A learned swivel model (body.learned_swivel): per limb, UA (degrees, relative to
// the body's calibration swivel, as every swivel estimator outputs) =
//     intercept + sum_k weight[k] * feature[k]
// over the limb's body-relative features (body/swivel_features.h). The kinds say
// how it was chosen (body/swivel_model_fit.h), not how it is evaluated:
//   zero      UA = 0: hold the calibration swivel
//   constant  UA = the training mean
//   cue       a geometric cue as it is (weights 1 or 0.5 on the cues, intercept 0)
//   residual  a cue plus a ridge correction on the other features
//   ridge     ridge on every feature, cues included
//   poly      the paper's form on a body-relative input: c0 + c1 x + c2 x^2 of one
//             feature (the squared term in `square`, the linear in `weights`)
//   average   the mean of several of the above (`members` names them): still one
//             intercept, weights and squares, since every kind is linear in them
//
// File (JSON, version 1):
//   {"format": "kinegraph-swivel-model", "version": 1, "note": "...",
//    "limbs": {"left_arm": {"kind": "ridge", "intercept": 3.1,
//                           "weights": {"cue_hanging": 0.8, "hand_x": -12.0, ...},
//                           "lambda": 0.01, "frames": 1500}, ...}}
// and, for a polynomial, "square": {"tool_y": -8.0} (weights of x^2); for an average,
// "members": ["residual pelvis abs, lambda 1", ...] (reports only).
// Weights are keyed by feature name (swivelFeatureName); a missing feature weighs 0;
// a missing limb is "zero". Errors name the JSON path ("$.limbs.left_arm.weights.hand_q:
// not a feature of the arms (cue_hanging, hand_x, ...)").
// Thread: immutable after load; evaluate() is allocation-free, any thread.
#pragma once

#include "swivel_features.h"

#include <QJsonObject>
#include <QString>
#include <QStringList>

namespace kg::body {

struct LimbSwivelModel {
    QString kind = QStringLiteral("zero");
    double intercept = 0.0;
    SwivelFeatures weight{};
    double lambda = 0.0;      // ridge penalty it was fitted with (reports only)
    int frames = 0;           // training frames (reports only)
    SwivelFeatures square{};  // weights of the features' squares (poly)
    QStringList members{};    // average: the candidates averaged (reports only)

    double evaluate(const SwivelFeatures& x) const noexcept
    {
        double v = intercept;
        for (int k = 0; k < kSwivelFeatureCount; ++k)
        {
            const double xk = x[size_t(k)];
            if (weight[size_t(k)] != 0.0)   // an unused feature cannot poison the sum (0 * NaN)
                v += weight[size_t(k)] * xk;
            if (square[size_t(k)] != 0.0)
                v += square[size_t(k)] * xk * xk;
        }
        return v;
    }
};

struct SwivelModel {
    QString note;
    std::array<LimbSwivelModel, kLimbCount> limb{};
    // Whether the file gave each limb (a limb it leaves out reads as "zero"): a graph
    // whose IK node reads a limb the model does not give is told so
    // (body.learned_swivel's graph check). Models made in memory give every limb.
    std::array<bool, kLimbCount> given{true, true, true, true};

    QJsonObject toJson() const;
    static bool fromJson(const QJsonObject& o, SwivelModel* out, QString* error);
    static bool load(const QString& path, SwivelModel* out, QString* error);   // error starts with the path
    bool save(const QString& path, QString* error) const;                     // atomic
};

} // namespace kg::body
