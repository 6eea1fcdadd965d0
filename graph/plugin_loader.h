// Loads node libraries from shared objects with QPluginLoader.
//
// A plugin is refused as a whole, in one line naming its file and the reason, when:
// it is not a Qt plugin (no entry point or metadata); its interface is not
// KG_NODE_LIBRARY_IID; its metadata has no integer "apiVersion" or no "version"
// string; it was built for another node API (both versions named; refused from the
// metadata, before any of its code runs); it cannot be loaded (a missing symbol or
// library); or any of its types is refused by the registry or registerNodes throws
// (then none of its types stay: NodeRegistry::Admission::AllOrNothing).
//
// Thread: control thread. A loaded library stays loaded for the life of the process
// (the registry holds its factories, the type table its value types).
#pragma once

#include <QString>
#include <QStringList>

namespace kg {

class NodeRegistry;

struct PluginLoadResult {
    bool ok = false;
    QString file;          // absolute path of the shared object tried
    QString libraryName;   // set once the library's code ran
    QString version;       // the metadata's "version", once read
    QString error;         // one line: the file, the reason (e.g. both API versions)
};

PluginLoadResult loadNodePlugin(const QString& path, NodeRegistry& registry);

// Loads every shared object in `dir` (by name); returns one result per file tried,
// and one refusal naming the folder when it does not exist.
QList<PluginLoadResult> loadNodePluginsFrom(const QString& dir, NodeRegistry& registry);

} // namespace kg
