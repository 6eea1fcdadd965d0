#include "port_unit.h"

namespace kg::ui {

QString unitFromDescription(const QString& description)
{
    const QString d = description.trimmed().toLower();
    if (d.isEmpty())
        return {};
    struct Rule {
        const char* text;
        const char* unit;
    };
    // In order: a longer phrase before the word it contains ("degrees per second"
    // before "degree", "(hz)" before "second", "m/s^2" before "m/s" before "metre").
    static const Rule rules[] = {
        {"m/s^2", "m/s\u00b2"},
        {"m/s", "m/s"},
        {"degrees per second", "deg/s"},
        {"degree", "deg"},
        {"(hz)", "Hz"},
        {"per second", "Hz"},
        {"second", "s"},
        {"metre", "m"},
        {"meter", "m"},
    };
    for (const Rule& r : rules)
        if (d.contains(QLatin1String(r.text)))
            return QString::fromUtf8(r.unit);
    if (d.startsWith(QLatin1String("1 ")))
        return kOnOff;
    if (d.contains(QLatin1String("joint count")))
        return QStringLiteral("joints");
    if (d.contains(QLatin1String("frame")))
        return QStringLiteral("frames");
    return {};
}

QString outputUnit(const NodeTypeInfo& type, int output)
{
    if (output < 0 || output >= int(type.outputs.size()))
        return {};
    const TypeId valueType = type.outputs[size_t(output)].type;
    for (int i = output; i >= 0; --i) {
        const PortSpec& p = type.outputs[size_t(i)];
        if (p.type != valueType)
            break;   // the run of siblings ends at a port of another type
        if (!p.description.trimmed().isEmpty())
            return unitFromDescription(p.description);
    }
    return {};
}

} // namespace kg::ui
