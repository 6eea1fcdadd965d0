// Graph fragments: a set of nodes with the links among them, for copy, paste and
// duplicate. A fragment is a graph file's JSON object (graph_file.h: the same
// format, version and node and link serialisation) holding only the chosen nodes,
// the links whose both ends are among them, their positions and bypass flags; no
// comments, no probes. A whole graph file therefore pastes as a fragment too.
//
// Thread: control thread (the document's). Errors name the JSON path
// ("fragment: $.nodes[1].type: ...").
#pragma once

#include "graph_document.h"

#include <QJsonObject>
#include <QList>
#include <QPointF>
#include <QString>

namespace kg {

// The clipboard MIME type of a fragment's JSON (compact UTF-8).
inline const QString kFragmentMimeType = QStringLiteral("application/x-kinegraph-fragment+json");

// The fragment of `nodes` (ids doc does not have are skipped; written in ascending
// id order).
QJsonObject graphFragmentToJson(const GraphDocument& doc, const QList<NodeId>& nodes);

// Adds the fragment's nodes and their internal links to doc in one undo step ("Paste
// N nodes"): each node gets a new id and keeps its name unless doc has it already
// (then the name's stem with the first free number, GraphDocument::uniqueName), its
// parameters (upgraded and checked as a file's are), bypass flag, and position
// shifted by `offset` (a node without one gets none). Returns the new ids in the
// order of the fragment's "nodes" array. On any error (not a graph object, an
// unknown node type, a bad parameter, a link that does not check) nothing changes:
// returns an empty list and sets *error to every problem, each with its JSON path.
// An empty fragment adds nothing and is no error.
QList<NodeId> pasteGraphFragment(GraphDocument& doc, const QJsonObject& fragment, QPointF offset,
                                 QString* error = nullptr);

} // namespace kg
