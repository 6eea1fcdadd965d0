#include "plugin_loader.h"

#include "node_library.h"
#include "node_registry.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonObject>
#include <QLibrary>
#include <QPluginLoader>

namespace kg {

namespace {

// Qt's and libdl's reasons may span lines; a refusal is one line.
QString oneLine(QString text)
{
    text.replace(QLatin1Char('\n'), QLatin1Char(' '));
    return text.simplified();
}

} // namespace

PluginLoadResult loadNodePlugin(const QString& path, NodeRegistry& registry)
{
    PluginLoadResult result;
    result.file = QFileInfo(path).absoluteFilePath();
    auto refuse = [&](const QString& why) {
        result.error = QStringLiteral("%1: %2").arg(result.file, oneLine(why));
        return result;
    };
    QPluginLoader loader(result.file);
    const QJsonObject meta = loader.metaData();
    if (meta.isEmpty())
        return refuse(QStringLiteral("not a Kinegraph node library: no Qt plugin entry point or metadata (%1); refused")
                          .arg(loader.errorString()));
    if (meta.value("IID").toString() != QLatin1String(KG_NODE_LIBRARY_IID))
        return refuse(QStringLiteral("plugin interface is '%1', expected '%2'; refused")
                          .arg(meta.value("IID").toString(), QLatin1String(KG_NODE_LIBRARY_IID)));
    const QJsonObject own = meta.value("MetaData").toObject();
    const QJsonValue api = own.value("apiVersion");
    if (!api.isDouble() || api.toDouble() != double(api.toInt()))
        return refuse(QStringLiteral("plugin metadata has no integer apiVersion (this Kinegraph provides node API version %1); refused")
                          .arg(kNodeApiVersion));
    if (api.toInt() != kNodeApiVersion)
        return refuse(QStringLiteral("built for node API version %1, this Kinegraph provides version %2; refused (rebuild the plugin against this SDK)")
                          .arg(api.toInt())
                          .arg(kNodeApiVersion));
    const QJsonValue version = own.value("version");
    if (!version.isString() || version.toString().trimmed().isEmpty())
        return refuse(QStringLiteral("plugin metadata has no \"version\" string (the library's own version, e.g. \"1.0.0\"); refused"));
    result.version = version.toString();
    QObject* root = loader.instance();
    if (!root)
        return refuse(QStringLiteral("cannot load: %1; refused").arg(loader.errorString()));
    auto* library = qobject_cast<NodeLibrary*>(root);
    if (!library)
        return refuse(QStringLiteral("root object does not implement kg::NodeLibrary; refused"));
    if (library->apiVersion() != kNodeApiVersion)
        return refuse(QStringLiteral("library reports node API version %1 but its metadata says %2 (this Kinegraph provides %3); refused")
                          .arg(library->apiVersion())
                          .arg(api.toInt())
                          .arg(kNodeApiVersion));
    result.libraryName = library->libraryName();
    QString why;
    const NodeLibraryInfo origin{QString(), result.version, result.file};
    if (!registry.addLibrary(*library, &why, origin, NodeRegistry::Admission::AllOrNothing))
        return refuse(QStringLiteral("registration failed, none of its types loaded: %1").arg(why));
    result.ok = true;
    return result;
}

QList<PluginLoadResult> loadNodePluginsFrom(const QString& dir, NodeRegistry& registry)
{
    QList<PluginLoadResult> results;
    const QDir d(dir);
    if (!d.exists()) {
        PluginLoadResult missing;
        missing.file = QFileInfo(dir).absoluteFilePath();
        missing.error = QStringLiteral("%1: no such plugin folder").arg(missing.file);
        return {missing};
    }
    for (const QString& name : d.entryList(QDir::Files, QDir::Name)) {
        const QString path = d.absoluteFilePath(name);
        if (QLibrary::isLibrary(path))
            results << loadNodePlugin(path, registry);
    }
    return results;
}

} // namespace kg
