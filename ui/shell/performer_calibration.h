// The editor's Calibrate Performer action: one calibration at a time (the tracker
// source captured for a window, the body calibrated and written, the performer node
// pointed at it), run off the GUI thread by a runner the application provides
// (runs/calibration_run.h: the same code as `kinegraph-cli calibrate`; ui/ does not
// run plans itself). A live source is shared with the running graph through the
// DeviceHub, so calibrating does not stop the capture.
//
// Thread: GUI thread; the runner runs on a worker thread on a copy of the graph
// (JSON), and its result comes back queued to the GUI thread.
#pragma once

#include "graph/graph_document.h"

#include <QObject>
#include <QStringList>

#include <functional>
#include <thread>

namespace kg::ui {

struct CalibrationJob {
    const NodeRegistry* registry = nullptr;
    QByteArray graphJson;     // the document as it is (saved or not)
    QString graphPath;        // for messages
    QString baseDirectory;    // what relative file parameters resolve against (the document's)
    QString sourceName;       // the tracker source; empty: the graph's only one
    double seconds = 2.0;     // the window, s
    double start = 0.0;       // graph time it starts at (recordings), s
    QString baseBodyPath;     // the base body file; empty: from `height`
    double height = 1.75;     // m
    QString outPath;          // the body file to write
};

struct CalibrationJobResult {
    bool ok = false;
    QString error;            // one line when !ok
    QStringList lines;        // the report
};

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
    CalibrationRunner runner_;
    QString graphPath_;
    bool running_ = false;
    std::thread worker_;
};

} // namespace kg::ui
