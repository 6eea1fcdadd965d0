// Pearson correlation of a target with candidate columns, and the collinear pairs
// among the candidates (METHOD.md section 5: Table 2 of the paper, and "Rz is
// collinear with Ry, r = 1.0, so only one is kept").
// Thread: pure functions, any thread. Failure: a constant column (or fewer than two
// rows) has no correlation: NaN, never a pair.
#pragma once

#include <Eigen/Dense>

#include <vector>

namespace kg::fitting {

// r of a and b (same length); NaN when either has zero variance or n < 2.
double pearson(const Eigen::VectorXd& a, const Eigen::VectorXd& b);

struct CollinearPair {
    int a = 0, b = 0;       // column indices, a < b
    double r = 0.0;         // their correlation
};

struct CorrelationTable {
    Eigen::VectorXd withTarget;            // r of y with each column of X
    Eigen::MatrixXd between;               // r between columns (diagonal 1; NaN for constant columns)
    std::vector<CollinearPair> collinear;  // |r| >= threshold, strongest first
};

// Correlations of y with every column of X, and pairs with |r| >= collinearR.
CorrelationTable correlate(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, double collinearR = 0.95);

// Which columns may enter a model when only one of each collinear pair may: going
// through the pairs strongest first, of two still-eligible columns the one less
// correlated with y (|r|) is dropped (the later column on a tie). Constant columns
// (r NaN) are never eligible.
std::vector<bool> eligibleColumns(const CorrelationTable& table);

} // namespace kg::fitting
