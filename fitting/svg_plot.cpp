#include "svg_plot.h"

#include <QSaveFile>

#include <algorithm>
#include <cmath>

namespace kg::fitting {

namespace {

QString esc(const QString& s) { return s.toHtmlEscaped(); }
QString num(double v) { return QString::number(v, 'f', 1); }

struct Range {
    double lo = INFINITY, hi = -INFINITY;
    void add(double v)
    {
        if (std::isfinite(v)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    }
    void finish()
    {
        if (!(lo <= hi)) {
            lo = 0;
            hi = 1;
        } else if (hi - lo <= 1e-12 * std::max(1.0, std::abs(lo))) {
            const double pad = std::max(1.0, std::abs(lo)) * 0.5;
            lo -= pad;
            hi += pad;
        } else {
            const double pad = (hi - lo) * 0.04;
            lo -= pad;
            hi += pad;
        }
    }
};

QString tickLabel(double v, double step)
{
    if (std::abs(v) < step * 1e-9)
        v = 0;
    const int decimals = std::max(0, -int(std::floor(std::log10(step) + 1e-9)));
    if (std::abs(v) >= 1e5 || (v != 0 && std::abs(v) < 1e-4))
        return QString::number(v, 'g', 3);
    return QString::number(v, 'f', decimals);
}

} // namespace

std::vector<double> niceTicks(double lo, double hi, int target)
{
    std::vector<double> ticks;
    if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi) || target < 1)
        return ticks;
    const double raw = (hi - lo) / target;
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    double step = mag;
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * mag >= raw) {
            step = m * mag;
            break;
        }
    for (double t = std::ceil(lo / step) * step; t <= hi + step * 1e-9; t += step)
        ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
    return ticks;
}

QString renderSvg(const PlotSpec& s)
{
    const double left = 70, right = 20, top = 40, bottom = 55;
    const double w = s.width, h = s.height;
    const double pw = w - left - right, ph = h - top - bottom;
    Range rx, ry;
    const size_t np = std::min(s.px.size(), s.py.size());
    size_t finite = 0;
    for (size_t i = 0; i < np; ++i) {
        rx.add(s.px[i]);
        ry.add(s.py[i]);
        finite += std::isfinite(s.px[i]) && std::isfinite(s.py[i]) ? 1 : 0;
    }
    const size_t nc = std::min(s.cx.size(), s.cy.size());
    for (size_t i = 0; i < nc; ++i) {
        rx.add(s.cx[i]);
        ry.add(s.cy[i]);
    }
    if (s.zeroLine)
        ry.add(0.0);
    rx.finish();
    ry.finish();
    auto X = [&](double v) { return left + (v - rx.lo) / (rx.hi - rx.lo) * pw; };
    auto Y = [&](double v) { return top + (ry.hi - v) / (ry.hi - ry.lo) * ph; };

    QString out;
    out += QStringLiteral("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    out += QStringLiteral("<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"%1\" height=\"%2\" viewBox=\"0 0 %1 %2\" "
                          "font-family=\"sans-serif\" font-size=\"12\">\n").arg(s.width).arg(s.height);
    out += QStringLiteral("<rect x=\"0\" y=\"0\" width=\"%1\" height=\"%2\" fill=\"white\"/>\n").arg(s.width).arg(s.height);
    out += QStringLiteral("<text x=\"%1\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">%2</text>\n").arg(num(w / 2), esc(s.title));

    // Axes, ticks, grid.
    out += QStringLiteral("<g stroke=\"#ddd\" stroke-width=\"1\">\n");
    const std::vector<double> xt = niceTicks(rx.lo, rx.hi), yt = niceTicks(ry.lo, ry.hi);
    for (double t : xt)
        out += QStringLiteral("<line x1=\"%1\" y1=\"%2\" x2=\"%1\" y2=\"%3\"/>\n").arg(num(X(t)), num(top), num(top + ph));
    for (double t : yt)
        out += QStringLiteral("<line x1=\"%1\" y1=\"%2\" x2=\"%3\" y2=\"%2\"/>\n").arg(num(left), num(Y(t)), num(left + pw));
    out += QStringLiteral("</g>\n");
    out += QStringLiteral("<rect x=\"%1\" y=\"%2\" width=\"%3\" height=\"%4\" fill=\"none\" stroke=\"black\"/>\n")
               .arg(num(left), num(top), num(pw), num(ph));
    const double xStep = xt.size() > 1 ? xt[1] - xt[0] : 1.0, yStep = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
    for (double t : xt)
        out += QStringLiteral("<text x=\"%1\" y=\"%2\" text-anchor=\"middle\">%3</text>\n").arg(num(X(t)), num(top + ph + 16), esc(tickLabel(t, xStep)));
    for (double t : yt)
        out += QStringLiteral("<text x=\"%1\" y=\"%2\" text-anchor=\"end\">%3</text>\n").arg(num(left - 6), num(Y(t) + 4), esc(tickLabel(t, yStep)));
    out += QStringLiteral("<text x=\"%1\" y=\"%2\" text-anchor=\"middle\">%3</text>\n").arg(num(left + pw / 2), num(h - 12), esc(s.xLabel));
    out += QStringLiteral("<text x=\"16\" y=\"%1\" text-anchor=\"middle\" transform=\"rotate(-90 16 %1)\">%2</text>\n")
               .arg(num(top + ph / 2), esc(s.yLabel));
    if (s.zeroLine)
        out += QStringLiteral("<line x1=\"%1\" y1=\"%2\" x2=\"%3\" y2=\"%2\" stroke=\"#888\" stroke-dasharray=\"4 3\"/>\n")
                   .arg(num(left), num(Y(0.0)), num(left + pw));

    // Points, decimated.
    const size_t stride = finite > size_t(std::max(s.maxPoints, 1)) ? (finite + size_t(s.maxPoints) - 1) / size_t(s.maxPoints) : 1;
    out += QStringLiteral("<g fill=\"#1f77b4\" fill-opacity=\"0.5\">\n");
    size_t seen = 0;
    for (size_t i = 0; i < np; ++i) {
        if (!std::isfinite(s.px[i]) || !std::isfinite(s.py[i]))
            continue;
        if (seen++ % stride != 0)
            continue;
        out += QStringLiteral("<circle cx=\"%1\" cy=\"%2\" r=\"2\"/>\n").arg(num(X(s.px[i])), num(Y(s.py[i])));
    }
    out += QStringLiteral("</g>\n");
    if (nc > 0) {
        QString pts;
        for (size_t i = 0; i < nc; ++i)
            if (std::isfinite(s.cx[i]) && std::isfinite(s.cy[i]))
                pts += QStringLiteral("%1,%2 ").arg(num(X(s.cx[i])), num(Y(s.cy[i])));
        out += QStringLiteral("<polyline fill=\"none\" stroke=\"#d62728\" stroke-width=\"2\" points=\"%1\"/>\n").arg(pts.trimmed());
    }
    out += QStringLiteral("</svg>\n");
    return out;
}

bool writeSvg(const QString& path, const PlotSpec& spec, QString* error)
{
    QSaveFile f(path);
    const QByteArray text = renderSvg(spec).toUtf8();
    if (!f.open(QIODevice::WriteOnly) || f.write(text) != text.size() || !f.commit()) {
        *error = QStringLiteral("%1: cannot write: %2").arg(path, f.errorString());
        return false;
    }
    return true;
}

} // namespace kg::fitting
