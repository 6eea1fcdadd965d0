// A small SVG plot writer for fit reports: scatter points, an optional fitted
// curve (one polyline), an optional horizontal zero line, axes with "nice" ticks
// (1, 2, 5 x 10^k) and labels, a title. Plain SVG 1.1 text, no scripts, no fonts
// beyond the generic sans-serif.
//
// Size: with more than maxPoints finite points, every k-th point is kept (k =
// ceil(n / maxPoints), in the given order: deterministic), so a report of long
// takes stays small. The axis ranges still cover all points. Non-finite points
// and curve vertices are left out (a curve is drawn as one polyline of its finite
// vertices).
// Thread: pure functions, any thread. Failure: writeSvg returns false with
// *error "PATH: cannot write: why".
#pragma once

#include <QString>

#include <vector>

namespace kg::fitting {

struct PlotSpec {
    QString title, xLabel, yLabel;
    std::vector<double> px, py;           // scatter points
    std::vector<double> cx, cy;           // fitted curve vertices (drawn in this order)
    bool zeroLine = false;                // a horizontal line at y = 0
    int maxPoints = 5000;
    int width = 640, height = 440;        // px
};

QString renderSvg(const PlotSpec& spec);
bool writeSvg(const QString& path, const PlotSpec& spec, QString* error);

// Tick values covering [lo, hi], about `target` of them, at a 1/2/5 x 10^k step.
std::vector<double> niceTicks(double lo, double hi, int target = 6);

} // namespace kg::fitting
