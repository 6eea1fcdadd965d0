#include "degree_selection.h"

#include <cmath>

namespace kg::fitting {

std::vector<int> contiguousFolds(int n, int k)
{
    std::vector<int> fold(size_t(std::max(n, 0)));
    if (k <= 0)
        return fold;
    for (int i = 0; i < n; ++i)
        fold[size_t(i)] = int((long long)(i) * k / n);
    return fold;
}

namespace {

// Rows of v whose fold is (or is not) `f`.
Eigen::VectorXd pick(const Eigen::VectorXd& v, const std::vector<int>& fold, int f, bool in)
{
    Eigen::VectorXd out(v.size());
    Eigen::Index m = 0;
    for (Eigen::Index i = 0; i < v.size(); ++i)
        if ((fold[size_t(i)] == f) == in)
            out(m++) = v(i);
    out.conservativeResize(m);
    return out;
}

DegreeScore score(const Eigen::VectorXd& x, const Eigen::VectorXd& y, int degree, const std::vector<int>& fold,
                  const DegreeOptions& o)
{
    DegreeScore s;
    s.degree = degree;
    const LinearFit full = fitPolynomial(x, y, degree, o.intercept);
    if (!full.ok)
        return s;
    s.r2 = full.r2;
    s.adjR2 = full.adjR2;
    s.residualSd = full.residualSd;
    double sse = 0.0;
    Eigen::VectorXd foldRmse(o.folds);
    for (int f = 0; f < o.folds; ++f) {
        const LinearFit train = fitPolynomial(pick(x, fold, f, false), pick(y, fold, f, false), degree, o.intercept);
        if (!train.ok)
            return s;
        const Eigen::VectorXd xt = pick(x, fold, f, true), yt = pick(y, fold, f, true);
        const Eigen::VectorXd c = fullPolynomial(train);
        double foldSse = 0.0;
        for (Eigen::Index i = 0; i < xt.size(); ++i) {
            const double e = yt(i) - evaluatePolynomial(c, xt(i));
            foldSse += e * e;
        }
        sse += foldSse;
        foldRmse(f) = std::sqrt(foldSse / double(std::max<Eigen::Index>(xt.size(), 1)));
    }
    s.cvRmse = std::sqrt(sse / double(x.size()));
    const double mean = foldRmse.mean();
    const double var = o.folds > 1 ? (foldRmse.array() - mean).square().sum() / double(o.folds - 1) : 0.0;
    s.cvSe = std::sqrt(var / double(o.folds));
    s.ok = std::isfinite(s.cvRmse);
    return s;
}

} // namespace

DegreeSelection selectDegree(const Eigen::VectorXd& x, const Eigen::VectorXd& y, const DegreeOptions& o)
{
    DegreeSelection sel;
    if (x.size() != y.size()) {
        sel.error = QStringLiteral("%1 x values for %2 y values").arg(x.size()).arg(y.size());
        return sel;
    }
    if (!x.allFinite() || !y.allFinite()) {
        sel.error = QStringLiteral("the data hold NaN or infinite values");
        return sel;
    }
    if (o.maxDegree < 1 || o.folds < 2) {
        sel.error = QStringLiteral("need a maximum degree >= 1 and >= 2 folds (got %1 and %2)").arg(o.maxDegree).arg(o.folds);
        return sel;
    }
    // Each training set (n - ceil(n/k) rows) must leave a residual at the top degree.
    const Eigen::Index n = x.size();
    const Eigen::Index trainRows = n - (n + o.folds - 1) / o.folds;
    if (trainRows < o.maxDegree + 2) {
        sel.error = QStringLiteral("%1 rows are too few for %2-fold cross-validation up to degree %3").arg(n).arg(o.folds).arg(o.maxDegree);
        return sel;
    }
    const std::vector<int> fold = contiguousFolds(int(n), o.folds);
    for (int d = 1; d <= o.maxDegree; ++d)
        sel.scores.push_back(score(x, y, d, fold, o));
    const DegreeScore* best = nullptr;
    for (const DegreeScore& s : sel.scores)
        if (s.ok && (!best || s.cvRmse < best->cvRmse))
            best = &s;
    if (!best) {
        sel.error = QStringLiteral("no degree could be fitted (x takes too few distinct values?)");
        return sel;
    }
    sel.best = best->degree;
    for (const DegreeScore& s : sel.scores)
        if (s.ok && s.cvRmse <= best->cvRmse + best->cvSe) {
            sel.chosen = s.degree;
            break;
        }
    sel.ok = true;
    return sel;
}

} // namespace kg::fitting
