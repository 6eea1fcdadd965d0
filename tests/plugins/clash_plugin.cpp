// A node library whose registration fails: "plugin.clash_ok" is a valid type, but
// "math.muladd" is a built-in type's name, which the registry refuses. The loader must
// refuse the library as a whole (neither type stays) in one line naming the file and
// the refused type.
#include "graph/node_library.h"
#include "graph/node_registry.h"

#include <QObject>

namespace kg::testplugin {
namespace {

class PassNode final : public Node {
public:
    void process(const FrameContext&, const PortIO& io) override { io.output<Scalar>(0) = io.input<Scalar>(0); }
};

NodeTypeInfo passType(const QString& name)
{
    NodeTypeInfo t;
    t.typeName = name;
    t.category = QStringLiteral("Test");
    t.inputs = {PortSpec{QStringLiteral("x"), typeId<Scalar>(), {}}};
    t.outputs = {PortSpec{QStringLiteral("y"), typeId<Scalar>(), {}}};
    t.create = [] { return std::make_unique<PassNode>(); };
    return t;
}

} // namespace

class ClashLibrary final : public QObject, public NodeLibrary {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID KG_NODE_LIBRARY_IID FILE "clash.json")
    Q_INTERFACES(kg::NodeLibrary)

public:
    QString libraryName() const override { return QStringLiteral("kinegraph-test-clash"); }
    int apiVersion() const override { return kNodeApiVersion; }
    void registerNodes(NodeRegistry& registry) override
    {
        registry.add(passType(QStringLiteral("plugin.clash_ok")));
        registry.add(passType(QStringLiteral("math.muladd")));   // a built-in's name: refused
    }
};

} // namespace kg::testplugin

#include "clash_plugin.moc"
