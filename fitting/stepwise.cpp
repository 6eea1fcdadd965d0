#include "stepwise.h"

#include <algorithm>
#include <limits>
#include <set>

namespace kg::fitting {

namespace {

LinearFit fitColumns(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const std::vector<int>& cols, bool intercept)
{
    Eigen::MatrixXd A(X.rows(), Eigen::Index(cols.size()));
    for (size_t k = 0; k < cols.size(); ++k)
        A.col(Eigen::Index(k)) = X.col(cols[k]);
    return fitLinear(A, y, intercept);
}

double rssOfEmpty(const Eigen::VectorXd& y, bool intercept)
{
    return intercept ? (y.array() - y.mean()).matrix().squaredNorm() : y.squaredNorm();
}

// Why stepwise cannot run on these data with these options, or empty.
QString inputProblem(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const StepwiseOptions& o)
{
    if (X.rows() != y.size())
        return QStringLiteral("%1 responses for %2 rows of candidates").arg(y.size()).arg(X.rows());
    if (!X.allFinite() || !y.allFinite())
        return QStringLiteral("the data hold NaN or infinite values");
    if (y.size() < 3)
        return QStringLiteral("%1 rows are too few for stepwise regression").arg(y.size());
    if (o.fRemove > o.fEnter)
        return QStringLiteral("F-to-remove %1 exceeds F-to-enter %2 (the selection could cycle)").arg(o.fRemove).arg(o.fEnter);
    return {};
}

// A variable to remove or enter, its partial F and the fit after the step.
struct Candidate {
    int variable = -1;   // -1: none
    double f = 0;
    LinearFit fit;
};

// The model's weakest variable: the smallest partial F on removal (model of 2 or more).
Candidate weakestInModel(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const std::vector<int>& model, double rss,
                         int base, bool intercept)
{
    Candidate worst;
    const double s2 = rss / double(int(y.size()) - base - int(model.size()));
    for (size_t k = 0; k < model.size(); ++k) {
        std::vector<int> without = model;
        without.erase(without.begin() + std::ptrdiff_t(k));
        const LinearFit f = fitColumns(X, y, without, intercept);
        if (!f.ok)
            continue;
        const double F = (f.rss - rss) / s2;
        if (worst.variable < 0 || F < worst.f)
            worst = {model[k], F, f};
    }
    return worst;
}

// The strongest eligible candidate outside the model: the largest partial F on entry.
Candidate strongestOutside(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const std::vector<int>& model,
                           const std::vector<bool>& eligible, double rss, int base, bool intercept)
{
    Candidate best;
    const int n = int(y.size());
    for (int j = 0; j < int(X.cols()); ++j) {
        if (!eligible[size_t(j)] || std::find(model.begin(), model.end(), j) != model.end())
            continue;
        std::vector<int> with = model;
        with.push_back(j);
        if (n - base - int(with.size()) < 1)
            continue;
        const LinearFit f = fitColumns(X, y, with, intercept);
        if (!f.ok || !(f.rss > 0 || rss > 0))
            continue;
        const double F = f.rss > 0 ? (rss - f.rss) / (f.rss / double(n - base - int(with.size())))
                                   : std::numeric_limits<double>::infinity();
        if (best.variable < 0 || F > best.f)
            best = {j, F, f};
    }
    return best;
}

} // namespace

StepwiseResult stepwise(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const StepwiseOptions& o)
{
    StepwiseResult res;
    if (const QString problem = inputProblem(X, y, o); !problem.isEmpty()) {
        res.error = problem;
        return res;
    }
    res.correlations = correlate(X, y, o.collinearR);
    res.eligible = eligibleColumns(res.correlations);
    const int maxSteps = o.maxSteps > 0 ? o.maxSteps : 2 * int(X.cols()) + 2;
    const int base = o.intercept ? 1 : 0;

    std::vector<int> model;
    double rss = rssOfEmpty(y, o.intercept);
    std::set<std::vector<int>> seen{model};
    LinearFit current;
    auto accept = [&](std::vector<int> next, const LinearFit& fit, bool entered, int variable, double f) {
        std::sort(next.begin(), next.end());
        if (!seen.insert(next).second) {
            res.stoppedByGuard = true;
            return false;
        }
        model = next;
        rss = fit.rss;
        current = fit;
        res.steps.push_back({entered, variable, f, fit.r2, fit.adjR2});
        return true;
    };

    bool changed = true;
    while (changed && int(res.steps.size()) < maxSteps) {
        changed = false;
        // Removal first: the weakest variable of the current model.
        if (model.size() > 1) {
            const Candidate worst = weakestInModel(X, y, model, rss, base, o.intercept);
            if (worst.variable >= 0 && worst.f < o.fRemove) {
                std::vector<int> next = model;
                next.erase(std::find(next.begin(), next.end(), worst.variable));
                if (!accept(next, worst.fit, false, worst.variable, worst.f))
                    break;
                changed = true;
                continue;
            }
        }
        // Entry: the strongest eligible candidate.
        const Candidate best = strongestOutside(X, y, model, res.eligible, rss, base, o.intercept);
        if (best.variable >= 0 && best.f >= o.fEnter) {
            std::vector<int> next = model;
            next.push_back(best.variable);
            if (!accept(next, best.fit, true, best.variable, best.f))
                break;
            changed = true;
        }
    }
    if (changed && int(res.steps.size()) >= maxSteps)
        res.stoppedByGuard = true;

    res.chosen = model;
    // Nothing entered: the intercept-only model (no model at all without an intercept).
    res.fit = fitColumns(X, y, model, o.intercept);
    if (!res.fit.ok && !(model.empty() && !o.intercept)) {
        res.error = res.fit.error;
        return res;
    }
    res.ok = true;
    return res;
}

} // namespace kg::fitting
