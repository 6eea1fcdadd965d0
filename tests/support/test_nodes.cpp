#include "test_nodes.h"

#include "nodes/builtin_library.h"
#include "tests/support/type_builders.h"

#include <QTest>

namespace kg::test {
namespace {

class CounterNode final : public Node {
public:
    bool configure(const ParamValues& p, QString*) override
    {
        step_ = p.scalar("step");
        return true;
    }
    void reset() override { count_ = 0; }
    void adoptState(Node& previous) override { count_ = static_cast<CounterNode&>(previous).count_; }
    void process(const FrameContext& f, const PortIO& io) override
    {
        count_ += step_;
        io.output<Scalar>(0) = count_;
        io.output<Scalar>(1) = double(f.frame);
        io.output<Scalar>(2) = f.time;
    }

private:
    double step_ = 1.0;
    double count_ = 0.0;
};

class SinkNode final : public Node {
public:
    void process(const FrameContext&, const PortIO& io) override { last_ = io.input<Scalar>(0); }
    double last_ = 0.0;
};

class BurnNode final : public Node {
public:
    bool configure(const ParamValues& p, QString*) override
    {
        iterations_ = int(p.integer("iterations"));
        return true;
    }
    void process(const FrameContext&, const PortIO& io) override
    {
        double x = io.input<Scalar>(0);
        double acc = x;
        for (int i = 0; i < iterations_; ++i)
            acc = acc * 0.999999 + 1e-9;
        io.output<Scalar>(0) = x + (acc - acc);   // y = x, but the loop is not dead
    }

private:
    int iterations_ = 100;
};

class GainNode final : public Node {
public:
    bool configure(const ParamValues& p, QString*) override
    {
        gain_ = p.scalar("gain");
        bias_ = p.scalar("bias");
        return true;
    }
    void process(const FrameContext&, const PortIO& io) override
    {
        io.output<Scalar>(0) = io.input<Scalar>(0) * gain_ + bias_;
    }

private:
    double gain_ = 1.0;
    double bias_ = 0.0;
};

// test.gain version 1 had "percent" (gain in percent); version 2 has "gain" (a ratio).
bool upgradeGain(int fromVersion, QVariantMap& params, QString* error)
{
    if (fromVersion != 1) {
        *error = QStringLiteral("no upgrade from version %1").arg(fromVersion);
        return false;
    }
    if (!params.contains("percent"))
        return true;
    bool ok = false;
    const double percent = params.take("percent").toDouble(&ok);
    if (!ok) {
        *error = QStringLiteral("percent: expected a number");
        return false;
    }
    params["gain"] = percent / 100.0;
    return true;
}

} // namespace

void registerVersionedTestNodes(NodeRegistry& registry)
{
    using namespace kg::test;
    NodeTypeInfo gain;
    gain.typeName = "test.gain";
    gain.category = "Test";
    gain.inputs = {port("x", typeId<Scalar>())};
    gain.outputs = {port("y", typeId<Scalar>())};
    gain.params = {unboundedScalarParam("gain", 1.0, {}, "y = x * gain + bias."),
                   unboundedScalarParam("bias", 0.0, {}, "Added after the gain.")};
    gain.create = factory<GainNode>();
    gain.version = 2;
    gain.upgrade = upgradeGain;
    QString why;
    if (!registry.add(gain, &why))
        qWarning("%s", qPrintable(why));
}

void registerTestNodes(NodeRegistry& registry)
{
    using namespace kg::test;
    nodes::registerBuiltinNodes(registry);
    NodeTypeInfo counter;
    counter.typeName = "test.counter";
    counter.category = "Test";
    counter.outputs = {port("count", typeId<Scalar>()), port("frame", typeId<Scalar>()), port("time", typeId<Scalar>())};
    counter.params = {unboundedScalarParam("step", 1.0, {}, "Added per frame.")};
    counter.create = factory<CounterNode>();
    QString why;
    if (!registry.add(counter, &why))
        qWarning("%s", qPrintable(why));

    NodeTypeInfo sink;
    sink.typeName = "test.sink";
    sink.category = "Test";
    sink.inputs = {port("x", typeId<Scalar>())};
    sink.create = factory<SinkNode>();
    registry.add(sink);

    NodeTypeInfo burn;
    burn.typeName = "test.burn";
    burn.category = "Test";
    burn.inputs = {port("x", typeId<Scalar>())};
    burn.outputs = {port("y", typeId<Scalar>())};
    ParamSpec it;
    it.name = "iterations";
    it.type = ParamType::Int;
    it.defaultValue = 100;
    it.min = 0;
    it.max = 1e7;
    burn.params = {it};
    burn.create = factory<BurnNode>();
    registry.add(burn);
}

bool buildGraph(GraphDocument& doc, const QString& nodes, const QStringList& links)
{
    for (const QString& item : nodes.split(' ', Qt::SkipEmptyParts)) {
        const QStringList kv = item.split('=');
        QString why;
        if (kv.size() != 2 || doc.addNode(kv[1], kv[0], &why) == kInvalidNode) {
            qWarning("buildGraph: bad node '%s': %s", qPrintable(item), qPrintable(why));
            return false;
        }
    }
    for (const QString& l : links) {
        const QStringList ends = l.split("->");
        if (ends.size() != 2) {
            qWarning("buildGraph: bad link '%s'", qPrintable(l));
            return false;
        }
        const QStringList a = ends[0].split('.'), b = ends[1].split('.');
        if (a.size() != 2 || b.size() != 2) {
            qWarning("buildGraph: bad link '%s'", qPrintable(l));
            return false;
        }
        const LinkCheck c = doc.connectPorts({doc.findNode(a[0]), a[1], doc.findNode(b[0]), b[1]});
        if (!c.ok()) {
            qWarning("buildGraph: link '%s' refused: %s", qPrintable(l), qPrintable(c.message));
            return false;
        }
    }
    return true;
}

std::unique_ptr<Plan> compileOrFail(const GraphDocument& doc, const ProbeSet* probes, double rate)
{
    Compiler compiler;
    CompileResult r = compiler.compile(doc, probes, PrepareContext{rate});
    if (!r.ok())
        qWarning("compile failed: %s", qPrintable(r.errorText()));
    return std::move(r.plan);
}

} // namespace kg::test
