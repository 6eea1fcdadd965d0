// kinegraph-bench-scopes (comparison build): the same live scope drawn with Qt Charts
// and with QCustomPlot, to choose the plotting library of ui/scopes.
//
// A scope of 8 traces at 240 Hz over a 10 s window (2400 points each) in a 1200 x 400
// widget (offscreen platform), drawn into a QImage. Printed, as medians over kTrials:
//   <lib>_repaint_ms_8x2400         one full redraw of the unchanged scope;
//   <lib>_append_repaint_ms_8x2400  24 new samples per trace (100 ms of signal, the
//                                   editor's status interval), the 24 oldest dropped,
//                                   the time axis moved, then the redraw.
#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QPainter>

#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#ifndef KG_BENCH_BUILD_TYPE
#define KG_BENCH_BUILD_TYPE "unknown"
#endif

namespace {

constexpr int kTraces = 8;
constexpr int kPoints = 2400;   // 10 s at 240 Hz
constexpr double kRate = 240.0;
constexpr int kAppend = 24;     // 100 ms at 240 Hz
constexpr int kTrials = 41;
constexpr int kWidth = 1200, kHeight = 400;

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

double sample(int trace, long frame) { return std::sin(double(frame) / kRate * (1.0 + trace) * 2.0) + 0.3 * trace; }

double timeMs(const std::function<void()>& f)
{
    QElapsedTimer t;
    t.start();
    f();
    return double(t.nsecsElapsed()) / 1e6;
}

struct Result {
    double repaint = 0, appendRepaint = 0;
};

// The sample window of a trace ending before frame `end`.
QList<QPointF> windowPoints(int trace, long end)
{
    QList<QPointF> points;
    points.reserve(kPoints);
    for (long f = end - kPoints; f < end; ++f)
        points.append(QPointF(double(f), sample(trace, f)));
    return points;
}

// replaceWhole: each update replaces a trace's points (QXYSeries::replace, the
// documented fast path) instead of append + removePoints.
Result benchCharts(QImage& image, bool replaceWhole)
{
    auto* chart = new QChart;
    chart->legend()->setVisible(true);
    chart->setAnimationOptions(QChart::NoAnimation);
    auto* x = new QValueAxis;
    auto* y = new QValueAxis;
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    std::vector<QLineSeries*> series;
    for (int t = 0; t < kTraces; ++t) {
        auto* s = new QLineSeries;
        QList<QPointF> points;
        for (long f = 0; f < kPoints; ++f)
            points.append(QPointF(double(f), sample(t, f)));
        s->replace(points);
        s->setName(QStringLiteral("trace %1").arg(t));
        chart->addSeries(s);
        s->attachAxis(x);
        s->attachAxis(y);
        series.push_back(s);
    }
    x->setRange(0, kPoints);
    y->setRange(-1.5, 3.5);
    QChartView view(chart);
    view.setRenderHint(QPainter::Antialiasing);
    view.resize(kWidth, kHeight);
    view.show();
    QApplication::processEvents();
    auto draw = [&] {
        QApplication::processEvents();
        QPainter p(&image);
        view.render(&p);
    };
    draw();
    Result r;
    std::vector<double> repaint, append;
    for (int i = 0; i < kTrials; ++i)
        repaint.push_back(timeMs(draw));
    long next = kPoints;
    for (int i = 0; i < kTrials; ++i)
        append.push_back(timeMs([&] {
            for (int t = 0; t < kTraces; ++t) {
                if (replaceWhole) {
                    series[size_t(t)]->replace(windowPoints(t, next + kAppend));
                    continue;
                }
                QList<QPointF> points;
                for (int k = 0; k < kAppend; ++k)
                    points.append(QPointF(double(next + k), sample(t, next + k)));
                series[size_t(t)]->append(points);
                series[size_t(t)]->removePoints(0, kAppend);
            }
            next += kAppend;
            x->setRange(double(next - kPoints), double(next));   // the window ends at `next`
            draw();
        }));
    r.repaint = median(repaint);
    r.appendRepaint = median(append);
    return r;
}

// fastPolylines: QCP::phFastPolylines (one drawPolyline per graph, not per segment).
Result benchCustomPlot(QImage& image, bool fastPolylines)
{
    QCustomPlot plot;
    plot.setPlottingHint(QCP::phFastPolylines, fastPolylines);
    plot.resize(kWidth, kHeight);
    plot.legend->setVisible(true);
    plot.setAntialiasedElements(QCP::aeAll);
    std::vector<QCPGraph*> graphs;
    for (int t = 0; t < kTraces; ++t) {
        QCPGraph* g = plot.addGraph();
        QVector<double> keys, values;
        for (long f = 0; f < kPoints; ++f) {
            keys.append(double(f));
            values.append(sample(t, f));
        }
        g->setData(keys, values, true);
        g->setName(QStringLiteral("trace %1").arg(t));
        g->setPen(QPen(QColor::fromHsv(t * 45, 200, 220), 1.5));
        graphs.push_back(g);
    }
    plot.xAxis->setRange(0, kPoints);
    plot.yAxis->setRange(-1.5, 3.5);
    plot.show();
    QApplication::processEvents();
    // The on-screen path: replot() draws the layers into the plot's buffers (with
    // fast polylines; toPainter's vector mode would draw segment by segment), then
    // the widget paints its buffers into the image.
    auto draw = [&] {
        QApplication::processEvents();
        plot.replot();
        QPainter p(&image);
        plot.render(&p);
    };
    draw();
    Result r;
    std::vector<double> repaint, append;
    for (int i = 0; i < kTrials; ++i)
        repaint.push_back(timeMs(draw));
    long next = kPoints;
    for (int i = 0; i < kTrials; ++i)
        append.push_back(timeMs([&] {
            for (int t = 0; t < kTraces; ++t) {
                QCPGraph* g = graphs[size_t(t)];
                for (int k = 0; k < kAppend; ++k)
                    g->addData(double(next + k), sample(t, next + k));
                g->data()->removeBefore(double(next + kAppend - kPoints));
            }
            next += kAppend;
            plot.xAxis->setRange(double(next + kAppend - kPoints), double(next + kAppend));
            draw();
        }));
    r.repaint = median(repaint);
    r.appendRepaint = median(append);
    return r;
}

} // namespace

int main(int argc, char** argv)
{
    qputenv("QT_QPA_PLATFORM", qgetenv("QT_QPA_PLATFORM").isEmpty() ? QByteArray("offscreen") : qgetenv("QT_QPA_PLATFORM"));
    QApplication app(argc, argv);
    QImage image(kWidth, kHeight, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    std::printf("build_type: %s\n", KG_BENCH_BUILD_TYPE);
    auto print = [](const char* name, const Result& r) {
        std::printf("%s_repaint_ms_8x2400: %.2f ms\n", name, r.repaint);
        std::printf("%s_append_repaint_ms_8x2400: %.2f ms\n", name, r.appendRepaint);
        std::fflush(stdout);
    };
    print("qtcharts_append", benchCharts(image, false));
    print("qtcharts_replace", benchCharts(image, true));
    image.save(QStringLiteral("scope_bench_qtcharts.png"));
    image.fill(Qt::white);
    print("qcustomplot", benchCustomPlot(image, false));
    print("qcustomplot_fastpolylines", benchCustomPlot(image, true));
    image.save(QStringLiteral("scope_bench_qcustomplot.png"));
    return 0;
}
