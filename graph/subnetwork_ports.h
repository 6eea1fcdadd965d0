// The ports a collapsed subnetwork shows: one per distinct source (node, output
// port) of a wire that crosses its boundary. An input is an outside output feeding
// any member (one port however many members it feeds); an output is a member's
// output feeding any node outside. Computed from the document's links on demand;
// nothing is stored, so the ports follow every wiring edit. Thread: control thread.
#pragma once

#include "graph_document.h"

#include <QSet>

namespace kg {

struct SubnetworkPorts {
    QList<ProbeRef> inputs;    // outside sources, in the order of their first link
    QList<ProbeRef> outputs;   // member outputs, in the order of their first link
};

SubnetworkPorts subnetworkPorts(const GraphDocument& doc, const QSet<NodeId>& members);

} // namespace kg
