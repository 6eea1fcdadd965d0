// Graph look-ups and edits for kinegraph-cli's commands that rewire a loaded graph
// (run --bvh-out, eval). Every failure throws RunError with one line naming the
// graph file and the node or port. Control (main) thread.
#pragma once

#include "graph/graph_document.h"

#include <optional>
#include <utility>

namespace kg::runs {

class GraphEditor {
public:
    GraphEditor(GraphDocument& doc, const QString& graphPath) : doc_(doc), path_(graphPath) {}

    GraphDocument& doc() { return doc_; }
    const GraphDocument& doc() const { return doc_; }
    const QString& path() const { return path_; }

    QList<NodeId> nodesOfType(const QString& type) const;
    // The node named `name` (which must be of `type`), or the graph's only node of
    // `type`; `option` names the command-line option that picks one, for the message.
    NodeId single(const QString& type, const QString& name = {}, const QString& option = {}) const;
    QString name(NodeId id) const;
    QVariant param(NodeId id, const QString& param) const { return doc_.paramValue(id, param); }

    // The link into `port` of `node`, if it is connected.
    std::optional<Link> driver(NodeId node, const QString& port) const;
    void setParam(NodeId id, const QString& param, const QVariant& value);
    NodeId add(const QString& type, const QString& name);
    // Replaces whatever drives `toPort` by fromNode.fromPort.
    void connect(NodeId fromNode, const QString& fromPort, NodeId toNode, const QString& toPort);
    void disconnect(NodeId node, const QString& port);
    // --set NODE.PARAM=VALUE overrides.
    void applySets(const QStringList& sets);

private:
    GraphDocument& doc_;
    QString path_;
};

// Splits "node.rest" at the first '.'; throws RunError naming `what` ("--set
// NODE.PARAM=VALUE") when it is not of that form.
std::pair<QString, QString> splitDotted(const QString& text, const QString& what);

} // namespace kg::runs
