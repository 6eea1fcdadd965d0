#include "link_rules.h"

#include "io/bounded_file.h"
#include "value_types.h"

namespace kg {

QString linkErrorName(LinkError e)
{
    switch (e) {
    case LinkError::None: return QStringLiteral("ok");
    case LinkError::UnknownNode: return QStringLiteral("unknown node");
    case LinkError::UnknownNodeType: return QStringLiteral("unknown node type");
    case LinkError::UnknownPort: return QStringLiteral("unknown port");
    case LinkError::SameNode: return QStringLiteral("same node");
    case LinkError::TypeMismatch: return QStringLiteral("type mismatch");
    case LinkError::InputAlreadyDriven: return QStringLiteral("input already driven");
    case LinkError::Cycle: return QStringLiteral("cycle");
    }
    return QStringLiteral("?");
}

QString LinkEnd::describe() const { return QStringLiteral("%1.%2").arg(name, io::quoteInput(port)); }

LinkCheck checkLinkEnds(const LinkEnd& from, const LinkEnd& to, int* fromOutput, int* toInput)
{
    auto fail = [](LinkError e, QString msg) { return LinkCheck{e, std::move(msg)}; };
    if (from.node == to.node)
        return fail(LinkError::SameNode, QStringLiteral("cannot connect %1 to itself").arg(from.name));
    if (!from.info || !to.info) {
        const LinkEnd& bad = !from.info ? from : to;
        return fail(LinkError::UnknownNodeType,
                    QStringLiteral("%1 has unknown type '%2' (is its plugin loaded?)").arg(bad.name, io::quoteInput(bad.type)));
    }
    const int out = from.info->outputIndex(from.port);
    if (out < 0)
        return fail(LinkError::UnknownPort, QStringLiteral("%1: no such output on %2 (%3)").arg(from.describe(), from.name, from.type));
    const int in = to.info->inputIndex(to.port);
    if (in < 0)
        return fail(LinkError::UnknownPort, QStringLiteral("%1: no such input on %2 (%3)").arg(to.describe(), to.name, to.type));
    const TypeId a = from.info->outputs[size_t(out)].type;
    const TypeId b = to.info->inputs[size_t(in)].type;
    if (a != b) {
        const TypeInfo* ai = TypeTable::instance().find(a);
        const TypeInfo* bi = TypeTable::instance().find(b);
        return fail(LinkError::TypeMismatch, QStringLiteral("%1 takes %2, but %3 is %4")
                                                 .arg(to.describe(), bi ? bi->name : QStringLiteral("?"), from.describe(),
                                                      ai ? ai->name : QStringLiteral("?")));
    }
    if (fromOutput)
        *fromOutput = out;
    if (toInput)
        *toInput = in;
    return {};
}

LinkCheck missingNode(const QString& fromPort, const QString& toPort, NodeId missing)
{
    return {LinkError::UnknownNode, QStringLiteral("link %1 -> %2: node %3 does not exist").arg(fromPort, toPort).arg(missing)};
}

LinkCheck alreadyDriven(const LinkEnd& to, const QString& driver, const QString& newDriver)
{
    return {LinkError::InputAlreadyDriven,
            QStringLiteral("%1 is already driven by %2 (not also by %3)").arg(to.describe(), driver, newDriver)};
}

LinkCheck wouldMakeCycle(const LinkEnd& from, const LinkEnd& to)
{
    return {LinkError::Cycle, QStringLiteral("connecting %1 to %2 would make a cycle (%3 already feeds %4)")
                                  .arg(from.describe(), to.describe(), to.name, from.name)};
}

QString cycleThrough(const QStringList& nodes) { return QStringLiteral("cycle through %1").arg(nodes.join(", ")); }

} // namespace kg
