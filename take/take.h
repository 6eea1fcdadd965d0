// Takes: recorded (or virtual) tracker streams, in memory and as CSV files.
//
// CSV format (text, UTF-8, one frame per line):
//   # kinegraph-take 1
//   # rate 120
//   # source <free text: device, mocap file, generator>
//   time,shoulder.px,shoulder.py,shoulder.pz,shoulder.qw,shoulder.qx,shoulder.qy,shoulder.qz,shoulder.valid,waist.px,...
//   0,0.01,1.45,-0.1,1,0,0,0,1,...
// Lines starting with '#' before the header are metadata ("# key value"); "rate"
// is the nominal frame rate in Hz. The header is "time" and then, per tracker, the
// eight columns <name>.px .py .pz (metres, world, y up) .qw .qx .qy .qz (unit
// quaternion, tracker -> world) .valid (1 or 0). Tracker names are
// [a-z_][a-z0-9_]*; the pipeline uses shoulder, waist, tool, and fitting also
// left_elbow, right_elbow, left_knee, right_knee. time is seconds, non-decreasing.
// An invalid sample (valid = 0) keeps its row; its pose values are ignored.
// Errors name the file, the line and the column ("take.csv:12: column 5
// (shoulder.qw): 'abc' is not a number").
// Thread: plain data; load and save on the control thread.
#pragma once

#include "graph/value_types.h"

#include <QString>
#include <QStringList>

#include <vector>

namespace kg::take {

inline constexpr int kTakeFormatVersion = 1;

// A valid sample of full quality at `time` (seconds): what generated trackers
// (synthetic performer, virtual trackers on mocap) record.
inline TrackerSample validSample(const Transform& pose, double time) { return {pose, time, 1.0f, true}; }

struct Take {
    QStringList trackers;                                // names, in column order
    double rate = 120.0;                                 // nominal Hz
    QString source;
    std::vector<double> times;                           // per frame, seconds
    std::vector<std::vector<TrackerSample>> samples;     // [tracker][frame]

    int frameCount() const { return int(times.size()); }
    int trackerIndex(const QString& name) const { return int(trackers.indexOf(name)); }
    // Appends an empty frame; fill samples[t].back().
    void addFrame(double time);
    // Adds a tracker column (all frames invalid) and returns its index.
    int addTracker(const QString& name);
};

// The take exactly as loadTake would read it back after saveTake (numbers are
// written in shortest round-trip form, so only these change): every sample carries
// its frame's time, quality 1 when valid and 0 when not, an invalid sample holds the
// default pose, and a quaternion more than 1e-12 off unit length is normalised. A
// runner hands a take to a graph in memory this way (ResourceCache "memory:")
// with the results a file would give.
Take canonicalTake(const Take& take);

bool loadTake(const QString& path, Take* out, QString* error);
bool parseTake(const QByteArray& text, const QString& fileName, Take* out, QString* error);
QByteArray takeToCsv(const Take& take);
bool saveTake(const QString& path, const Take& take, QString* error);   // atomic

} // namespace kg::take
