#include "swivel_model_fit.h"

#include "fitting/ridge.h"

#include <cmath>
#include <algorithm>
#include <functional>
#include <limits>
#include <map>
#include <tuple>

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
    int variant = 0;                        // which fixed part (0: none; cue j: j + 1), for the moments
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
        c.variant = int(&cue - cues.data()) + 1;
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

using TakeList = std::vector<const SwivelTrainingTake*>;
using Limbs = std::vector<int>;

// The usable frames of the takes that useTake accepts, of each limb in `limbs`
// (one, or a mirrored pair): what a candidate's error is measured on.
struct Rows {
    std::vector<const SwivelFeatures*> x;
    std::vector<double> ua, radius;
};

Rows rowsOf(const TakeList& takes, const Limbs& limbs, const std::function<bool(size_t)>& useTake)
{
    Rows r;
    for (size_t t = 0; t < takes.size(); ++t) {
        if (!useTake(t))
            continue;
        for (int l : limbs) {
            const auto& ua = takes[t]->ua[size_t(l)];
            for (size_t f = 0; f < ua.size(); ++f)
                if (std::isfinite(ua[f])) {
                    r.x.push_back(&takes[t]->x[size_t(l)][f]);
                    r.ua.push_back(ua[f]);
                    r.radius.push_back(takes[t]->radius[size_t(l)][f]);
                }
        }
    }
    return r;
}

// What a candidate is fitted from: the weighted moments (fitting::fitRidgeMoments)
// of v = (1, features, their squares, y) over a take's usable frames of one limb,
// y = UA minus the candidate's fixed part (wrapped), weight r^2 / the usable frames.
// Moments add over takes and sides, so a fold's training set is a sum, and each
// (take, limb, fixed part) is computed once per fitSwivelModel call.
constexpr int kMomentSize = 2 * kSwivelFeatureCount + 2;
using Moments = Eigen::Matrix<double, kMomentSize, kMomentSize>;

struct MomentSum {
    Moments m = Moments::Zero();
    int frames = 0;
};

class MomentCache {
public:
    const MomentSum& get(const SwivelTrainingTake* t, int limb, int variant, const SwivelFeatures& fixed)
    {
        const auto key = std::make_tuple(t, limb, variant);
        auto it = cache_.find(key);
        if (it != cache_.end())
            return it->second;
        MomentSum s;
        const auto& ua = t->ua[size_t(limb)];
        for (double u : ua)
            s.frames += std::isfinite(u);
        Eigen::Matrix<double, kMomentSize, 1> v;
        for (size_t f = 0; f < ua.size(); ++f) {
            if (!std::isfinite(ua[f]))
                continue;
            const SwivelFeatures& x = t->x[size_t(limb)][f];
            double fixedPart = 0.0;
            for (int k = 0; k < kSwivelFeatureCount; ++k)
                fixedPart += fixed[size_t(k)] * x[size_t(k)];
            v[0] = 1.0;
            for (int k = 0; k < kSwivelFeatureCount; ++k) {
                v[1 + k] = x[size_t(k)];
                v[1 + kSwivelFeatureCount + k] = x[size_t(k)] * x[size_t(k)];
            }
            v[kMomentSize - 1] = wrapDeg(ua[f] - fixedPart);
            const double r = t->radius[size_t(limb)][f];
            s.m.selfadjointView<Eigen::Upper>().rankUpdate(v, r * r / s.frames);
        }
        s.m.triangularView<Eigen::StrictlyLower>() = s.m.transpose().eval();
        return cache_.emplace(key, s).first->second;
    }

private:
    std::map<std::tuple<const SwivelTrainingTake*, int, int>, MomentSum> cache_;
};

// The moments of candidate c's fixed part over the takes useTake accepts, limbs `limbs`.
MomentSum momentsOf(MomentCache& cache, const Candidate& c, const TakeList& takes, const Limbs& limbs,
                    const std::function<bool(size_t)>& useTake)
{
    MomentSum sum;
    for (size_t t = 0; t < takes.size(); ++t)
        if (useTake(t))
            for (int l : limbs) {
                const MomentSum& one = cache.get(takes[t], l, c.variant, c.fixedWeight);
                sum.m += one.m;
                sum.frames += one.frames;
            }
    return sum;
}

LimbSwivelModel fitCandidate(const Candidate& c, const MomentSum& rows)
{
    LimbSwivelModel m;
    m.kind = c.kind;
    m.weight = c.fixedWeight;
    m.lambda = c.lambda;
    m.frames = rows.frames;
    if (!c.intercept || rows.frames == 0)
        return m;
    std::vector<int> freeCols;
    for (int k = 0; k < kSwivelFeatureCount; ++k)
        if (c.free[size_t(k)])
            freeCols.push_back(k);
    // The moment rows of (1, the free features, the square, y).
    std::vector<int> index{0};
    for (int k : freeCols)
        index.push_back(1 + k);
    if (c.square >= 0)
        index.push_back(1 + kSwivelFeatureCount + c.square);
    index.push_back(kMomentSize - 1);
    const Eigen::Index n = Eigen::Index(index.size());
    Eigen::MatrixXd sub(n, n);
    for (Eigen::Index a = 0; a < n; ++a)
        for (Eigen::Index b = 0; b < n; ++b)
            sub(a, b) = rows.m(index[size_t(a)], index[size_t(b)]);
    const fitting::RidgeFit fit = fitting::fitRidgeMoments(sub, c.lambda);
    if (!fit.ok)
        return m;   // keeps the fixed part (a cue, or zero): never worse-defined than that
    m.intercept = fit.intercept;
    for (size_t j = 0; j < freeCols.size(); ++j)
        m.weight[size_t(freeCols[j])] += fit.slopes[Eigen::Index(j)];
    if (c.square >= 0)
        m.square[size_t(c.square)] = fit.slopes[Eigen::Index(freeCols.size())];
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

int usableFrames(const SwivelTrainingTake& t, const Limbs& limbs)
{
    int n = 0;
    for (int l : limbs)
        for (double u : t.ua[size_t(l)])
            n += std::isfinite(u);
    return n;
}

// The mean of several models (every kind is linear in its intercept, weights and squares).
LimbSwivelModel averageOf(const std::vector<LimbSwivelModel>& models)
{
    LimbSwivelModel avg;
    avg.kind = QStringLiteral("average");
    const double w = 1.0 / double(models.size());
    for (const LimbSwivelModel& m : models) {
        avg.intercept += w * m.intercept;
        for (int k = 0; k < kSwivelFeatureCount; ++k) {
            avg.weight[size_t(k)] += w * m.weight[size_t(k)];
            avg.square[size_t(k)] += w * m.square[size_t(k)];
        }
        avg.frames = std::max(avg.frames, m.frames);
    }
    return avg;
}

// One limb (or mirrored pair): choose and fit on `takes`.
LimbSwivelModel fitLimb(MomentCache& cache, const TakeList& takes, const Limbs& limbs, bool average, LimbSwivelFitReport* rep)
{
    std::vector<size_t> folds;
    for (size_t t = 0; t < takes.size(); ++t)
        if (usableFrames(*takes[t], limbs) >= kMinFoldFrames) {
            folds.push_back(t);
            rep->folds << takes[t]->label;
        }
    const std::vector<Candidate> cands = candidates(isArm(Limb(limbs.front())));
    auto all = [&](const Candidate& c) { return momentsOf(cache, c, takes, limbs, [](size_t) { return true; }); };
    if (int(folds.size()) < kMinFolds)
        rep->note = QStringLiteral("%1 training takes with %2 usable frames (fewer than %3): zero unless a candidate "
                                   "is eligible, and none is without %3 folds")
                        .arg(folds.size()).arg(kMinFoldFrames).arg(kMinFolds);
    size_t best = 0;
    std::vector<size_t> eligible;
    std::vector<std::vector<LimbSwivelModel>> foldModels(cands.size());   // [candidate][fold]
    std::vector<Rows> test;
    if (folds.size() >= 2) {
        for (size_t f : folds)
            test.push_back(rowsOf(takes, limbs, [&](size_t t) { return t == f; }));
        double bestScore = std::numeric_limits<double>::infinity();
        for (size_t c = 0; c < cands.size(); ++c) {
            SwivelCandidateScore s;
            s.name = cands[c].name;
            double ratio = 0.0;
            for (size_t i = 0; i < folds.size(); ++i) {
                const size_t f = folds[i];
                foldModels[c].push_back(fitCandidate(cands[c], momentsOf(cache, cands[c], takes, limbs,
                                                                         [&](size_t t) { return t != f; })));
                const double e = meanErrorCm(foldModels[c].back(), test[i]);
                s.foldErrorCm.push_back(e);
                if (c == 0)
                    rep->zeroErrorCm.push_back(e);
                ratio += e / std::max(0.5, rep->zeroErrorCm[i]);
            }
            s.score = ratio / double(folds.size());
            // Eligible: never more than kMaxFoldRatio of zero's error on any inner
            // fold (zero itself always is), and with kMinFolds folds at least.
            s.eligible = c == 0;
            if (c > 0 && int(folds.size()) >= kMinFolds) {
                s.eligible = true;
                for (size_t i = 0; i < folds.size(); ++i)
                    s.eligible = s.eligible && s.foldErrorCm[i] <= kMaxFoldRatio * std::max(0.5, rep->zeroErrorCm[i]);
            }
            if (s.eligible && c > 0)
                eligible.push_back(c);
            if (s.eligible && s.score < bestScore - 1e-12) {
                bestScore = s.score;
                best = c;
            }
            rep->candidates.push_back(s);
        }
    }
    // The members: the eligible candidates the folds cannot tell from the best, whose
    // mean excess ratio over it is within one standard error of that excess.
    std::vector<size_t> close;
    for (size_t c : eligible) {
        const std::vector<double>& ec = rep->candidates[c].foldErrorCm;
        const std::vector<double>& eb = rep->candidates[best].foldErrorCm;
        const size_t n = ec.size();
        std::vector<double> d(n);
        double mean = 0.0;
        for (size_t i = 0; i < n; ++i) {
            const double z = std::max(0.5, rep->zeroErrorCm[i]);
            d[i] = (ec[i] - eb[i]) / z;
            mean += d[i] / double(n);
        }
        double var = 0.0;
        for (double v : d)
            var += (v - mean) * (v - mean) / double(n - 1);
        if (mean <= std::sqrt(var / double(n)) + 1e-12)
            close.push_back(c);
    }
    if (!average || close.size() < 2) {
        rep->chosen = cands[best].name;
        return fitCandidate(cands[best], all(cands[best]));
    }
    eligible = close;
    std::vector<LimbSwivelModel> members;
    for (size_t c : eligible) {
        members.push_back(fitCandidate(cands[c], all(cands[c])));
        rep->members << cands[c].name;
    }
    for (size_t i = 0; i < test.size(); ++i) {
        std::vector<LimbSwivelModel> atFold;
        for (size_t c : eligible)
            atFold.push_back(foldModels[c][i]);
        rep->averageFoldErrorCm.push_back(meanErrorCm(averageOf(atFold), test[i]));
    }
    LimbSwivelModel m = averageOf(members);
    m.members = rep->members;
    rep->chosen = QStringLiteral("average of %1 (best alone: %2)").arg(eligible.size()).arg(cands[best].name);
    return m;
}

} // namespace

namespace {

const char* const kRuleNames[] = {"auto", "separate-best", "mirrored-best", "mirrored-mean"};
constexpr SwivelFitRule kFixedRules[] = {SwivelFitRule::SeparateBest, SwivelFitRule::MirroredBest, SwivelFitRule::MirroredMean};

// The limb pair starting at `left` (0 arms, 2 legs), fitted by a fixed rule; both
// sides' models (and reports) in `models` / `reports` at their limb indices.
void fitPair(MomentCache& cache, const TakeList& takes, int left, SwivelFitRule rule,
             std::array<LimbSwivelModel, kLimbCount>* models, std::array<LimbSwivelFitReport, kLimbCount>* reports)
{
    const bool mean = rule == SwivelFitRule::MirroredMean;
    if (rule == SwivelFitRule::SeparateBest) {
        for (int side : {left, left + 1}) {
            LimbSwivelFitReport rep;
            (*models)[size_t(side)] = fitLimb(cache, takes, Limbs{side}, false, &rep);
            rep.rule = QLatin1String(swivelFitRuleName(rule));
            if (reports)
                (*reports)[size_t(side)] = rep;
        }
        return;
    }
    LimbSwivelFitReport rep;
    const LimbSwivelModel m = fitLimb(cache, takes, Limbs{left, left + 1}, mean, &rep);
    rep.note += QStringLiteral("%1both sides fitted together (mirrored features): one model").arg(rep.note.isEmpty() ? "" : "; ");
    rep.rule = QLatin1String(swivelFitRuleName(rule));
    for (int side : {left, left + 1}) {
        (*models)[size_t(side)] = m;
        if (reports)
            (*reports)[size_t(side)] = rep;
    }
}

// Auto: each fixed rule's leave-one-take-out score for the pair (header).
std::vector<double> ruleScores(MomentCache& cache, const TakeList& takes, int left)
{
    const Limbs pair{left, left + 1};
    std::vector<size_t> held;
    for (size_t t = 0; t < takes.size(); ++t)
        if (usableFrames(*takes[t], pair) >= kMinFoldFrames)
            held.push_back(t);
    std::vector<double> scores;
    if (int(held.size()) < kMinFolds)
        return scores;
    const LimbSwivelModel zero;
    for (SwivelFitRule rule : kFixedRules) {
        double sum = 0.0;
        int n = 0;
        for (size_t h : held) {
            TakeList others;
            for (size_t t = 0; t < takes.size(); ++t)
                if (t != h)
                    others.push_back(takes[t]);
            std::array<LimbSwivelModel, kLimbCount> models{};
            fitPair(cache, others, left, rule, &models, nullptr);
            for (int side : pair) {
                const Rows rows = rowsOf(takes, Limbs{side}, [&](size_t t) { return t == h; });
                if (rows.ua.empty())
                    continue;
                sum += meanErrorCm(models[size_t(side)], rows) / std::max(0.5, meanErrorCm(zero, rows));
                ++n;
            }
        }
        scores.push_back(n ? sum / n : std::numeric_limits<double>::infinity());
    }
    return scores;
}

} // namespace

const char* swivelFitRuleName(SwivelFitRule r) { return kRuleNames[int(r)]; }

bool parseSwivelFitRule(const QString& name, SwivelFitRule* out)
{
    for (int i = 0; i < 4; ++i)
        if (name == QLatin1String(kRuleNames[i])) {
            *out = SwivelFitRule(i);
            return true;
        }
    return false;
}

SwivelModel fitSwivelModel(const std::vector<SwivelTrainingTake>& takes, std::array<LimbSwivelFitReport, kLimbCount>* report,
                           const SwivelFitOptions& options)
{
    SwivelModel model;
    QStringList labels;
    for (const SwivelTrainingTake& t : takes)
        labels << t.label;
    model.note = QStringLiteral("fitted by leave-one-take-out selection on: %1; rule %2")
                     .arg(labels.join(", "), QLatin1String(swivelFitRuleName(options.rule)));
    // Limbs are ordered left, right per pair (left_arm, right_arm, left_leg, right_leg).
    static_assert(int(Limb::LeftArm) + 1 == int(Limb::RightArm) && int(Limb::LeftLeg) + 1 == int(Limb::RightLeg));
    TakeList list;
    for (const SwivelTrainingTake& t : takes)
        list.push_back(&t);
    MomentCache cache;
    for (int left : {0, 2}) {
        SwivelFitRule rule = options.rule;
        std::vector<double> scores;
        if (rule == SwivelFitRule::Auto) {
            scores = ruleScores(cache, list, left);
            rule = SwivelFitRule::MirroredMean;
            double best = std::numeric_limits<double>::infinity();
            for (size_t i = 0; i < scores.size(); ++i)
                if (scores[i] <= best + 1e-12) {   // ties: the later (more pooled)
                    best = scores[i];
                    rule = kFixedRules[i];
                }
        }
        fitPair(cache, list, left, rule, &model.limb, report);
        if (report)
            for (int side : {left, left + 1}) {
                (*report)[size_t(side)].ruleScores = scores;
                if (options.rule == SwivelFitRule::Auto)
                    (*report)[size_t(side)].rule = QStringLiteral("auto: %1").arg(QLatin1String(swivelFitRuleName(rule)));
            }
    }
    return model;
}

} // namespace kg::body
