// The inspector (ui/inspector): typed editors generated from each node type's
// ParamSpecs, every edit a document command with the undo steps its header promises
// (a typed value, a key step, a combo or check box edit: one step each; a slider
// drag: one step), refusals shown inline with the document left as it was, the
// document's own changes shown without an edit going back, file picks stored
// relative to the graph's folder, unknown types read-only, run-time problems from
// the runtime, and an edit reaching a running graph's probe. The device picker has its
// own suite (tst_ui_device_picker).
#include "graph/graph_file.h"
#include "graph/graph_runtime.h"
#include "tests/support/type_builders.h"
#include "support/inspector_parts.h"
#include "support/test_nodes.h"
#include "ui/inspector/file_paths.h"
#include "ui/inspector/inspector.h"
#include "ui/inspector/param_editors.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QStyleOptionSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <QWheelEvent>

#include <cmath>
#include <memory>

using namespace kg;
using namespace kg::ui;
using kg::test::part;

namespace {

// A type with one parameter of every kind, in a known order.
class EveryNode final : public Node {
public:
    void process(const FrameContext&, const PortIO&) override {}
};

NodeTypeInfo everyType()
{
    using namespace kg::test;
    NodeTypeInfo t;
    t.typeName = "test.every";
    t.displayName = "Every Param";
    t.category = "Test";
    t.description = "One parameter of each kind.";
    t.create = factory<EveryNode>();
    ParamSpec flag;
    flag.name = "flag";
    flag.type = ParamType::Bool;
    flag.defaultValue = true;
    flag.description = "A switch.";
    ParamSpec count;
    count.name = "count";
    count.type = ParamType::Int;
    count.defaultValue = 5;
    count.min = 0;
    count.max = 240;
    count.unit = "frames";
    count.description = "A bounded count.";
    ParamSpec free;
    free.name = "free";
    free.type = ParamType::Int;
    free.defaultValue = 0;
    free.description = "An unbounded integer.";
    ParamSpec name;
    name.name = "label";
    name.type = ParamType::String;
    name.defaultValue = QString("main");
    name.description = "Some text.";
    ParamSpec file;
    file.name = "file";
    file.type = ParamType::String;
    file.defaultValue = QString();
    file.isFilePath = true;
    file.description = "A file.";
    t.params = {flag,
                count,
                scalarParam("gain", 0.5, 0.0, 2.0, "m", "A bounded scalar."),
                unboundedScalarParam("offset", 0.0, "s", "An unbounded scalar."),
                free,
                enumParam("mode", {"first", "second", "third"}, "second", "A choice."),
                vec3Param("where", Vec3(0.09, 0.08, 0), "m", "A point."),
                name,
                file};
    return t;
}

void typeInto(QAbstractSpinBox* spin, const QString& text)
{
    spin->setFocus();
    spin->selectAll();
    QTest::keyClicks(spin, text);
    QTest::keyClick(spin, Qt::Key_Return);
}

QRect handleRect(QSlider* s)
{
    QStyleOptionSlider opt;
    opt.initFrom(s);
    opt.orientation = s->orientation();
    opt.minimum = s->minimum();
    opt.maximum = s->maximum();
    opt.tickPosition = s->tickPosition();
    opt.tickInterval = s->tickInterval();
    opt.upsideDown = s->invertedAppearance() != (opt.direction == Qt::RightToLeft);
    opt.direction = Qt::LeftToRight;
    opt.sliderPosition = s->sliderPosition();
    opt.sliderValue = s->value();
    opt.singleStep = s->singleStep();
    opt.pageStep = s->pageStep();
    opt.state |= QStyle::State_Horizontal;
    return s->style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderHandle, s);
}

QRect upArrowRect(QAbstractSpinBox* spin)
{
    QStyleOptionSpinBox opt;
    opt.initFrom(spin);
    opt.buttonSymbols = spin->buttonSymbols();
    opt.subControls = QStyle::SC_SpinBoxFrame | QStyle::SC_SpinBoxEditField | QStyle::SC_SpinBoxUp
                      | QStyle::SC_SpinBoxDown;
    opt.stepEnabled = QAbstractSpinBox::StepUpEnabled | QAbstractSpinBox::StepDownEnabled;
    opt.frame = spin->hasFrame();
    return spin->style()->subControlRect(QStyle::CC_SpinBox, &opt, QStyle::SC_SpinBoxUp, spin);
}

} // namespace

class TestUiInspector : public QObject {
    Q_OBJECT
    NodeRegistry registry_;

private slots:
    void initTestCase()
    {
        QLocale::setDefault(QLocale::c());   // '.' decimals whatever the machine says
        test::registerTestNodes(registry_);
        QString why;
        QVERIFY2(registry_.add(everyType(), &why), qPrintable(why));
    }

    void emptyUntilANodeIsShown()
    {
        GraphDocument doc(registry_);
        Inspector in(doc);
        QCOMPARE(in.node(), kInvalidNode);
        QVERIFY(!in.findChild<QLabel*>("empty")->isHidden());
        QCOMPARE(in.findChild<QLabel*>("empty")->text(), QString("No node selected"));
        in.setNode(42);   // not in the document
        QCOMPARE(in.node(), kInvalidNode);
        const NodeId m = doc.addNode("math.muladd");
        in.setNode(m);
        QCOMPARE(in.node(), m);
        QVERIFY(in.findChild<QLabel*>("empty")->isHidden());
        in.setNode(kInvalidNode);
        QVERIFY(!in.findChild<QLabel*>("empty")->isHidden());
        QVERIFY(!in.editor("b"));
    }

    // One editor per ParamSpec, in declaration order, of the right kind, with unit,
    // range and description.
    void editorsForEveryParamType()
    {
        GraphDocument doc(registry_);
        const NodeId n = doc.addNode("test.every", "every");
        Inspector in(doc);
        in.resize(500, 900);
        in.setNode(n);
        in.show();
        QVERIFY(QTest::qWaitForWindowExposed(&in));

        QCOMPARE(in.findChild<QLineEdit*>("name")->text(), QString("every"));
        QVERIFY(in.findChild<QLabel*>("type")->text().contains("test.every"));
        QVERIFY(in.findChild<QLabel*>("type")->text().contains("Every Param"));
        QVERIFY(in.findChild<QLabel*>("category")->text().contains("Test"));
        QCOMPARE(in.findChild<QLabel*>("description")->text(), QString("One parameter of each kind."));
        QVERIFY(in.findChild<QLabel*>("description")->wordWrap());
        QVERIFY(in.findChild<QLabel*>("problem")->isHidden());
        QVERIFY(in.findChild<QLabel*>("warning")->isHidden());

        // Declaration order, top to bottom.
        const NodeTypeInfo* t = registry_.find("test.every");
        int lastY = -1;
        for (const ParamSpec& p : t->params) {
            ParamEditor* e = in.editor(p.name);
            QVERIFY2(e, qPrintable(p.name));
            QCOMPARE(e->spec().name, p.name);
            const int y = e->mapTo(&in, QPoint(0, 0)).y();
            QVERIFY2(y > lastY, qPrintable(p.name));
            lastY = y;
            auto* label = in.findChild<QLabel*>("label:" + p.name);
            QVERIFY(label);
            QCOMPARE(label->text(), p.name);
            QCOMPARE(label->toolTip(), p.description);
            QVERIFY(in.findChild<QToolButton*>("reset:" + p.name));
        }

        QVERIFY(part<QCheckBox>(in, "flag")->isChecked());

        auto* count = part<QSpinBox>(in, "count");
        QVERIFY(count);
        QCOMPARE(count->minimum(), 0);
        QCOMPARE(count->maximum(), 240);
        QCOMPARE(count->value(), 5);
        QCOMPARE(count->suffix(), QString(" frames"));
        QVERIFY(count->toolTip().contains("A bounded count."));
        QVERIFY(count->toolTip().contains("240"));
        QCOMPARE(part<QSlider>(in, "count", "slider")->maximum(), 240);
        QVERIFY(part<QSpinBox>(in, "free"));
        QVERIFY(!part<QSlider>(in, "free", "slider"));   // unbounded: no slider

        auto* gain = part<QDoubleSpinBox>(in, "gain");
        QVERIFY(gain);
        QCOMPARE(gain->minimum(), 0.0);
        QCOMPARE(gain->maximum(), 2.0);
        QCOMPARE(gain->value(), 0.5);
        QCOMPARE(gain->suffix(), QString(" m"));
        QCOMPARE(gain->decimals(), 3);   // span 2: three decimals is a 1/1000 of it
        QVERIFY(gain->toolTip().contains("A bounded scalar."));
        QVERIFY(part<QSlider>(in, "gain", "slider"));
        auto* offset = part<QDoubleSpinBox>(in, "offset");
        QVERIFY(offset);
        QCOMPARE(offset->suffix(), QString(" s"));
        QVERIFY(!part<QSlider>(in, "offset", "slider"));

        auto* mode = part<QComboBox>(in, "mode");
        QVERIFY(mode);
        QCOMPARE(mode->count(), 3);
        QCOMPARE(mode->itemText(0), QString("first"));
        QCOMPARE(mode->itemText(2), QString("third"));
        QCOMPARE(mode->currentText(), QString("second"));

        for (const char* c : {"x", "y", "z"}) {
            auto* s = part<QDoubleSpinBox>(in, "where", c);
            QVERIFY2(s, c);
            QCOMPARE(s->suffix(), QString(" m"));
        }
        QCOMPARE(part<QDoubleSpinBox>(in, "where", "x")->value(), 0.09);
        QCOMPARE(part<QDoubleSpinBox>(in, "where", "y")->value(), 0.08);

        QCOMPARE(part<QLineEdit>(in, "label")->text(), QString("main"));
        QVERIFY(!part<QToolButton>(in, "label", "browse"));
        QVERIFY(part<QLineEdit>(in, "file"));
        QVERIFY(part<QToolButton>(in, "file", "browse"));
    }

    // The built-ins the editor meets first: enums, files, bounded ints and scalars,
    // vec3s, bools.
    void editorsForBuiltins()
    {
        GraphDocument doc(registry_);
        Inspector in(doc);
        in.setNode(doc.addNode("body.regression_swivel"));
        QVERIFY(part<QComboBox>(in, "source"));
        QVERIFY(part<QToolButton>(in, "file", "browse"));
        QCOMPARE(part<QSpinBox>(in, "blend_frames")->maximum(), 240);
        QVERIFY(part<QSlider>(in, "blend_frames", "slider"));
        QCOMPARE(part<QDoubleSpinBox>(in, "blend_ms")->suffix(), QString(" ms"));
        QVERIFY(part<QSlider>(in, "blend_ms", "slider"));

        in.setNode(doc.addNode("body.foot_lock"));
        QVERIFY(part<QComboBox>(in, "mode"));
        QVERIFY(part<QDoubleSpinBox>(in, "left_foot", "z"));
        QVERIFY(part<QCheckBox>(in, "replant")->isChecked());
        QCOMPARE(part<QDoubleSpinBox>(in, "floor_y")->maximum(), 10.0);   // bounded: +-10 m
        QCOMPARE(part<QDoubleSpinBox>(in, "left_foot", "x")->minimum(), -10.0);
        QCOMPARE(part<QDoubleSpinBox>(in, "reach")->value(), 0.97);

        in.setNode(doc.addNode("source.take"));
        QVERIFY(part<QToolButton>(in, "file", "browse"));
        QVERIFY(part<QCheckBox>(in, "loop"));
        QVERIFY(in.findChild<QLabel*>("category")->text().contains("Sources"));

        in.setNode(doc.addNode("math.scalar"));
        QCOMPARE(part<QComboBox>(in, "op")->currentText(), QString("add"));
        QVERIFY(part<QDoubleSpinBox>(in, "a"));
        QVERIFY(!part<QSlider>(in, "a", "slider"));   // unbounded: no slider
    }

    // A typed value is one undo step; each arrow-key step another; undo shows the
    // document's value again.
    void spinBoxEditIsOneUndoStep()
    {
        GraphDocument doc(registry_);
        const NodeId m = doc.addNode("math.muladd");
        Inspector in(doc);
        in.setNode(m);
        in.show();
        QVERIFY(QTest::qWaitForWindowExposed(&in));
        auto* b = part<QDoubleSpinBox>(in, "b");
        QVERIFY(b);
        const double before = doc.paramValue(m, "b").toDouble();
        QCOMPARE(b->value(), before);
        const int base = doc.undoStack()->count();

        typeInto(b, "3.5");
        QCOMPARE(doc.paramValue(m, "b").toDouble(), 3.5);
        QCOMPARE(doc.undoStack()->count(), base + 1);   // typing did not commit per keystroke
        QTest::keyClick(b, Qt::Key_Return);             // nothing new: nothing pushed
        QCOMPARE(doc.undoStack()->count(), base + 1);

        QTest::keyClick(b, Qt::Key_Up);
        QTest::keyClick(b, Qt::Key_Up);
        QCOMPARE(doc.paramValue(m, "b").toDouble(), 3.5 + 2 * b->singleStep());
        QCOMPARE(doc.undoStack()->count(), base + 3);   // a key step is its own step

        doc.undoStack()->undo();
        doc.undoStack()->undo();
        QCOMPARE(b->value(), 3.5);
        doc.undoStack()->undo();
        QCOMPARE(doc.paramValue(m, "b").toDouble(), before);
        QCOMPARE(b->value(), before);
        doc.undoStack()->redo();
        QCOMPARE(b->value(), 3.5);
    }

    // Scrolling the panel over an editor edits nothing; the focused editor takes the
    // wheel, a notch a step.
    void wheelEditsOnlyTheFocusedEditor()
    {
        GraphDocument doc(registry_);
        const NodeId m = doc.addNode("math.muladd");
        Inspector in(doc);
        in.setNode(m);
        in.show();
        in.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&in));
        auto* b = part<QDoubleSpinBox>(in, "b");
        auto wheel = [](QWidget* w) {
            const QPointF at = w->rect().center();
            QWheelEvent e(at, w->mapToGlobal(at), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                          Qt::NoScrollPhase, false);
            QApplication::sendEvent(w, &e);
        };
        const int base = doc.undoStack()->count();
        in.findChild<QLineEdit*>("name")->setFocus();
        QVERIFY(!b->hasFocus());
        wheel(b);
        QVERIFY(!b->hasFocus());
        QCOMPARE(doc.undoStack()->count(), base);
        QCOMPARE(b->value(), 1.0);
        b->setFocus();
        QVERIFY(b->hasFocus());
        wheel(b);
        QCOMPARE(doc.paramValue(m, "b").toDouble(), 1.0 + b->singleStep());
        QCOMPARE(doc.undoStack()->count(), base + 1);
    }

    // Press, moves, release on a slider's handle: one undo step, whatever the moves.
    // Keyboard steps on the slider: one step each.
    void sliderDragIsOneUndoStep()
    {
        GraphDocument doc(registry_);
        const NodeId n = doc.addNode("body.regression_swivel");
        Inspector in(doc);
        in.resize(500, 600);
        in.setNode(n);
        in.show();
        QVERIFY(QTest::qWaitForWindowExposed(&in));
        auto* slider = part<QSlider>(in, "blend_ms", "slider");
        auto* spin = part<QDoubleSpinBox>(in, "blend_ms");
        QVERIFY(slider && spin);
        QVERIFY(slider->width() > 60);
        const int base = doc.undoStack()->count();
        QSignalSpy changed(&doc, &GraphDocument::paramChanged);

        const QPoint start = handleRect(slider).center();
        QTest::mousePress(slider, Qt::LeftButton, {}, start);
        QVERIFY(slider->isSliderDown());
        for (int i = 1; i <= 6; ++i)
            QTest::mouseMove(slider, start + QPoint(5 * i, 0));
        QTest::mouseRelease(slider, Qt::LeftButton, {}, start + QPoint(30, 0));
        QVERIFY(!slider->isSliderDown());

        QVERIFY(changed.count() >= 2);   // the drag edited live, several times
        const double dragged = doc.paramValue(n, "blend_ms").toDouble();
        QVERIFY(dragged > 100.0);
        QCOMPARE(spin->value(), dragged);
        QCOMPARE(doc.undoStack()->count(), base + 1);
        doc.undoStack()->undo();
        QCOMPARE(doc.paramValue(n, "blend_ms").toDouble(), 100.0);
        QCOMPARE(spin->value(), 100.0);
        QCOMPARE(slider->value(), 50);   // 100 of 0..2000 on 1000 ticks

        // A click on the handle that moves nothing pushes nothing.
        QTest::mouseClick(slider, Qt::LeftButton, {}, handleRect(slider).center());
        QCOMPARE(doc.undoStack()->count(), base + 1);

        slider->setFocus();
        QTest::keyClick(slider, Qt::Key_Right);
        QTest::keyClick(slider, Qt::Key_Right);
        QCOMPARE(doc.undoStack()->count(), base + 2);   // the redo was dropped; two steps
        QCOMPARE(doc.paramValue(n, "blend_ms").toDouble(), 100.0 + 2 * 20.0);
        doc.undoStack()->undo();
        QCOMPARE(spin->value(), 120.0);
    }

    // Holding a spin box's up arrow (auto-repeat) is one step; two clicks are two.
    void spinArrowHoldIsOneUndoStep()
    {
        GraphDocument doc(registry_);
        const NodeId n = doc.addNode("test.every");
        Inspector in(doc);
        in.resize(500, 900);
        in.setNode(n);
        in.show();
        QVERIFY(QTest::qWaitForWindowExposed(&in));
        auto* count = part<QSpinBox>(in, "count");
        const QPoint up = upArrowRect(count).center();
        const int base = doc.undoStack()->count();
        QTest::mouseClick(count, Qt::LeftButton, {}, up);
        QTest::mouseClick(count, Qt::LeftButton, {}, up, 300);
        QCOMPARE(doc.paramValue(n, "count").toLongLong(), 7);
        QCOMPARE(doc.undoStack()->count(), base + 2);

        QTest::mousePress(count, Qt::LeftButton, {}, up);
        QTRY_VERIFY_WITH_TIMEOUT(count->value() >= 10, 5000);   // auto-repeat
        QTest::mouseRelease(count, Qt::LeftButton, {}, up);
        QVERIFY(doc.paramValue(n, "count").toLongLong() >= 10);
        QCOMPARE(doc.undoStack()->count(), base + 3);
        doc.undoStack()->undo();
        QCOMPARE(count->value(), 7);
    }

    // A value the document refuses: the reason under the editor, the editor back at
    // the document's value, nothing applied or pushed.
    void refusedValueShowsReason()
    {
        GraphDocument doc(registry_);
        const NodeId n = doc.addNode("body.regression_swivel");
        Inspector in(doc);
        in.setNode(n);
        in.show();
        QVERIFY(QTest::qWaitForWindowExposed(&in));
        auto* frames = part<QSpinBox>(in, "blend_frames");
        QVERIFY(frames);
        const int base = doc.undoStack()->count();
        QSignalSpy changed(&doc, &GraphDocument::paramChanged);

        frames->setRange(-1000, 1000);   // let the widget take what the spec does not
        typeInto(frames, "999");
        QCOMPARE(doc.undoStack()->count(), base);
        QCOMPARE(changed.count(), 0);
        QVERIFY(!doc.node(n)->params.contains("blend_frames"));
        QCOMPARE(frames->value(), 5);   // shows the document's value again
        const QString why = in.paramError("blend_frames");
        QVERIFY2(why.contains("range") && why.contains("240"), qPrintable(why));
        auto* error = in.findChild<QLabel*>("error:blend_frames");
        QVERIFY(error && !error->isHidden());
        QCOMPARE(error->text(), why);

        // The same path for a scalar.
        QVERIFY(!in.commitParam("blend_ms", 5000.0));
        QVERIFY(in.paramError("blend_ms").contains("range"));
        QCOMPARE(part<QDoubleSpinBox>(in, "blend_ms")->value(), 100.0);
        QCOMPARE(doc.undoStack()->count(), base);

        // A good value clears the reason.
        typeInto(frames, "12");
        QCOMPARE(doc.paramValue(n, "blend_frames").toLongLong(), 12);
        QVERIFY(in.paramError("blend_frames").isEmpty());
        QVERIFY(error->isHidden());
        QCOMPARE(doc.undoStack()->count(), base + 1);
    }

    void enumAndBoolEdits()
    {
        GraphDocument doc(registry_);
        const NodeId n = doc.addNode("body.foot_lock");
        Inspector in(doc);
        in.setNode(n);
        in.show();
        QVERIFY(QTest::qWaitForWindowExposed(&in));
        const NodeTypeInfo* t = registry_.find("body.foot_lock");
        const QStringList modes = t->param("mode")->enumValues;
        QVERIFY(modes.size() >= 2);
        auto* mode = part<QComboBox>(in, "mode");
        auto* replant = part<QCheckBox>(in, "replant");
        const int base = doc.undoStack()->count();

        QCOMPARE(mode->currentText(), modes[0]);
        mode->setFocus();
        QTest::keyClick(mode, Qt::Key_Down);
        QCOMPARE(doc.paramValue(n, "mode").toString(), modes[1]);
        QCOMPARE(doc.undoStack()->count(), base + 1);

        QTest::mouseClick(replant, Qt::LeftButton, {}, replant->rect().center());
        QCOMPARE(doc.paramValue(n, "replant").toBool(), false);
        QCOMPARE(doc.undoStack()->count(), base + 2);
        QTest::keyClick(replant, Qt::Key_Space);
        QCOMPARE(doc.paramValue(n, "replant").toBool(), true);
        QCOMPARE(doc.undoStack()->count(), base + 3);   // one step per toggle, not merged

        doc.undoStack()->undo();
        QVERIFY(!replant->isChecked());
        doc.undoStack()->undo();
        QVERIFY(replant->isChecked());
        doc.undoStack()->undo();
        QCOMPARE(mode->currentText(), modes[0]);

        // Vec3: one spin box edits the whole vector.
        auto* z = part<QDoubleSpinBox>(in, "left_foot", "z");
        typeInto(z, "0.25");
        const QVariantList v = doc.paramValue(n, "left_foot").toList();
        QCOMPARE(v.size(), 3);
        QCOMPARE(v[0].toDouble(), 0.09);
        QCOMPARE(v[2].toDouble(), 0.25);

        // String: committed on editingFinished.
        const NodeId r = doc.addNode("body.skeleton_render");
        in.setNode(r);
        auto* channel = part<QLineEdit>(in, "channel");
        QVERIFY(channel);
        channel->setFocus();
        channel->selectAll();
        QTest::keyClicks(channel, "left");
        QCOMPARE(doc.paramValue(r, "channel").toString(), QString("main"));   // not yet
        QTest::keyClick(channel, Qt::Key_Return);
        QCOMPARE(doc.paramValue(r, "channel").toString(), QString("left"));
    }

    void resetToDefault()
    {
        GraphDocument doc(registry_);
        const NodeId m = doc.addNode("math.muladd");
        Inspector in(doc);
        in.setNode(m);
        auto* reset = in.findChild<QToolButton*>("reset:b");
        QVERIFY(reset);
        QVERIFY(!reset->isEnabled());   // at the default
        QVERIFY(doc.setParam(m, "b", 4.0));
        QVERIFY(reset->isEnabled());
        const int base = doc.undoStack()->count();
        QTest::mouseClick(reset, Qt::LeftButton);
        const double def = registry_.find("math.muladd")->param("b")->defaultValue.toDouble();
        QCOMPARE(doc.paramValue(m, "b").toDouble(), def);
        QCOMPARE(part<QDoubleSpinBox>(in, "b")->value(), def);
        QCOMPARE(doc.undoStack()->count(), base + 1);
        QVERIFY(!reset->isEnabled());
        doc.undoStack()->undo();
        QCOMPARE(part<QDoubleSpinBox>(in, "b")->value(), 4.0);
        QVERIFY(reset->isEnabled());
    }

    // The chosen file is stored relative to the graph's folder when inside or near it.
    void filePickerStoresRelativePath()
    {
        QTemporaryDir tmp;
        QVERIFY(tmp.isValid());
        const QString root = tmp.path();
        QVERIFY(QDir(root).mkpath("project/graphs/sub"));
        QVERIFY(QDir(root).mkpath("project/takes"));
        GraphDocument doc(registry_);
        doc.setBaseDirectory(root + "/project/graphs");
        const NodeId n = doc.addNode("source.take");
        Inspector in(doc);
        in.setNode(n);
        QString answer;
        QString startedIn;
        int asked = 0;
        in.setFileDialogHook([&](QWidget* parent, const ParamSpec& spec, const QString& startDir) {
            ++asked;
            startedIn = startDir;
            [&] { QCOMPARE(spec.name, QString("file")); QCOMPARE(parent, &in); }();
            return answer;
        });
        auto* browse = part<QToolButton>(in, "file", "browse");
        QVERIFY(browse);
        const int base = doc.undoStack()->count();

        answer = root + "/project/takes/swing.csv";
        QTest::mouseClick(browse, Qt::LeftButton);
        QCOMPARE(asked, 1);
        QCOMPARE(startedIn, root + "/project/graphs");   // nothing set yet: the graph's folder
        QCOMPARE(doc.paramValue(n, "file").toString(), QString("../takes/swing.csv"));
        QCOMPARE(part<QLineEdit>(in, "file")->text(), QString("../takes/swing.csv"));
        QCOMPARE(doc.undoStack()->count(), base + 1);
        // The engine finds the same file.
        QCOMPARE(QDir::cleanPath(resolveFilePath(doc.paramValue(n, "file").toString(), doc.baseDirectory())),
                 answer);

        answer = root + "/project/graphs/sub/b.csv";
        QVERIFY(in.browseFile("file"));
        QCOMPARE(startedIn, root + "/project/takes");   // where the current file is
        QCOMPARE(doc.paramValue(n, "file").toString(), QString("sub/b.csv"));

        answer = {};   // cancelled: nothing changes
        QVERIFY(!in.browseFile("file"));
        QCOMPARE(doc.paramValue(n, "file").toString(), QString("sub/b.csv"));
        QCOMPARE(doc.undoStack()->count(), base + 2);

        // Far away, or no graph folder yet: absolute.
        QCOMPARE(storedFilePath(root + "/elsewhere/x.csv", root + "/project/graphs/sub"),
                 root + "/elsewhere/x.csv");   // three folders up
        QCOMPARE(storedFilePath(root + "/project/x.csv", root + "/project/graphs/sub"), QString("../../x.csv"));
        QCOMPARE(storedFilePath(root + "/project/takes/a.csv", QString()), root + "/project/takes/a.csv");
    }

    // The document's own changes show at once and nothing goes back as an edit.
    void documentChangesShowWithoutEdits()
    {
        GraphDocument doc(registry_);
        const NodeId m = doc.addNode("math.muladd", "m");
        Inspector in(doc);
        in.setNode(m);
        auto* b = part<QDoubleSpinBox>(in, "b");
        const int base = doc.undoStack()->count();
        QSignalSpy changed(&doc, &GraphDocument::paramChanged);

        QVERIFY(doc.setParam(m, "b", 7.0));
        QCOMPARE(b->value(), 7.0);
        QCOMPARE(doc.undoStack()->count(), base + 1);   // the external edit's own step only
        QCOMPARE(changed.count(), 1);                   // no edit came back from the editor
        doc.applySetParam(m, "b", 8.0);                 // a raw edit: no command at all
        QCOMPARE(b->value(), 8.0);
        QCOMPARE(doc.undoStack()->count(), base + 1);
        QCOMPARE(changed.count(), 2);
        doc.undoStack()->undo();
        QCOMPARE(b->value(), doc.paramValue(m, "b").toDouble());

        // Names: edited in the header (refusals shown), renamed elsewhere shown.
        auto* name = in.findChild<QLineEdit*>("name");
        QVERIFY(doc.addNode("math.muladd", "taken") != kInvalidNode);
        name->setFocus();
        name->selectAll();
        QTest::keyClicks(name, "speed");
        QTest::keyClick(name, Qt::Key_Return);
        QCOMPARE(doc.node(m)->name, QString("speed"));
        QVERIFY(in.nameError().isEmpty());
        name->selectAll();
        QTest::keyClicks(name, "taken");
        QTest::keyClick(name, Qt::Key_Return);
        QCOMPARE(doc.node(m)->name, QString("speed"));
        QVERIFY2(in.nameError().contains("already exists"), qPrintable(in.nameError()));
        QCOMPARE(name->text(), QString("speed"));
        QVERIFY(doc.renameNode(m, "elsewhere"));
        QCOMPARE(name->text(), QString("elsewhere"));
        QVERIFY(in.nameError().isEmpty());

        // An input's connection drives its parameter: the editor is disabled meanwhile.
        const NodeId c = doc.addNode("time.clock");
        QVERIFY(in.editor("a")->isEnabled());
        QVERIFY(doc.connectPorts({c, "time", m, "a"}).ok());
        QVERIFY(!in.editor("a")->isEnabled());
        doc.undoStack()->undo();
        QVERIFY(in.editor("a")->isEnabled());

        // Removal empties the inspector; undo does not bring the selection back.
        QVERIFY(doc.removeNode(m));
        QCOMPARE(in.node(), kInvalidNode);
        QVERIFY(!in.findChild<QLabel*>("empty")->isHidden());
        doc.undoStack()->undo();
        QCOMPARE(in.node(), kInvalidNode);
        in.setNode(m);
        QCOMPARE(part<QDoubleSpinBox>(in, "b")->value(), doc.paramValue(m, "b").toDouble());
    }

    void unknownTypeIsReadOnly()
    {
        GraphDocument doc(registry_);
        NodeRecord ghost;
        ghost.id = 50;
        ghost.type = "missing.type";
        ghost.name = "ghost";
        ghost.params = {{"gain", 2.0}, {"axis", QVariantList{1.0, 0.0, 0.0}}};
        doc.applyInsertNode(ghost);
        Inspector in(doc);
        in.setNode(50);
        QCOMPARE(in.node(), 50);
        auto* warning = in.findChild<QLabel*>("warning");
        QVERIFY(!warning->isHidden());
        QVERIFY(warning->text().contains("missing.type"));
        QVERIFY(warning->text().contains("read-only"));
        QVERIFY(!in.editor("gain"));
        auto* gain = in.findChild<QLineEdit*>("readonly:gain");
        QVERIFY(gain);
        QVERIFY(gain->isReadOnly());
        QCOMPARE(gain->text(), QString("2"));
        QCOMPARE(in.findChild<QLineEdit*>("readonly:axis")->text(), QString("1, 0, 0"));
        QVERIFY(!in.commitParam("gain", 3.0));
        QCOMPARE(doc.node(50)->params.value("gain").toDouble(), 2.0);
        QCOMPARE(doc.undoStack()->count(), 0);
    }

    // The node's run-time problem from the runtime's status, in red; gone once fixed.
    void runtimeProblemShown()
    {
        GraphDocument doc(registry_);
        const NodeId d = doc.addNode("math.scalar", "divide");
        QVERIFY(doc.setParam(d, "op", "divide"));
        QVERIFY(doc.setParam(d, "a", 1.0));
        GraphRuntime runtime(doc, 60.0);
        Inspector in(doc);
        in.setRuntime(&runtime);
        in.setNode(d);
        QVERIFY(runtime.sync());
        runtime.scheduler().runOffline(3, 60.0);
        runtime.refreshStatus();
        QVERIFY2(in.problemText().contains("non-finite"), qPrintable(in.problemText()));
        QVERIFY(!in.findChild<QLabel*>("problem")->isHidden());

        typeInto(part<QDoubleSpinBox>(in, "b"), "2");
        QVERIFY(runtime.sync());
        runtime.scheduler().runOffline(3, 60.0);
        runtime.refreshStatus();
        QVERIFY(in.problemText().isEmpty());
        QVERIFY(in.findChild<QLabel*>("problem")->isHidden());
    }

    // An inspector edit reaches a running graph: the probe shows the new value from
    // the next frame of the same run on.
    void editReachesRunningGraph()
    {
        GraphDocument doc(registry_);
        const GraphLoadResult loaded = loadGraph(KG_SOURCE_DIR "/examples/graphs/muladd-chain.kgraph", doc);
        QVERIFY2(loaded.ok, qPrintable(loaded.errorText()));
        const NodeId scale = doc.findNode("scale");   // out = clock.time * b + c, b = 2, c = 1
        QVERIFY(scale != kInvalidNode);
        GraphRuntime runtime(doc, 60.0);
        QString why;
        QVERIFY2(runtime.addProbe(scale, "out", 4096, &why), qPrintable(why));
        QVERIFY(runtime.sync());

        Inspector in(doc);
        in.setRuntime(&runtime);
        in.setNode(scale);
        in.show();
        QVERIFY(QTest::qWaitForWindowExposed(&in));
        QVERIFY(!in.editor("a")->isEnabled());   // the clock drives a
        auto* b = part<QDoubleSpinBox>(in, "b");
        QCOMPARE(b->value(), 2.0);

        // Twenty frames of one run; after frame 9 the user types 3 into b.
        bool synced = false;
        const std::int64_t ran = runtime.scheduler().runOffline(20, 60.0, [&](std::int64_t frame) {
            runtime.drainProbes();
            if (frame == 9) {
                typeInto(b, "3");
                synced = runtime.sync();
            }
        });
        QCOMPARE(ran, std::int64_t(20));
        QVERIFY(synced);
        QCOMPARE(doc.paramValue(scale, "b").toDouble(), 3.0);
        runtime.drainProbes();
        const ProbeHistory* h = runtime.history(scale, "out");
        QVERIFY(h);
        QCOMPARE(h->size(), std::size_t(20));
        for (std::size_t i = 0; i < 20; ++i) {
            QCOMPARE(h->frame(i), std::int64_t(i));   // one run, not restarted
            const double gain = i < 10 ? 2.0 : 3.0;     // the new plan from frame 10
            QCOMPARE(h->values(i)[0], h->time(i) * gain + 1.0);
        }
        QVERIFY(in.problemText().isEmpty());
    }
};

QTEST_MAIN(TestUiInspector)
#include "tst_ui_inspector.moc"
