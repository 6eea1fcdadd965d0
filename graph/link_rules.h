// The rules a link must keep, in one place for the two that check them: the document
// before a wire is made (GraphDocument::canConnect, so the canvas can refuse a drop
// and say why) and the compiler on every snapshot (compile::checkLinks; a graph file
// or a plugin's document that broke a rule still does not run). The same checks in
// the same order, each refusal worded once here, naming the ports ("node.port").
//
// The rules, in the order checked: both nodes exist; not one node to itself; both
// types are registered; the output and the input exist; their value types are the
// same; the input has no driver yet; the link makes no cycle.
//
// Thread: any (pure functions of what they are given).
#pragma once

#include "node.h"

#include <QString>
#include <QStringList>

namespace kg {

enum class LinkError {
    None,
    UnknownNode,        // either end is not in the graph
    UnknownNodeType,    // a node whose type is not registered (plugin missing)
    UnknownPort,        // no such output on the source or no such input on the target
    SameNode,
    TypeMismatch,
    InputAlreadyDriven,
    Cycle,
};

// "unknown port", "type mismatch", ...: the rule's name, for error prefixes.
QString linkErrorName(LinkError e);

struct LinkCheck {
    LinkError error = LinkError::None;
    QString message;   // names the nodes and ports; empty when ok
    bool ok() const { return error == LinkError::None; }
};

// One end of a link as the checker sees it: the node's name and type id, its type's
// info (nullptr: not registered) and the port's name.
struct LinkEnd {
    NodeId node = kInvalidNode;
    QString name;
    QString type;
    const NodeTypeInfo* info = nullptr;
    QString port;
    QString describe() const;   // "name.port"
};

// The rules about the two ends alone: not the same node, both types known, the ports
// exist, their types match. On success *fromOutput / *toInput (when given) are the
// port indices.
LinkCheck checkLinkEnds(const LinkEnd& from, const LinkEnd& to, int* fromOutput = nullptr, int* toInput = nullptr);

// The refusals that need the rest of the graph, worded once.
LinkCheck missingNode(const QString& fromPort, const QString& toPort, NodeId missing);
LinkCheck alreadyDriven(const LinkEnd& to, const QString& driver, const QString& newDriver);
LinkCheck wouldMakeCycle(const LinkEnd& from, const LinkEnd& to);   // to already feeds from
// A cycle found in a whole graph (the document refuses the link that would close
// one, so only a graph built elsewhere has it): the nodes on it.
QString cycleThrough(const QStringList& nodes);

} // namespace kg
