// Builders for NodeTypeInfo filled by hand, for the tests and benches that need a
// type NodeSpec would not build (a refused declaration, an unbound parameter) or a
// plain Node without SpecNode. The product declares every node with NodeSpec
// (graph/node_spec.h); this is not a second way for it. Control thread only.
#pragma once

#include "graph/node.h"

#include <functional>
#include <limits>
#include <memory>

namespace kg::test {

inline PortSpec port(const QString& name, TypeId type, const QString& description = {})
{
    return PortSpec{name, type, description};
}

inline ParamSpec scalarParam(const QString& name, double def, double min, double max, const QString& unit,
                             const QString& description)
{
    ParamSpec p;
    p.name = name;
    p.type = ParamType::Scalar;
    p.defaultValue = def;
    p.min = min;
    p.max = max;
    p.unit = unit;
    p.description = description;
    return p;
}

inline ParamSpec unboundedScalarParam(const QString& name, double def, const QString& unit, const QString& description)
{
    return scalarParam(name, def, -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                       unit, description);
}

inline ParamSpec enumParam(const QString& name, const QStringList& values, const QString& def, const QString& description)
{
    ParamSpec p;
    p.name = name;
    p.type = ParamType::Enum;
    p.enumValues = values;
    p.defaultValue = def;
    p.description = description;
    return p;
}

inline ParamSpec vec3Param(const QString& name, const Vec3& def, const QString& unit, const QString& description)
{
    ParamSpec p;
    p.name = name;
    p.type = ParamType::Vec3;
    p.defaultValue = QVariantList{def.x(), def.y(), def.z()};
    p.unit = unit;
    p.description = description;
    return p;
}

template <typename N>
std::function<std::unique_ptr<Node>()> factory()
{
    return [] { return std::make_unique<N>(); };
}

} // namespace kg::test
