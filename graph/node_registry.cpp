#include "node_registry.h"

#include "node_library.h"

#include <QSet>

#include <algorithm>
#include <exception>

namespace kg {

bool NodeRegistry::add(NodeTypeInfo info, QString* error)
{
    auto fail = [&](const QString& why) {
        const QString message = QStringLiteral("node type '%1': %2").arg(info.typeName, why);
        if (error)
            *error = message;
        if (currentLibrary_)
            libraryErrors_ << message;
        return false;
    };
    if (info.typeName.isEmpty())
        return fail(QStringLiteral("empty type name"));
    if (find(info.typeName))
        return fail(QStringLiteral("already registered by '%1'").arg(libraryOf(info.typeName)));
    if (!info.create)
        return fail(QStringLiteral("no factory"));
    if (info.version < 1)
        return fail(QStringLiteral("type version %1: versions start at 1").arg(info.version));
    QSet<QString> names;
    for (const auto* ports : {&info.inputs, &info.outputs}) {
        names.clear();
        for (const PortSpec& p : *ports) {
            if (!TypeTable::instance().find(p.type))
                return fail(QStringLiteral("port '%1' has an unregistered value type").arg(p.name));
            if (p.name.isEmpty() || names.contains(p.name))
                return fail(QStringLiteral("empty or duplicate port name '%1'").arg(p.name));
            names.insert(p.name);
        }
    }
    names.clear();
    for (const ParamSpec& p : info.params) {
        if (p.name.isEmpty() || names.contains(p.name))
            return fail(QStringLiteral("empty or duplicate parameter name '%1'").arg(p.name));
        names.insert(p.name);
        QString why;
        if (!checkParamValue(p, p.defaultValue, &why))
            return fail(QStringLiteral("default of parameter '%1': %2").arg(p.name, why));
    }
    if (info.displayName.isEmpty())
        info.displayName = info.typeName;
    entries_.push_back({std::move(info), currentLibrary_});
    byName_.insert(entries_.back().info.typeName, &entries_.back().info);
    return true;
}

bool NodeRegistry::addLibrary(NodeLibrary& library, QString* error, NodeLibraryInfo origin, Admission admission)
{
    // A library calls add() for each type; refusals are collected while it runs.
    origin.name = library.libraryName();
    libraries_.push_back(std::move(origin));
    currentLibrary_ = &libraries_.back();
    const std::size_t before = entries_.size();
    libraryErrors_.clear();
    try {
        library.registerNodes(*this);
    } catch (const std::exception& e) {
        libraryErrors_ << QStringLiteral("registerNodes threw: %1").arg(QString::fromLocal8Bit(e.what()));
    } catch (...) {
        libraryErrors_ << QStringLiteral("registerNodes threw an exception");
    }
    currentLibrary_ = nullptr;
    if (libraryErrors_.isEmpty())
        return true;
    if (error)
        *error = QStringLiteral("library '%1': %2").arg(library.libraryName(), libraryErrors_.join("; "));
    if (admission == Admission::AllOrNothing) {
        while (entries_.size() > before) {
            byName_.remove(entries_.back().info.typeName);
            entries_.pop_back();
        }
        libraries_.pop_back();
    }
    return false;
}

const NodeTypeInfo* NodeRegistry::find(const QString& typeName) const
{
    return byName_.value(typeName, nullptr);
}

QStringList NodeRegistry::typeNames() const
{
    QStringList out;
    for (const Entry& e : entries_)
        out << e.info.typeName;
    std::sort(out.begin(), out.end());
    return out;
}

const NodeRegistry::Entry* NodeRegistry::entryOf(const QString& typeName) const
{
    for (const Entry& e : entries_)
        if (e.info.typeName == typeName)
            return &e;
    return nullptr;
}

QString NodeRegistry::libraryOf(const QString& typeName) const
{
    const NodeLibraryInfo* library = libraryInfoOf(typeName);
    return library ? library->name : QString();
}

const NodeLibraryInfo* NodeRegistry::libraryInfoOf(const QString& typeName) const
{
    const Entry* e = entryOf(typeName);
    return e ? e->library : nullptr;
}

QList<const NodeLibraryInfo*> NodeRegistry::libraries() const
{
    QList<const NodeLibraryInfo*> out;
    for (const NodeLibraryInfo& l : libraries_)
        out << &l;
    return out;
}

} // namespace kg
