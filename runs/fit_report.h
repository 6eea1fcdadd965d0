// The --report of kinegraph-cli fit's sport mode: the analysis of METHOD.md
// section 5 on the training frames, per case (group, state, travel) and limb:
//   - Pearson r of UA with the 18 candidate channels (Tx..Rz of shoulder, waist,
//     tool; body/regression.h) and the collinear pairs (|r| >= 0.95);
//   - stepwise multiple regression on the 18 channels (F-in 2.0, F-out 2.0; one of
//     each collinear pair eligible): the steps, chosen variables, R^2, adjusted R^2;
//   - the polynomial on the case's variable at the case's degree (the formula the
//     set holds) and at the degree contiguous-block cross-validation picks
//     (fitting/degree_selection.h), each with R^2, adjusted R^2, residual SD;
//   - two SVG figures per fitted formula: UA vs x with the curve, residuals vs
//     predicted.
// Written as DIR/report.md and DIR/case<k>_<limb>_{fit,residuals}.svg (k from 1,
// in case order). Control (main) thread; throws RunError on a write failure.
#pragma once

#include "body/fit_set.h"

#include <QString>
#include <QStringList>

#include <functional>
#include <vector>

namespace kg::runs {

struct SportReportSetup {
    QString dir;
    QString sport;
    QStringList sources;              // the takes / mocap files, for the heading
    int minFrames = 0;   // body::minimumFitFrames: 0 is 10 per coefficient
    int maxDegree = 5;                // for the CV degree selection
    int folds = 5;
};

// progress(done, total) after each case/limb (may be empty).
void writeSportReport(const std::vector<body::FitFrame>& frames, const std::vector<body::CaseSpec>& cases,
                      const SportReportSetup& setup, const std::function<void(int, int)>& progress);

} // namespace kg::runs
