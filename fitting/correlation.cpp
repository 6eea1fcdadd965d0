#include "correlation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kg::fitting {

double pearson(const Eigen::VectorXd& a, const Eigen::VectorXd& b)
{
    const Eigen::Index n = a.size();
    if (n < 2 || b.size() != n)
        return std::numeric_limits<double>::quiet_NaN();
    const Eigen::ArrayXd da = a.array() - a.mean(), db = b.array() - b.mean();
    const double saa = da.square().sum(), sbb = db.square().sum();
    if (!(saa > 0) || !(sbb > 0))
        return std::numeric_limits<double>::quiet_NaN();
    return std::clamp((da * db).sum() / std::sqrt(saa * sbb), -1.0, 1.0);
}

CorrelationTable correlate(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, double collinearR)
{
    CorrelationTable t;
    const Eigen::Index p = X.cols();
    t.withTarget.resize(p);
    t.between.resize(p, p);
    for (Eigen::Index j = 0; j < p; ++j) {
        t.withTarget(j) = pearson(X.col(j), y);
        t.between(j, j) = std::isfinite(pearson(X.col(j), X.col(j))) ? 1.0 : std::numeric_limits<double>::quiet_NaN();
        for (Eigen::Index k = j + 1; k < p; ++k) {
            const double r = pearson(X.col(j), X.col(k));
            t.between(j, k) = t.between(k, j) = r;
            if (std::abs(r) >= collinearR)
                t.collinear.push_back({int(j), int(k), r});
        }
    }
    std::stable_sort(t.collinear.begin(), t.collinear.end(),
                     [](const CollinearPair& u, const CollinearPair& v) { return std::abs(u.r) > std::abs(v.r); });
    return t;
}

std::vector<bool> eligibleColumns(const CorrelationTable& table)
{
    std::vector<bool> ok(size_t(table.withTarget.size()));
    for (Eigen::Index j = 0; j < table.withTarget.size(); ++j)
        ok[size_t(j)] = std::isfinite(table.withTarget(j));
    for (const CollinearPair& c : table.collinear) {
        if (!ok[size_t(c.a)] || !ok[size_t(c.b)])
            continue;
        const bool dropA = std::abs(table.withTarget(c.a)) < std::abs(table.withTarget(c.b));
        ok[size_t(dropA ? c.a : c.b)] = false;
    }
    return ok;
}

} // namespace kg::fitting
