// One calibration, as `kinegraph-cli calibrate` and the editor's Calibrate Performer
// action run it: capture the graph's tracker source for a window (source_capture.h:
// offline for a recording, in real time for a live device, which a running editor
// graph on the same URI shares through the DeviceHub), average the valid samples,
// calibrate over the base body (body/tracker_calibration.h) and write the body.
//
// Thread: the control thread or a worker thread (it copies `doc` first, compiles and
// runs its own plan; `doc` is only read, and must not change while it is copied).
// Errors in the graph or the source throw RunError (one line naming the graph);
// a refused calibration (a moving stance, too few valid samples) or an unwritable
// body is returned in `error` with the report so far.
#pragma once

#include "source_capture.h"

#include "body/skeleton.h"
#include "body/tracker_calibration.h"

#include "graph/graph_document.h"
#include "graph_edit.h"

#include <QByteArray>
#include <QStringList>

namespace kg::runs {

struct CalibrationRequest {
    SourceCaptureOptions capture;
    body::CalibrationLimits limits;
    body::BodyDimensions base;
    QString baseText;      // where the base came from, for the report
    QString sourceName;    // the tracker source node; empty: the graph's only one
    QString outPath;       // the body file to write
};

struct CalibrationOutcome {
    bool ok = false;
    QString error;                     // one line, when !ok
    QStringList lines;                 // the report, in the order calibrate prints it
    body::CalibrationResult result;    // when ok
};

CalibrationOutcome runCalibration(const GraphDocument& doc, const QString& path, const CalibrationRequest& request);

// The editor's Calibrate Performer (ui/shell/performer_calibration.h): what it asks
// for, as plain values, so the job can run on a worker thread on a copy of the graph.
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

// The editor's runner: the job's graph copy, base body (its file, or from its
// height) and window through runCalibration. Never throws: every error is the
// result's one line. Any thread.
CalibrationJobResult runEditorCalibration(const CalibrationJob& job);

// calibrate --graph-out: saves the graph as `path` with every body.yaw_state fixed on
// its heading and every body.performer reading `bodyPath`; relative file parameters
// are rewritten for the new graph's folder. Returns the lines to print; throws
// RunError when it cannot be written.
QStringList writeCalibratedGraph(GraphEditor& g, const body::CalibrationResult& r, const QString& path,
                                 const QString& bodyPath);

} // namespace kg::runs
