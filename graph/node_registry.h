// Maps node type names to their declarations and factories, and knows which library
// (built in, or a plugin's file and version) declared each.
//
// Thread: filled and read on the control thread (load time, compile time). The
// NodeTypeInfo and NodeLibraryInfo pointers it hands out stay valid for the
// registry's life.
#pragma once

#include "node.h"

#include <QHash>

#include <deque>

namespace kg {

class NodeLibrary;

// Where a library came from. `file` is empty for a library linked into the program
// (the built-in one); for a plugin it is the shared object's absolute path and
// `version` the "version" of its metadata.
struct NodeLibraryInfo {
    QString name;      // NodeLibrary::libraryName()
    QString version;
    QString file;
    bool isPlugin() const { return !file.isEmpty(); }
};

class NodeRegistry {
public:
    // How addLibrary treats a library with a refused type.
    enum class Admission {
        KeepGoodTypes,   // the others stay (a linked-in library: the program must go on)
        AllOrNothing,    // none of its types stay (a plugin: refused as a whole)
    };

    // Refuses (false, *error set) a type with an empty name, a duplicate name, no
    // factory, a type version below 1, a port of an unknown value type, or duplicate
    // port or parameter names.
    bool add(NodeTypeInfo info, QString* error = nullptr);
    // Registers every type of `library`, exactly as for a loaded plugin. Returns false
    // and lists the refused types in *error if any was refused; which types stay then
    // is `admission`'s. `origin`'s name is replaced by library.libraryName().
    bool addLibrary(NodeLibrary& library, QString* error = nullptr, NodeLibraryInfo origin = {},
                    Admission admission = Admission::KeepGoodTypes);

    const NodeTypeInfo* find(const QString& typeName) const;
    QStringList typeNames() const;   // sorted
    // Which library registered the type ("" for types added directly).
    QString libraryOf(const QString& typeName) const;
    // The library that registered the type; nullptr for types added directly.
    const NodeLibraryInfo* libraryInfoOf(const QString& typeName) const;
    // Every library added, in the order added.
    QList<const NodeLibraryInfo*> libraries() const;

private:
    struct Entry {
        NodeTypeInfo info;
        const NodeLibraryInfo* library = nullptr;   // into libraries_
    };
    const Entry* entryOf(const QString& typeName) const;

    std::deque<Entry> entries_;   // deque: entries never move
    std::deque<NodeLibraryInfo> libraries_;
    QHash<QString, const NodeTypeInfo*> byName_;   // into entries_ (a snapshot looks up every node's type)
    const NodeLibraryInfo* currentLibrary_ = nullptr;
    QStringList libraryErrors_;
};

} // namespace kg
