// Graph files (.kgraph): versioned JSON holding nodes, links and the editor layout.
//
//   { "format": "kinegraph-graph", "version": 1,
//     "nodes":  [ {"id": 1, "type": "math.muladd", "name": "muladd1", "params": {"b": 2}} ],
//     "links":  [ {"from": {"node": 1, "port": "out"}, "to": {"node": 2, "port": "a"}} ],
//     "layout": { "nodes": {"1": [x, y]}, "comments": [ {"text": "...", "rect": [x, y, w, h]} ],
//                 "probes": [ {"node": 1, "port": "out"} ] } }
//
// "probes" (optional; version 1 files without it load as before) are the output
// ports the user keeps probed; a probe on a missing node is dropped with a warning.
// Loading validates everything and reports each problem with the file and the JSON
// path ($.nodes[2].params.freq). A file from a newer format version is refused. A
// node of an unknown type (a plugin not loaded) is kept with its parameters and links
// and reported as a warning, so saving the file again loses nothing; the compiler
// refuses to run it. Saving is atomic (QSaveFile). Thread: control thread.
#pragma once

#include "editor_layout.h"
#include "graph_document.h"

#include <QByteArray>
#include <QStringList>

namespace kg {

inline constexpr int kGraphFormatVersion = 1;

struct GraphFileIssue {
    QString file;
    QString jsonPath;   // "$.nodes[2].type"; "$" for the whole document
    QString message;
    QString text() const;   // "file: $.path: message"
};

struct GraphLoadResult {
    bool ok = false;                   // false: the document was left empty
    QList<GraphFileIssue> errors;
    QList<GraphFileIssue> warnings;    // loaded anyway (unknown type, unknown parameter)
    QString errorText() const;
};

// Replaces the contents of doc and layout. On failure both are left cleared.
GraphLoadResult loadGraph(const QString& path, GraphDocument& doc, EditorLayout& layout);
GraphLoadResult loadGraphFromJson(const QByteArray& json, const QString& fileName, GraphDocument& doc,
                                  EditorLayout& layout);

QByteArray graphToJson(const GraphDocument& doc, const EditorLayout& layout);
// Writes atomically; on failure the old file is untouched and *error names the file.
bool saveGraph(const QString& path, const GraphDocument& doc, const EditorLayout& layout, QString* error);

} // namespace kg
