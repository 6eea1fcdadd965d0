// Reader for the NIST StRD linear-regression .dat files (../shared/data/nist-strd/,
// README.md there): the header's "File Format" line ranges, the certified block
// (B-lines: estimate and standard deviation; residual standard deviation;
// R-squared) and the data rows (y first, then the predictors).
//
// Tolerated quirks of the files as NIST publishes them: a parameter count whose
// "(B0,...,B7)" list disagrees with it (Longley: the B-lines are what counts), a
// dataset name without "(File.dat)", varying indentation, trailing whitespace-only
// lines, CR LF line endings.
//
// Thread: pure function, any thread. Failure: false with *error "FILE:LINE: what"
// (LINE 1-based; no line when the whole file is at fault).
#pragma once

#include <Eigen/Dense>

#include <QString>
#include <QStringList>

#include <vector>

namespace kg::fitting {

struct StrdDataset {
    QString name;                        // "Filip"
    int predictors = 0;                  // x columns
    int observations = 0;
    bool intercept = true;               // the certified parameters start at B0
    std::vector<int> parameterIndex;     // the k of each B-line, e.g. 0..10, or 1 for NoInt1
    std::vector<double> estimates;       // certified, one per B-line
    std::vector<double> standardDeviations;
    double residualSd = 0.0;             // certified
    double r2 = 0.0;                     // certified
    QStringList columns;                 // from the "Data:" line, e.g. "y", "x1", ...
    Eigen::VectorXd y;
    Eigen::MatrixXd x;                   // observations x predictors

    // Single predictor: the certified model is the polynomial of this degree (the
    // largest B index); 0 when there are several predictors.
    int polynomialDegree() const;
};

bool readStrdFile(const QString& path, StrdDataset* out, QString* error);

} // namespace kg::fitting
