// The node registry every front end uses: the built-in nodes, then every node plugin
// found in $KINEGRAPH_PLUGIN_PATH (colon-separated folders), then in `extraDirs`
// (kinegraph-cli's and the editor's --plugins), in that order, each folder's files by
// name. A refused plugin is left out and the program goes on: each refusal is one line
// (graph/plugin_loader.h) that the caller shows (stderr, the editor's log).
//
// Thread: control thread, before any document uses the registry.
#pragma once

#include "graph/plugin_loader.h"

#include <QStringList>

namespace kg {
class NodeRegistry;
}

namespace kg::runs {

// The folders searched, in order: $KINEGRAPH_PLUGIN_PATH's, then `extraDirs`.
QStringList nodePluginFolders(const QStringList& extraDirs);

// Registers the built-in nodes and loads the plugins; one result per plugin file
// tried (and per folder that does not exist).
QList<PluginLoadResult> setUpNodeRegistry(NodeRegistry& registry, const QStringList& extraDirs);

// "loaded plugin LIBRARY VERSION (FILE)" or the refusal, one line.
QString describe(const PluginLoadResult& result);

} // namespace kg::runs
