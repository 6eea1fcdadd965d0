// The built-in node library. It registers through the same NodeLibrary interface a
// plugin implements, so built-in and third-party nodes are one mechanism.
#pragma once

#include "graph/node_library.h"

namespace kg::nodes {

class BuiltinNodeLibrary final : public NodeLibrary {
public:
    QString libraryName() const override { return QStringLiteral("kinegraph-builtin"); }
    int apiVersion() const override { return kNodeApiVersion; }
    void registerNodes(NodeRegistry& registry) override;
};

// Convenience: a registry with the built-in nodes. Control thread.
void registerBuiltinNodes(NodeRegistry& registry);

} // namespace kg::nodes
