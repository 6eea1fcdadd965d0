// The editor's Calibrate Performer action: one calibration at a time (the tracker
// source captured for a window, the body calibrated and written, the performer node
// pointed at it), run off the GUI thread by runs::runEditorCalibration
// (runs/calibration_run.h: the same code as `kinegraph-cli calibrate`; ui/ does not
// run plans itself), or by the runner a test sets. A live source is shared with the running graph through the
// DeviceHub, so calibrating does not stop the capture.
//
// Thread: GUI thread; the runner runs on a worker thread on a copy of the graph
// (JSON), and its result comes back queued to the GUI thread.
#pragma once

#include "graph/graph_document.h"
#include "runs/calibration_run.h"

#include <QObject>
#include <QStringList>

#include <functional>
#include <thread>

namespace kg::ui {

using CalibrationJob = runs::CalibrationJob;
using CalibrationJobResult = runs::CalibrationJobResult;

using CalibrationRunner = std::function<CalibrationJobResult(const CalibrationJob&)>;

// What the dialog asks (or a test gives).
struct CalibrationSettings {
    double seconds = 2.0;
    double start = 0.0;
    double height = 1.75;     // used when the performer has no body file
    QString outPath;          // empty: beside the graph, "<performer>-calibrated.json"
};

class PerformerCalibration : public QObject {
    Q_OBJECT
public:
    PerformerCalibration(GraphDocument& doc, QObject* parent = nullptr);
    ~PerformerCalibration() override;

    void setRunner(CalibrationRunner runner) { runner_ = std::move(runner); }
    // The document's file (relative paths, messages); empty while unsaved.
    void setGraphPath(const QString& path) { graphPath_ = path; }
    bool hasRunner() const { return bool(runner_); }
    bool running() const { return running_; }

    // True for the node types the action is offered on: the tracker sources and the performer.
    static bool offeredOn(const QString& type);
    // Starts calibrating from `node` (a tracker source or a body.performer); false with
    // *why when it cannot start (none running, a source or performer to find).
    bool start(NodeId node, const CalibrationSettings& settings, QString* why);
    // The job start() would run (for the dialog's defaults and tests).
    bool makeJob(NodeId node, const CalibrationSettings& settings, CalibrationJob* job, NodeId* performer, QString* why) const;

signals:
    void message(const QString& line);   // the report, line by line, and the outcome
    void finished(bool ok);

private:
    void done(const CalibrationJobResult& result, NodeId performer, const QString& outPath);

    GraphDocument& doc_;
    CalibrationRunner runner_ = runs::runEditorCalibration;   // a test may set another
    QString graphPath_;
    bool running_ = false;
    std::thread worker_;
};

} // namespace kg::ui
