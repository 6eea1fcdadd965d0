// Graph files (.kgraph): versioned JSON holding nodes, links and the editor layout.
//
//   { "format": "kinegraph-graph", "version": 1, "rate": 120,
//     "nodes":  [ {"id": 1, "type": "math.muladd", "name": "muladd1", "params": {"b": 2}},
//                 {"id": 2, "type": "my.osc", "name": "osc1", "typeVersion": 2, "params": {...}} ],
//     "links":  [ {"from": {"node": 1, "port": "out"}, "to": {"node": 2, "port": "a"}} ],
//     "layout": { "nodes": {"1": [x, y]}, "comments": [ {"text": "...", "rect": [x, y, w, h]} ],
//                 "probes": [ {"node": 1, "port": "out"} ],
//                 "subnetworks": [ {"id": 1, "name": "...", "members": [1], "position": [x, y]} ] } }
//
// "subnetworks" (optional) are editor layout: groups of nodes drawn as one
// collapsed node (subnetwork_file.h has the rules); the plan never sees them.
//
// "probes" (optional; version 1 files without it load as before) are the output
// ports the user keeps probed; a probe on a missing node is dropped with a warning,
// one on a port the node's type does not have is kept with a warning.
//
// "typeVersion" (optional, a positive integer; absent = 1) is the version of the
// node's type (NodeTypeInfo::version) its params were written for. Saving writes the
// registered version, and leaves the key out when it is 1, so files of unversioned
// types stay as they were. Loading an older version runs the type's upgrade hook on
// the params before they are checked (no hook: they load as written); an upgrade
// that fails, or a version newer than the registered one, is an error naming the
// node and both versions. A node of unknown type keeps the version it was saved with.
//
// "rate" (optional, Hz in (0, 10000]; absent = 60, graph_rate.h) is the graph rate
// the runners and the editor run at unless a command line's --rate overrides it;
// saved only when the document has one (GraphDocument::hasRate).
//
// "bypass" (optional, true or false; absent = false) marks a bypassed node
// (NodeRecord::bypassed); saving writes it only when true.
//
// The layout and the probes are the document's own (GraphDocument::layout(),
// probes()); loading replaces them with the rest, saving writes them.
// Loading validates everything and reports each problem with the file and the JSON
// path ($.nodes[2].params.freq). A file from a newer format version is refused. A
// node of an unknown type (a plugin not loaded) is kept with its parameters and links
// and reported as a warning, so saving the file again loses nothing; the compiler
// refuses to run it. Saving is atomic (QSaveFile). Thread: control thread.
#pragma once

#include "graph_document.h"

#include <QByteArray>
#include <QJsonObject>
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

// With refuseUnknownTypes a node of an unregistered type is an error
// ($.nodes[i].type) instead of a warning: what a runner that must run the graph wants
// (one line, where a warning and then the compile's error said it twice). The editor
// keeps such a node (its plugin may come later).
struct GraphReadOptions {
    bool refuseUnknownTypes = false;
};

// Replaces the whole contents of doc (nodes, links, layout, probes). On failure doc is
// left cleared. Either way its undo stack ends empty and clean (nothing unsaved).
GraphLoadResult loadGraph(const QString& path, GraphDocument& doc, const GraphReadOptions& options = {});
GraphLoadResult loadGraphFromJson(const QByteArray& json, const QString& fileName, GraphDocument& doc,
                                  const GraphReadOptions& options = {});

QByteArray graphToJson(const GraphDocument& doc);

// ---- the pieces graph files and graph fragments (graph_fragment.h) share ----------
// Writing: the graph-file object of the nodes `which` names (those doc has, in
// ascending id order), the links with both ends among them and their positions.
// WholeDocument adds the comments and the probes on those nodes (what a file saves);
// NodesOnly leaves both out (a fragment). graphToJson(doc) is the whole document's.
enum class GraphParts { WholeDocument, NodesOnly };
QJsonObject graphToJsonObject(const GraphDocument& doc, const QList<NodeId>& which, GraphParts parts);

// Reading: as loadGraphFromJson, from a parsed object.
GraphLoadResult loadGraphFromObject(const QJsonObject& root, const QString& fileName, GraphDocument& doc,
                                    const GraphReadOptions& options = {});
// Writes atomically; on failure the old file is untouched, doc is unchanged and *error
// names the file. On success the file's folder becomes doc's base directory and doc's
// undo stack is marked clean (saved). Saved into another folder than doc's base
// directory, the relative file parameters are rebased onto it (file_paths.h), in the
// file and then in doc, so the saved graph opens the same files; *rebased (when
// given) gets how many were.
bool saveGraph(const QString& path, GraphDocument& doc, QString* error, int* rebased = nullptr);

} // namespace kg
