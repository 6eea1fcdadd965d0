#include "swivel_model_fit.h"

#include "fitting/ridge.h"

#include <cmath>
#include <functional>
#include <limits>

namespace kg::body {

namespace {

struct Candidate {
    QString name;
    QString kind;
    SwivelFeatures fixedWeight{};           // cue weights held fixed
    std::array<bool, kSwivelFeatureCount> free{};   // features the ridge fits
    bool intercept = false;                 // fit a mean (constant, residual, ridge, poly)
    double lambda = 0.0;
    int square = -1;                        // poly: the feature whose square is fitted too
};

std::vector<Candidate> candidates(bool arm)
{
    std::vector<Candidate> out;
    out.push_back({"zero", "zero", {}, {}, false, 0.0});
    out.push_back({"constant", "constant", {}, {}, true, 0.0});
    struct Cue {
        const char* name;
        std::array<std::pair<int, double>, 2> weights;
    };
    const std::vector<Cue> cues = arm ? std::vector<Cue>{{"hanging", {{{0, 1.0}, {0, 0.0}}}},
                                                         {"hanging abs", {{{1, 1.0}, {1, 0.0}}}}}
                                      : std::vector<Cue>{{"foot", {{{0, 1.0}, {0, 0.0}}}},
                                                         {"mix", {{{0, 0.5}, {1, 0.5}}}},
                                                         {"pelvis", {{{1, 1.0}, {1, 0.0}}}},
                                                         {"foot abs", {{{2, 1.0}, {2, 0.0}}}},
                                                         {"mix abs", {{{2, 0.5}, {3, 0.5}}}},
                                                         {"pelvis abs", {{{3, 1.0}, {3, 0.0}}}}};
    const int firstFree = arm ? 2 : 4;   // the features after the cues
    for (const Cue& cue : cues) {
        Candidate c{QStringLiteral("cue %1").arg(QLatin1String(cue.name)), "cue", {}, {}, false, 0.0};
        for (const auto& [k, w] : cue.weights)
            c.fixedWeight[size_t(k)] += w;
        out.push_back(c);
        for (double lambda : {0.001, 0.01, 0.1, 1.0}) {
            Candidate r = c;
            r.name = QStringLiteral("residual %1, lambda %2").arg(QLatin1String(cue.name)).arg(lambda);
            r.kind = "residual";
            r.intercept = true;
            r.lambda = lambda;
            for (int k = firstFree; k < kSwivelFeatureCount; ++k)
                r.free[size_t(k)] = true;
            out.push_back(r);
        }
    }
    // The paper's form on body-relative inputs: a quadratic in one non-cue feature.
    for (int k = firstFree; k < kSwivelFeatureCount; ++k) {
        Candidate q{QStringLiteral("poly %1").arg(QLatin1String(swivelFeatureName(arm, k))), "poly", {}, {}, true, 1e-4};
        q.free[size_t(k)] = true;
        q.square = k;
        out.push_back(q);
    }
    for (double lambda : {0.001, 0.01, 0.1, 1.0}) {
        Candidate g{QStringLiteral("ridge, lambda %1").arg(lambda), "ridge", {}, {}, true, lambda};
        g.free.fill(true);
        out.push_back(g);
    }
    return out;
}

double wrapDeg(double d) { return std::remainder(d, 360.0); }

// The frames of `takes[t]` usable for limb l: (take, frame) pairs.
struct Rows {
    std::vector<const SwivelFeatures*> x;
    std::vector<double> ua, radius, weight;
};

Rows rowsOf(const std::vector<SwivelTrainingTake>& takes, int l, const std::function<bool(size_t)>& useTake)
{
    Rows r;
    for (size_t t = 0; t < takes.size(); ++t) {
        if (!useTake(t))
            continue;
        const auto& ua = takes[t].ua[size_t(l)];
        int n = 0;
        for (double u : ua)
            n += std::isfinite(u);
        for (size_t f = 0; f < ua.size(); ++f)
            if (std::isfinite(ua[f])) {
                const double radius = takes[t].radius[size_t(l)][f];
                r.x.push_back(&takes[t].x[size_t(l)][f]);
                r.ua.push_back(ua[f]);
                r.radius.push_back(radius);
                r.weight.push_back(radius * radius / n);
            }
    }
    return r;
}

LimbSwivelModel fitCandidate(const Candidate& c, const Rows& rows)
{
    LimbSwivelModel m;
    m.kind = c.kind;
    m.weight = c.fixedWeight;
    m.lambda = c.lambda;
    m.frames = int(rows.ua.size());
    if (!c.intercept || rows.ua.empty())
        return m;
    std::vector<int> freeCols;
    for (int k = 0; k < kSwivelFeatureCount; ++k)
        if (c.free[size_t(k)])
            freeCols.push_back(k);
    const Eigen::Index n = Eigen::Index(rows.ua.size());
    const Eigen::Index cols = Eigen::Index(freeCols.size()) + (c.square >= 0 ? 1 : 0);
    Eigen::MatrixXd X(n, cols);
    Eigen::VectorXd y(n), w(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        const SwivelFeatures& x = *rows.x[size_t(i)];
        double fixed = 0.0;
        for (int k = 0; k < kSwivelFeatureCount; ++k)
            fixed += c.fixedWeight[size_t(k)] * x[size_t(k)];
        y[i] = wrapDeg(rows.ua[size_t(i)] - fixed);
        w[i] = rows.weight[size_t(i)];
        for (size_t j = 0; j < freeCols.size(); ++j)
            X(i, Eigen::Index(j)) = x[size_t(freeCols[j])];
        if (c.square >= 0)
            X(i, cols - 1) = x[size_t(c.square)] * x[size_t(c.square)];
    }
    const fitting::RidgeFit fit = fitting::fitRidge(X, y, c.lambda, w);
    if (!fit.ok)
        return m;   // keeps the fixed part (a cue, or zero): never worse-defined than that
    m.intercept = fit.intercept;
    for (size_t j = 0; j < freeCols.size(); ++j)
        m.weight[size_t(freeCols[j])] += fit.slopes[Eigen::Index(j)];
    if (c.square >= 0)
        m.square[size_t(c.square)] = fit.slopes[cols - 1];
    return m;
}

double meanErrorCm(const LimbSwivelModel& m, const Rows& rows)
{
    constexpr double kHalfRad = 3.14159265358979323846 / 360.0;
    double sum = 0.0;
    for (size_t i = 0; i < rows.ua.size(); ++i)
        sum += 200.0 * rows.radius[i] * std::abs(std::sin(wrapDeg(m.evaluate(*rows.x[i]) - rows.ua[i]) * kHalfRad));
    return rows.ua.empty() ? std::numeric_limits<double>::quiet_NaN() : sum / double(rows.ua.size());
}

int usableFrames(const SwivelTrainingTake& t, int l)
{
    int n = 0;
    for (double u : t.ua[size_t(l)])
        n += std::isfinite(u);
    return n;
}

} // namespace

SwivelModel fitSwivelModel(const std::vector<SwivelTrainingTake>& takes, std::array<LimbSwivelFitReport, kLimbCount>* report)
{
    SwivelModel model;
    QStringList labels;
    for (const SwivelTrainingTake& t : takes)
        labels << t.label;
    model.note = QStringLiteral("fitted by leave-one-take-out selection on: %1").arg(labels.join(", "));
    for (int l = 0; l < kLimbCount; ++l) {
        const bool arm = isArm(Limb(l));
        LimbSwivelFitReport rep;
        std::vector<size_t> folds;
        for (size_t t = 0; t < takes.size(); ++t)
            if (usableFrames(takes[t], l) >= kMinFoldFrames) {
                folds.push_back(t);
                rep.folds << takes[t].label;
            }
        const std::vector<Candidate> cands = candidates(arm);
        const Rows all = rowsOf(takes, l, [&](size_t t) { return usableFrames(takes[t], l) > 0; });
        size_t best = 0;
        if (int(folds.size()) < kMinFolds)
            rep.note = QStringLiteral("%1 training takes with %2 usable frames (fewer than %3): zero unless a candidate "
                                      "is eligible, and none is without %3 folds")
                           .arg(folds.size()).arg(kMinFoldFrames).arg(kMinFolds);
        if (folds.size() >= 2) {
            std::vector<Rows> train, test;
            for (size_t f : folds) {
                train.push_back(rowsOf(takes, l, [&](size_t t) { return t != f && usableFrames(takes[t], l) > 0; }));
                test.push_back(rowsOf(takes, l, [&](size_t t) { return t == f; }));
            }
            double bestScore = std::numeric_limits<double>::infinity();
            for (size_t c = 0; c < cands.size(); ++c) {
                SwivelCandidateScore s;
                s.name = cands[c].name;
                double ratio = 0.0;
                for (size_t i = 0; i < folds.size(); ++i) {
                    const double e = meanErrorCm(fitCandidate(cands[c], train[i]), test[i]);
                    s.foldErrorCm.push_back(e);
                    if (c == 0)
                        rep.zeroErrorCm.push_back(e);
                    ratio += e / std::max(0.5, rep.zeroErrorCm[i]);
                }
                s.score = ratio / double(folds.size());
                // Eligible: never more than kMaxFoldRatio of zero's error on any inner
                // fold (zero itself always is), and with kMinFolds folds at least.
                s.eligible = c == 0;
                if (c > 0 && int(folds.size()) >= kMinFolds) {
                    s.eligible = true;
                    for (size_t i = 0; i < folds.size(); ++i)
                        s.eligible = s.eligible && s.foldErrorCm[i] <= kMaxFoldRatio * std::max(0.5, rep.zeroErrorCm[i]);
                }
                if (s.eligible && s.score < bestScore - 1e-12) {
                    bestScore = s.score;
                    best = c;
                }
                rep.candidates.push_back(s);
            }
        }
        model.limb[size_t(l)] = fitCandidate(cands[best], all);
        rep.chosen = cands[best].name;
        if (report)
            (*report)[size_t(l)] = rep;
    }
    return model;
}

} // namespace kg::body
