// One calibration, as `kinegraph-cli calibrate` and the editor's Calibrate Performer
// action run it: capture the graph's tracker source for a window (source_capture.h:
// offline for a recording, in real time for a live device, which a running editor
// graph on the same URI shares through the DeviceHub), average the valid samples,
// calibrate over the base body (body/tracker_calibration.h) and write the body.
//
// Thread: the control thread or a worker thread (it copies `doc` first, compiles and
// runs its own plan; `doc` is only read, and must not change while it is copied).
// Errors in the graph or the source throw CliError (one line naming the graph);
// a refused calibration (a moving stance, too few valid samples) or an unwritable
// body is returned in `error` with the report so far.
#pragma once

#include "source_capture.h"

#include "body/skeleton.h"
#include "body/tracker_calibration.h"

#include "ui/shell/performer_calibration.h"   // the editor's job: plain structs, QtCore only

#include <QStringList>

namespace kg::cli {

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

// The editor's runner (ui/shell/performer_calibration.h): the job's graph copy, base
// body (its file, or from its height) and window through runCalibration. Never
// throws: every error is the result's one line. Any thread.
ui::CalibrationJobResult runEditorCalibration(const ui::CalibrationJob& job);

} // namespace kg::cli
