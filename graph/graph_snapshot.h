// What a compile reads: a typed, self-contained copy of everything that shapes a
// plan, taken from the document on the control thread and compiled anywhere (the
// compile worker thread, or the caller's thread).
//
// It is also the change signature: two snapshots describe the same plan when
// samePlanAs() says so, comparing field by field (node ids, types, parameter values,
// links, taps, rate, sport, the folder file parameters resolve against; not names, not
// layout). Copies are cheap: parameter maps are Qt's implicitly shared maps, so a
// snapshot of a 1000-node graph copies no parameter value and an unchanged node
// compares by pointer.
// Thread: taken on the document's thread; afterwards immutable, readable anywhere.
#pragma once

#include "node.h"
#include "probe.h"

#include <QVariantMap>

#include <memory>
#include <vector>

namespace kg {

class GraphDocument;
class ProbeSet;

struct NodeSnapshot {
    NodeId id = kInvalidNode;
    QString type;
    QString name;                               // for messages only: not part of the signature
    const NodeTypeInfo* typeInfo = nullptr;     // nullptr: type not registered
    QVariantMap params;                         // values set by the user (absent = default)
    bool bypassed = false;                      // runs no instance: outputs pass through (compile_steps.h)

    // Same id, type and parameter values: the same configured instance.
    bool sameInstanceAs(const NodeSnapshot& o) const
    {
        return id == o.id && typeInfo == o.typeInfo && type == o.type && params == o.params;
    }
    bool samePlanAs(const NodeSnapshot& o) const { return bypassed == o.bypassed && sameInstanceAs(o); }
};

// A link as the document holds it (node id + port name at each end); the compiler
// resolves the names to port indices and reports what does not resolve.
struct LinkSnapshot {
    NodeId fromNode = kInvalidNode;
    QString fromPort;
    NodeId toNode = kInvalidNode;
    QString toPort;
    bool operator==(const LinkSnapshot& o) const
    {
        return fromNode == o.fromNode && toNode == o.toNode && fromPort == o.fromPort && toPort == o.toPort;
    }
};

struct TapSnapshot {
    NodeId node = kInvalidNode;
    QString port;
    std::shared_ptr<ProbeRing> ring;
    bool operator==(const TapSnapshot& o) const { return node == o.node && ring == o.ring && port == o.port; }
};

struct GraphSnapshot {
    std::vector<NodeSnapshot> nodes;   // ascending id
    // In the document's order (which decides which of two drivers of one input an
    // error names first); the same links in another order compare as a change,
    // which costs a recompile of an identical plan, never a wrong one.
    std::vector<LinkSnapshot> links;
    std::vector<TapSnapshot> taps;     // in the order the probes were added
    double rate = 60.0;
    QString baseDirectory;             // file parameters resolve against it
    QString sport;                     // what the graph declares it is for (graph_context.h); empty: none

    // Control thread: reads the document (and the probe set, which may be null).
    static GraphSnapshot of(const GraphDocument& doc, const ProbeSet* probes, const PrepareContext& prepare);

    bool samePlanAs(const GraphSnapshot& o) const;
    const NodeSnapshot* node(NodeId id) const;   // binary search; nullptr if absent
    QString describePort(NodeId id, const QString& port) const;   // "name.port" (or "#id.port")
};

} // namespace kg
