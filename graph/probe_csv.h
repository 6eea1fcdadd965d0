// Writes probe samples as CSV: one row per frame, columns "frame,time" then, per
// probe, "label" or "label.suffix" for each of its type's columns (Vec3: .x .y .z).
// Every probe of a plan gets exactly one sample per frame, so rows are assembled by
// taking one sample from each ring. Thread: the probes' consumer thread.
//
// writeProbeHistoriesCsv writes what ProbeHistory objects hold (a scope's buffer) in
// the same format, so a scope's export of a run and `kinegraph-cli run --probe-out`
// of the same run are the same bytes.
#pragma once

#include "probe.h"
#include "probe_history.h"

#include <QFile>
#include <QTextStream>

namespace kg {

class ProbeCsvWriter {
public:
    struct Column {
        QString label;                    // e.g. "osc1.value"
        std::shared_ptr<ProbeRing> ring;
    };

    // Opens `path` for writing and writes the header. False with *error on failure.
    bool open(const QString& path, const std::vector<Column>& columns, QString* error);
    // Writes every complete row available (one sample from each ring per row).
    // Returns the number of rows written.
    std::size_t drain();
    bool close(QString* error);

    static QString formatNumber(double v);   // shortest text that reads back the same double
    // "frame,time,label[.suffix]..." for probes of these labels and types (no newline).
    static QString header(const std::vector<std::pair<QString, TypeId>>& probes);

private:
    QFile file_;
    QTextStream out_;
    std::vector<Column> columns_;
    std::vector<double> buffer_;
};

struct ProbeHistoryColumn {
    QString label;                    // e.g. "swivel.left_arm"
    const ProbeHistory* history = nullptr;
};

// Writes one row per frame that every history holds, in frame order (histories
// started at different frames, or cut by their caps, share only some frames); the
// time column is the first history's. False with *error when the file cannot be
// written or a column has no history. *rows (optional) gets the rows written.
bool writeProbeHistoriesCsv(const QString& path, const std::vector<ProbeHistoryColumn>& columns, QString* error,
                            std::size_t* rows = nullptr);

} // namespace kg
