// Maps node type names to their declarations and factories.
//
// Thread: filled and read on the control thread (load time, compile time). The
// NodeTypeInfo pointers it hands out stay valid for the registry's life.
#pragma once

#include "node.h"

#include <QHash>

#include <deque>

namespace kg {

class NodeLibrary;

class NodeRegistry {
public:
    // Refuses (false, *error set) a type with an empty name, a duplicate name, no
    // factory, a type version below 1, a port of an unknown value type, or duplicate
    // port or parameter names.
    bool add(NodeTypeInfo info, QString* error = nullptr);
    // Registers every type of `library`, exactly as for a loaded plugin. Returns false
    // and lists the refused types in *error if any was refused (the others stay).
    bool addLibrary(NodeLibrary& library, QString* error = nullptr);

    const NodeTypeInfo* find(const QString& typeName) const;
    QStringList typeNames() const;   // sorted
    // Which library registered the type ("" for types added directly).
    QString libraryOf(const QString& typeName) const;

private:
    struct Entry {
        NodeTypeInfo info;
        QString library;
    };
    std::deque<Entry> entries_;   // deque: entries never move
    QHash<QString, const NodeTypeInfo*> byName_;   // into entries_ (a snapshot looks up every node's type)
    QString currentLibrary_;
    bool inLibrary_ = false;
    QStringList libraryErrors_;
};

} // namespace kg
