// NodeSpec: a node type declared once -- its ports with their named indices, and its
// parameters, each bound to a member of the node class -- producing the NodeTypeInfo
// the registry takes (factory included). Usable by plugins (header-only on kg_graph).
//
//   class Clock final : public SpecNode<Clock> {
//   public:
//       struct Out { enum { time }; };
//       static NodeSpec<Clock> spec()
//       {
//           return NodeSpec<Clock>("time.clock", "Clock", "Time", "Frame time.")
//               .out<Scalar>(Out::time, "time", "Seconds.")
//               .scalar("speed", &Clock::speed_, 1.0, {}, {}, "Time scale.");
//       }
//       void process(const FrameContext& f, const PortIO& io) override { io.output<Scalar>(Out::time) = f.time * speed_; }
//   private:
//       double speed_ = 1.0;
//   };
//
// Ports and parameters keep their declaration order. A port's index must equal its
// position (the node's In / Out enums list them in order); a misordered index, a
// duplicate parameter or an enum default missing from its list is a declaration
// error: build() returns it, info() logs it and returns the type without a factory,
// so NodeRegistry::add refuses it. A member pointer may be null: the parameter is
// declared but not bound (e.g. the value of an unconnected input, which the
// compiler feeds to the port).
//
// Thread: control thread (registration time). The built factory and the bindings it
// shares are immutable; create() may be called from any control-side thread.
#pragma once

#include "node.h"
#include "spec_node.h"

#include <QtGlobal>

#include <cstddef>
#include <limits>
#include <memory>

namespace kg {

// Int and Scalar parameters: the inclusive range the document enforces.
struct ParamRange {
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
};

template <typename N>
class NodeSpec {
public:
    NodeSpec(const QString& typeName, const QString& displayName, const QString& category, const QString& description)
        : bindings_(std::make_shared<ParamBindings<N>>())
    {
        info_.typeName = typeName;
        info_.displayName = displayName;
        info_.category = category;
        info_.description = description;
    }

    // ---- ports: `index` is the node's named index for the port ----------------
    template <typename T>
    NodeSpec& in(int index, const QString& name, const QString& description = {})
    {
        return port(info_.inputs, "input", index, name, typeId<T>(), description);
    }
    template <typename T>
    NodeSpec& out(int index, const QString& name, const QString& description = {})
    {
        return port(info_.outputs, "output", index, name, typeId<T>(), description);
    }

    // ---- parameters, each bound to a member (or nullptr: declared only) ---------
    NodeSpec& scalar(const QString& name, double N::*member, double def, ParamRange range, const QString& unit,
                     const QString& description)
    {
        ParamSpec& p = param(name, ParamType::Scalar, def, description);
        p.min = range.min;
        p.max = range.max;
        p.unit = unit;
        return bind(member, name, [](const ParamValues& v, const QString& n) { return v.scalar(n); });
    }
    NodeSpec& integer(const QString& name, int N::*member, int def, ParamRange range, const QString& unit,
                      const QString& description)
    {
        ParamSpec& p = param(name, ParamType::Int, def, description);
        p.min = range.min;
        p.max = range.max;
        p.unit = unit;
        return bind(member, name, [](const ParamValues& v, const QString& n) { return int(v.integer(n)); });
    }
    NodeSpec& boolean(const QString& name, bool N::*member, bool def, const QString& description)
    {
        param(name, ParamType::Bool, def, description);
        return bind(member, name, [](const ParamValues& v, const QString& n) { return v.boolean(n); });
    }
    NodeSpec& vec3(const QString& name, Vec3 N::*member, const Vec3& def, const QString& unit, const QString& description)
    {
        return vec3(name, member, def, ParamRange{}, unit, description);
    }
    // `range` bounds each component.
    NodeSpec& vec3(const QString& name, Vec3 N::*member, const Vec3& def, ParamRange range, const QString& unit,
                   const QString& description)
    {
        ParamSpec& p = param(name, ParamType::Vec3, QVariantList{def.x(), def.y(), def.z()}, description);
        p.min = range.min;
        p.max = range.max;
        p.unit = unit;
        return bind(member, name, [](const ParamValues& v, const QString& n) { return v.vec3(n); });
    }
    NodeSpec& string(const QString& name, QString N::*member, const QString& def, const QString& description)
    {
        param(name, ParamType::String, def, description);
        return bind(member, name, [](const ParamValues& v, const QString& n) { return v.string(n); });
    }
    // A String parameter holding a file path (empty by default). The compiler hands
    // configure() the path resolved against the graph file's folder.
    NodeSpec& file(const QString& name, QString N::*member, const QString& description)
    {
        string(name, member, QString(), description);
        info_.params.back().isFilePath = true;
        return *this;
    }
    // The last parameter declared (a file) starts as this shipped file when a node is
    // made in the editor (ParamSpec::shippedFile).
    NodeSpec& shipped(const QString& pathUnderExamples)
    {
        info_.params.back().shippedFile = pathUnderExamples;
        return *this;
    }
    // A String parameter holding a device URI (devices/device_uri.h): the editor
    // offers the devices found beside the text (editorHint kDeviceUriHint).
    NodeSpec& deviceUri(const QString& name, QString N::*member, const QString& def, const QString& description)
    {
        string(name, member, def, description);
        info_.params.back().editorHint = QString::fromLatin1(kDeviceUriHint);
        return *this;
    }
    // An Enum parameter from the node's one list of {enumerator, "name"} pairs.
    template <typename E, std::size_t K>
    NodeSpec& choice(const QString& name, E N::*member, const EnumName<E> (&values)[K], E def,
                     const QString& description)
    {
        std::vector<E> enumerators;
        QStringList names;
        for (const EnumName<E>& v : values) {
            enumerators.push_back(v.value);
            names << QString::fromLatin1(v.name);
        }
        return choice(name, member, names, std::move(enumerators), def, description);
    }
    // An Enum parameter whose names are owned elsewhere (e.g. body::limbNames()):
    // names[i] is E(i).
    template <typename E>
    NodeSpec& choice(const QString& name, E N::*member, const QStringList& names, E def, const QString& description)
    {
        std::vector<E> enumerators;
        for (int i = 0; i < names.size(); ++i)
            enumerators.push_back(E(i));
        return choice(name, member, names, std::move(enumerators), def, description);
    }

    // Parameter layout version and its upgrade hook (NodeTypeInfo::version, ::upgrade).
    NodeSpec& version(int version, decltype(NodeTypeInfo::upgrade) upgrade = {})
    {
        info_.version = version;
        info_.upgrade = std::move(upgrade);
        return *this;
    }

    // The declared type with its factory; false with *error on a declaration error.
    bool build(NodeTypeInfo* out, QString* error) const
    {
        *out = info_;
        if (!error_.isEmpty()) {
            out->create = nullptr;
            if (error)
                *error = QStringLiteral("node type '%1': %2").arg(info_.typeName, error_);
            return false;
        }
        std::shared_ptr<const ParamBindings<N>> bindings = bindings_;
        out->create = [bindings]() -> std::unique_ptr<Node> {
            auto node = std::make_unique<N>();
            node->bindings_ = bindings;
            return node;
        };
        return true;
    }
    // As build(); a declaration error is logged and the type has no factory.
    NodeTypeInfo info() const
    {
        NodeTypeInfo out;
        QString why;
        if (!build(&out, &why))
            qWarning("%s", qPrintable(why));
        return out;
    }

private:
    NodeSpec& port(std::vector<PortSpec>& ports, const char* kind, int index, const QString& name, TypeId type,
                   const QString& description)
    {
        if (index != int(ports.size()))
            fail(QStringLiteral("%1 '%2' has index %3 but is declared at position %4")
                     .arg(QLatin1String(kind), name).arg(index).arg(ports.size()));
        ports.push_back(PortSpec{name, type, description});
        return *this;
    }
    ParamSpec& param(const QString& name, ParamType type, const QVariant& def, const QString& description)
    {
        for (const ParamSpec& p : info_.params)
            if (p.name == name)
                fail(QStringLiteral("duplicate parameter '%1'").arg(name));
        ParamSpec p;
        p.name = name;
        p.type = type;
        p.defaultValue = def;
        p.description = description;
        info_.params.push_back(std::move(p));
        return info_.params.back();
    }
    template <typename M, typename Read>
    NodeSpec& bind(M N::*member, const QString& name, Read read)
    {
        if (member)
            bindings_->add([member, name, read](N& node, const ParamValues& v, QString*) {
                node.*member = read(v, name);
                return true;
            });
        return *this;
    }
    template <typename E>
    NodeSpec& choice(const QString& name, E N::*member, const QStringList& names, std::vector<E> enumerators, E def,
                     const QString& description)
    {
        QString defName;
        for (std::size_t i = 0; i < enumerators.size(); ++i)
            if (enumerators[i] == def)
                defName = names[qsizetype(i)];
        if (defName.isEmpty())
            fail(QStringLiteral("default of parameter '%1' is not in its list").arg(name));
        param(name, ParamType::Enum, defName, description).enumValues = names;
        if (member)
            bindings_->add([member, name, names, enumerators](N& node, const ParamValues& v, QString* error) {
                const qsizetype i = names.indexOf(v.string(name));
                if (i < 0) {
                    if (error)
                        *error = QStringLiteral("%1: '%2' is not one of %3").arg(name, v.string(name), names.join(", "));
                    return false;
                }
                node.*member = enumerators[std::size_t(i)];
                return true;
            });
        return *this;
    }
    void fail(const QString& why)
    {
        if (error_.isEmpty())
            error_ = why;
    }

    NodeTypeInfo info_;
    std::shared_ptr<ParamBindings<N>> bindings_;
    QString error_;   // the first declaration error
};

} // namespace kg
