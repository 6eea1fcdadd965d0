// NodeSpec and SpecNode (graph/node_spec.h, graph/spec_node.h): the declaration a
// spec produces, parameters bound to members (defaults, set values, enums by name
// from one list), declaration errors at registration, the configured() hook, and
// the state struct's reset / adoption.
#include "graph/node_registry.h"
#include "graph/node_spec.h"

#include <QTest>

using namespace kg;

namespace {

enum class Colour { Red, Green, Blue };
constexpr EnumName<Colour> kColours[] = {{Colour::Red, "red"}, {Colour::Green, "green"}, {Colour::Blue, "blue"}};
enum class Side { Left, Right };

struct Counters {
    int frames = 0;
    double sum = 0.5;
    Vec3 last = Vec3(1, 2, 3);
    std::array<int, 3> history{7, 8, 9};
};

class Probe final : public SpecNode<Probe, Counters> {
public:
    struct In { enum { x, v }; };
    struct Out { enum { y, count }; };
    static NodeSpec<Probe> spec()
    {
        return NodeSpec<Probe>("test.probe", "Probe", "Test", "Every kind of binding.")
            .in<Scalar>(In::x, "x", "An input.")
            .in<Vec3>(In::v, "v")
            .out<Scalar>(Out::y, "y")
            .out<Scalar>(Out::count, "count", "Frames.")
            .scalar("gain", &Probe::gain, 2.0, {0.0, 10.0}, "m", "A scalar.")
            .integer("taps", &Probe::taps, 3, {1, 9}, {}, "An int.")
            .boolean("on", &Probe::on, true, "A bool.")
            .vec3("offset", &Probe::offset, Vec3(1, 0, -1), "m", "A vector.")
            .choice("colour", &Probe::colour, kColours, Colour::Green, "An enum.")
            .choice("side", &Probe::side, QStringList{"left", "right"}, Side::Right, "An enum by index.")
            .string("label", &Probe::label, QStringLiteral("main"), "A string.")
            .file("file", &Probe::path, "A file.")
            .scalar("x", nullptr, 4.0, {}, {}, "x while unconnected (not bound).")
            .version(2, [](int, QVariantMap&, QString*) { return true; });
    }
    void process(const FrameContext&, const PortIO& io) override
    {
        ++state_.frames;
        io.output<Scalar>(Out::y) = io.input<Scalar>(In::x) * gain;
        io.output<Scalar>(Out::count) = state_.frames;
    }
    Counters& state() { return state_; }

    double gain = 0;
    int taps = 0;
    bool on = false;
    Vec3 offset = Vec3::Zero();
    Colour colour = Colour::Red;
    Side side = Side::Left;
    QString label, path;
    double derived = 0;          // set by configured()

private:
    bool configured(QString* error) override
    {
        if (taps == 9) {
            *error = QStringLiteral("taps: 9 is unlucky");
            return false;
        }
        derived = gain * taps;   // sees the bound values
        return true;
    }
};

NodeTypeInfo built(const NodeSpec<Probe>& spec)
{
    NodeTypeInfo t;
    QString why;
    if (!spec.build(&t, &why))
        qWarning("%s", qPrintable(why));
    return t;
}

// The values the compiler would hand configure(): every parameter, defaults first.
ParamValues valuesFor(const NodeTypeInfo& t, const QVariantMap& set = {})
{
    QVariantMap values;
    for (const ParamSpec& p : t.params)
        values[p.name] = checkParamValue(p, set.value(p.name, p.defaultValue), nullptr).value_or(QVariant());
    return ParamValues(values);
}

std::unique_ptr<Probe> make(const NodeTypeInfo& t, const QVariantMap& set, bool* ok = nullptr,
                                  QString* error = nullptr)
{
    std::unique_ptr<Node> n = t.create();
    QString why;
    const bool good = n->configure(valuesFor(t, set), &why);
    if (ok)
        *ok = good;
    if (error)
        *error = why;
    return std::unique_ptr<Probe>(static_cast<Probe*>(n.release()));
}

} // namespace

class TestNodeSpec : public QObject {
    Q_OBJECT

private slots:
    void declaration()
    {
        const NodeTypeInfo t = built(Probe::spec());
        QCOMPARE(t.typeName, QStringLiteral("test.probe"));
        QCOMPARE(t.displayName, QStringLiteral("Probe"));
        QCOMPARE(t.category, QStringLiteral("Test"));
        QVERIFY(t.create);
        QCOMPARE(t.version, 2);
        QVERIFY(t.upgrade);
        QCOMPARE(int(t.inputs.size()), 2);
        QCOMPARE(t.inputs[1].name, QStringLiteral("v"));
        QCOMPARE(t.inputs[1].type, typeId<Vec3>());
        QCOMPARE(t.outputs[1].description, QStringLiteral("Frames."));
        QStringList names;
        for (const ParamSpec& p : t.params)
            names << p.name;
        QCOMPARE(names, QStringList({"gain", "taps", "on", "offset", "colour", "side", "label", "file", "x"}));
        const ParamSpec* gain = t.param("gain");
        QCOMPARE(gain->type, ParamType::Scalar);
        QCOMPARE(gain->defaultValue, QVariant(2.0));
        QCOMPARE(gain->min, 0.0);
        QCOMPARE(gain->max, 10.0);
        QCOMPARE(gain->unit, QStringLiteral("m"));
        QCOMPARE(gain->description, QStringLiteral("A scalar."));
        QCOMPARE(t.param("taps")->defaultValue, QVariant(3));
        QCOMPARE(t.param("on")->defaultValue, QVariant(true));
        QCOMPARE(t.param("offset")->defaultValue, QVariant(QVariantList{1.0, 0.0, -1.0}));
        QCOMPARE(t.param("colour")->enumValues, QStringList({"red", "green", "blue"}));
        QCOMPARE(t.param("colour")->defaultValue, QVariant(QStringLiteral("green")));
        QCOMPARE(t.param("side")->defaultValue, QVariant(QStringLiteral("right")));
        QCOMPARE(t.param("label")->defaultValue, QVariant(QStringLiteral("main")));
        QVERIFY(t.param("file")->isFilePath);
        QVERIFY(!t.param("label")->isFilePath);
        QCOMPARE(t.param("file")->defaultValue, QVariant(QString()));
        NodeRegistry r;
        QString why;
        QVERIFY2(r.add(t, &why), qPrintable(why));
    }

    void bindingsFillDefaults()
    {
        bool ok = false;
        auto n = make(built(Probe::spec()), {}, &ok);
        QVERIFY(ok);
        QCOMPARE(n->gain, 2.0);
        QCOMPARE(n->taps, 3);
        QCOMPARE(n->on, true);
        QCOMPARE(n->offset, Vec3(1, 0, -1));
        QCOMPARE(n->colour, Colour::Green);
        QCOMPARE(n->side, Side::Right);
        QCOMPARE(n->label, QStringLiteral("main"));
        QCOMPARE(n->path, QString());
        QCOMPARE(n->derived, 6.0);   // configured() ran after the bindings
    }

    void bindingsFillSetValues()
    {
        bool ok = false;
        auto n = make(built(Probe::spec()),
                            {{"gain", 0.25}, {"taps", 8}, {"on", false}, {"offset", "3,4,5"}, {"colour", "blue"},
                             {"side", "left"}, {"label", "aux"}, {"file", "/tmp/a.json"}},
                            &ok);
        QVERIFY(ok);
        QCOMPARE(n->gain, 0.25);
        QCOMPARE(n->taps, 8);
        QCOMPARE(n->on, false);
        QCOMPARE(n->offset, Vec3(3, 4, 5));
        QCOMPARE(n->colour, Colour::Blue);
        QCOMPARE(n->side, Side::Left);
        QCOMPARE(n->label, QStringLiteral("aux"));
        QCOMPARE(n->path, QStringLiteral("/tmp/a.json"));
        QCOMPARE(n->derived, 2.0);
    }

    void enumByNameFromTheOneList()
    {
        const NodeTypeInfo t = built(Probe::spec());
        for (const EnumName<Colour>& c : kColours) {
            bool ok = false;
            auto n = make(t, {{"colour", c.name}}, &ok);
            QVERIFY(ok);
            QCOMPARE(n->colour, c.value);
        }
        // A name outside the list (only a hand-made ParamValues can carry one).
        QVariantMap values = valuesFor(t).map();
        values["colour"] = "purple";
        std::unique_ptr<Node> n = t.create();
        QString why;
        QVERIFY(!n->configure(ParamValues(values), &why));
        QVERIFY2(why.startsWith("colour: 'purple'"), qPrintable(why));
    }

    void configuredHookFails()
    {
        bool ok = true;
        QString why;
        make(built(Probe::spec()), {{"taps", 9}}, &ok, &why);
        QVERIFY(!ok);
        QCOMPARE(why, QStringLiteral("taps: 9 is unlucky"));
    }

    void misorderedPortIndexIsRefused()
    {
        NodeSpec<Probe> inputs("test.bad_in", "Bad", "Test", "");
        inputs.in<Scalar>(Probe::In::v, "v").in<Scalar>(Probe::In::x, "x");
        NodeTypeInfo t;
        QString why;
        QVERIFY(!inputs.build(&t, &why));
        QCOMPARE(why, QStringLiteral("node type 'test.bad_in': input 'v' has index 1 but is declared at position 0"));
        QVERIFY(!t.create);

        NodeSpec<Probe> outputs("test.bad_out", "Bad", "Test", "");
        outputs.out<Scalar>(Probe::Out::y, "y").out<Scalar>(Probe::Out::y, "again");
        QVERIFY(!outputs.build(&t, &why));
        QVERIFY2(why.contains("output 'again' has index 0 but is declared at position 1"), qPrintable(why));

        // What a library registers: info() gives the type without a factory, refused.
        NodeRegistry r;
        QTest::ignoreMessage(QtWarningMsg, QRegularExpression("test.bad_out"));
        QVERIFY(!r.add(outputs.info()));
        QVERIFY(!r.find("test.bad_out"));
    }

    void duplicateParameterIsRefused()
    {
        NodeSpec<Probe> s("test.dup", "Dup", "Test", "");
        s.scalar("gain", &Probe::gain, 1.0, {}, {}, "").integer("gain", &Probe::taps, 1, {}, {}, "");
        NodeTypeInfo t;
        QString why;
        QVERIFY(!s.build(&t, &why));
        QCOMPARE(why, QStringLiteral("node type 'test.dup': duplicate parameter 'gain'"));
    }

    void enumDefaultOutsideTheListIsRefused()
    {
        NodeSpec<Probe> s("test.enum", "Enum", "Test", "");
        s.choice("side", &Probe::side, QStringList{"left"}, Side::Right, "");
        NodeTypeInfo t;
        QString why;
        QVERIFY(!s.build(&t, &why));
        QVERIFY2(why.contains("default of parameter 'side'"), qPrintable(why));
    }

    void stateResetAndAdoptCopyEverything()
    {
        const NodeTypeInfo t = built(Probe::spec());
        auto a = make(t, {});
        auto b = make(t, {});
        a->state() = Counters{42, -3.25, Vec3(-1, -2, -3), {1, 2, 3}};
        b->adoptState(*a);
        QCOMPARE(b->state().frames, 42);
        QCOMPARE(b->state().sum, -3.25);
        QCOMPARE(b->state().last, Vec3(-1, -2, -3));
        QCOMPARE(b->state().history, (std::array<int, 3>{1, 2, 3}));
        b->reset();
        const Counters fresh;
        QCOMPARE(b->state().frames, fresh.frames);
        QCOMPARE(b->state().sum, fresh.sum);
        QCOMPARE(b->state().last, fresh.last);
        QCOMPARE(b->state().history, fresh.history);
    }

    void instancesShareNoMutableState()
    {
        const NodeTypeInfo t = built(Probe::spec());
        auto a = make(t, {{"gain", 5.0}});
        auto b = make(t, {});
        QCOMPARE(a->gain, 5.0);
        QCOMPARE(b->gain, 2.0);
    }
};

QTEST_GUILESS_MAIN(TestNodeSpec)
#include "tst_node_spec.moc"
