#include "fit_set.h"

#include "fitting/least_squares.h"

#include <cmath>

namespace kg::body {

std::vector<int> caseFrameIndices(const std::vector<FitFrame>& frames, const CaseSpec& c, int side)
{
    const int g = c.group == Group::Upper ? 0 : 1;
    const int limb = g * 2 + side;   // LeftArm, RightArm, LeftLeg, RightLeg
    std::vector<int> out;
    for (size_t i = 0; i < frames.size(); ++i) {
        const FitFrame& f = frames[i];
        if (f.state[size_t(g)] != c.state || !std::isfinite(f.ua[size_t(limb)]))
            continue;
        if (c.travel != Travel::Any && f.travel[size_t(g)] != c.travel)
            continue;
        out.push_back(int(i));
    }
    return out;
}

QString minimumFitFramesText(int degree, int minFrames)
{
    const int n = minimumFitFrames(degree, minFrames);
    if (minFrames > 0)
        return QStringLiteral("%1 (--min-frames)").arg(n);
    return QStringLiteral("%1 = %2 x %3 coefficients").arg(n).arg(kMinFramesPerCoefficient).arg(degree + 1);
}

RegressionSet fitRegressionSet(const std::vector<FitFrame>& frames, const std::vector<CaseSpec>& cases,
                               const QString& sport, const QString& origin, std::vector<FitCaseResult>* results,
                               int minFrames)
{
    RegressionSet set;
    set.sport = sport;
    set.origin = origin;
    set.mirror = false;
    for (const CaseSpec& c : cases) {
        FitCaseResult res;
        res.spec = c;
        RegressionCase rc;
        rc.group = c.group;
        rc.state = c.state;
        rc.travel = c.travel;
        rc.motion = c.motion;
        const int g = c.group == Group::Upper ? 0 : 1;
        for (int side = 0; side < 2; ++side) {
            const int limb = g * 2 + side;   // LeftArm, RightArm, LeftLeg, RightLeg
            std::vector<double> xs, ys;
            for (int i : caseFrameIndices(frames, c, side)) {
                xs.push_back(frames[size_t(i)].x.get(c.variable));
                ys.push_back(frames[size_t(i)].ua[size_t(limb)]);
            }
            res.frames[size_t(side)] = int(xs.size());
            if (int(xs.size()) < minimumFitFrames(c.degree, minFrames)) {
                // Too few frames for the polynomial: a constant (their mean UA; 0,
                // the calibration swivel, when there are none), said in the case.
                double mean = 0.0;
                for (double y : ys)
                    mean += y / double(ys.size());
                res.error[size_t(side)] = QStringLiteral("%1 usable frames (need %2): constant %3 deg")
                                              .arg(xs.size()).arg(minimumFitFramesText(c.degree, minFrames)).arg(mean, 0, 'g', 4);
                Formula f;
                f.kind = Formula::Kind::Polynomial;
                f.inputs = {c.variable};
                f.coefficients = {mean};
                f.r2 = 0.0;
                rc.limb[size_t(side)] = f;
                rc.motion += QStringLiteral(" [%1: %2 training frames, held at their mean UA]")
                                 .arg(side == 0 ? "left" : "right").arg(xs.size());
                continue;
            }
            const fitting::LinearFit poly = fitting::fitPolynomial(Eigen::Map<const Eigen::VectorXd>(xs.data(), Eigen::Index(xs.size())),
                                                Eigen::Map<const Eigen::VectorXd>(ys.data(), Eigen::Index(ys.size())),
                                                c.degree);
            if (!poly.ok) {
                res.error[size_t(side)] = poly.error;
                continue;
            }
            Formula f;
            f.kind = Formula::Kind::Polynomial;
            f.inputs = {c.variable};
            f.coefficients.assign(poly.coefficients.data(), poly.coefficients.data() + poly.coefficients.size());
            f.r2 = poly.r2;
            rc.limb[size_t(side)] = f;
            res.r2[size_t(side)] = poly.r2;
            res.residualSd[size_t(side)] = poly.residualSd;
        }
        if (rc.limb[0] || rc.limb[1])
            set.cases.push_back(rc);
        if (results)
            results->push_back(res);
    }
    return set;
}

bool sportCases(const QString& sport, std::vector<CaseSpec>* out)
{
    const Variable toolTy{Tracker::Tool, Channel::Ty}, waistTy{Tracker::Waist, Channel::Ty};
    const Variable waistRy{Tracker::Waist, Channel::Ry}, shoulderRy{Tracker::Shoulder, Channel::Ry};
    out->clear();
    if (sport == "golf") {
        for (const char* st : {"backswing", "downswing"}) {
            out->push_back({Group::Upper, st, Travel::Any, toolTy, 2, QStringLiteral("golf %1").arg(st)});
            out->push_back({Group::Lower, st, Travel::Any, waistRy, 2, QStringLiteral("golf %1").arg(st)});
        }
        return true;
    }
    if (sport == "sword" || sport == "bat") {
        out->push_back({Group::Upper, "front", Travel::Any, toolTy, 3, "chudan-jodan"});
        for (const char* st : {"left", "right"})
            for (Travel t : {Travel::TowardSide, Travel::TowardFront})
                out->push_back({Group::Upper, st, t, shoulderRy, 2, QStringLiteral("chudan-waki, %1, %2").arg(st, travelName(t))});
        out->push_back({Group::Lower, "front", Travel::Any, waistTy, 2, "squat"});
        for (const char* st : {"left", "right"})
            out->push_back({Group::Lower, st, Travel::Any, waistRy, 2, QStringLiteral("waist rotation, %1").arg(st)});
        return true;
    }
    return false;
}

} // namespace kg::body
