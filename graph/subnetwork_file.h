// How graph files (graph_file.h) keep subnetworks: optional, under "layout":
//
//   "subnetworks": [ {"id": 1, "name": "Truth ghost", "members": [17], "position": [x, y]} ]
//
// Written only when the document has one, so files without subnetworks save as
// before. Reading checks everything and reports each problem with its JSON path:
// a positive integer id used once, a string name, a non-empty array of ids of nodes
// the file has ($.layout.subnetworks[0].members[2]), no node in two subnetworks or
// listed twice, and [x, y]. A bad entry is an error (the file does not load), not a
// warning: a half-read group would save differently. Thread: control thread.
#pragma once

#include "graph_document.h"

#include <QJsonArray>
#include <QSet>

namespace kg {

struct SubnetworkFileIssue {
    QString jsonPath;
    QString message;
};

// The subnetworks whose members are all in `chosen` (members outside it dropped;
// one left empty is left out).
QJsonArray subnetworksToJson(const GraphDocument& doc, const QSet<NodeId>& chosen);

// Reads $.layout.subnetworks into doc (raw edits; nodes must be loaded already).
// Appends to *errors and inserts nothing from an entry with a problem.
void readSubnetworks(const QJsonValue& value, GraphDocument& doc, QList<SubnetworkFileIssue>* errors);

} // namespace kg
