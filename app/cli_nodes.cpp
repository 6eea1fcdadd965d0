// kinegraph-cli nodes: the node types this build (and its plugins) provides.
#include "cli_commands.h"
#include "cli_common.h"

#include <QCommandLineParser>

#include <cstdio>

namespace kg::cli {

int nodesCommand(const QStringList& args)
{
    QCommandLineParser p;
    p.setApplicationDescription("List node types with their ports and parameters.");
    p.addHelpOption();
    p.addOption({"plugins", "Also load node plugins from this folder (repeatable).", "DIR"});
    p.addOption({"verbose", "Show ports and parameters."});
    if (!p.parse(args))
        throw CliError{QStringLiteral("nodes: %1").arg(p.errorText()), 2};
    if (p.isSet("help")) {
        std::fputs(p.helpText().toLocal8Bit().constData(), stdout);
        return 0;
    }
    NodeRegistry registry;
    setUpRegistry(registry, p.values("plugins"));
    auto typeName = [](TypeId id) { return TypeTable::instance().find(id)->name; };
    // Vec3 defaults are lists: shown as "x,y,z", the form --set takes.
    auto defaultText = [](const QVariant& v) {
        if (v.typeId() != QMetaType::QVariantList)
            return v.toString();
        QStringList parts;
        for (const QVariant& x : v.toList())
            parts << x.toString();
        return parts.join(',');
    };
    for (const QString& name : registry.typeNames()) {
        const NodeTypeInfo* t = registry.find(name);
        // A plugin's types say so, with the library and its version (its file under --verbose).
        const NodeLibraryInfo* library = registry.libraryInfoOf(name);
        const bool plugin = library && library->isPlugin();
        const QString mark = plugin ? QStringLiteral("  [plugin %1 %2]").arg(library->name, library->version) : QString();
        std::printf("%-24s %-12s %s%s\n", name.toLocal8Bit().constData(), t->category.toLocal8Bit().constData(),
                    t->description.toLocal8Bit().constData(), mark.toLocal8Bit().constData());
        if (!p.isSet("verbose"))
            continue;
        if (plugin)
            std::printf("    lib %s\n", library->file.toLocal8Bit().constData());
        for (const PortSpec& port : t->inputs)
            std::printf("    in  %-12s %s\n", port.name.toLocal8Bit().constData(), typeName(port.type).toLocal8Bit().constData());
        for (const PortSpec& port : t->outputs)
            std::printf("    out %-12s %s\n", port.name.toLocal8Bit().constData(), typeName(port.type).toLocal8Bit().constData());
        for (const ParamSpec& par : t->params)
            std::printf("    par %-12s %s = %s %s\n", par.name.toLocal8Bit().constData(),
                        paramTypeName(par.type).toLocal8Bit().constData(),
                        defaultText(par.defaultValue).toLocal8Bit().constData(), par.unit.toLocal8Bit().constData());
    }
    return 0;
}

} // namespace kg::cli
