// The editor's journeys (tests/tst_ui_journeys*.cpp): a main window on temporary
// settings with errors collected instead of shown, and the few helpers every journey
// uses to find what a user sees. Header-only (the suites link kg_ui; the support
// library does not). Test (GUI) thread.
#pragma once

#include "body/skeleton.h"
#include "graph/node_status.h"
#include "graph/graph_runtime.h"
#include "ui/canvas/graph_scene.h"
#include "ui/canvas/graph_view.h"
#include "ui/canvas/node_item.h"
#include "ui/shell/main_window.h"
#include "ui/viewport/channel_reader.h"

#include <QApplication>
#include <QContextMenuEvent>
#include <QDir>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolButton>

#include <memory>
#include <vector>

namespace kg::test {

using namespace kg::ui;   // the window's parts, by their names in ui/

inline QString examplesDir() { return QStringLiteral(KG_SOURCE_DIR "/examples/graphs"); }
inline QString example(const QString& name) { return examplesDir() + QLatin1Char('/') + name; }
inline bool haveDisplay() { return !qEnvironmentVariableIsEmpty("DISPLAY") || !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"); }

// A main window on temporary settings, errors collected instead of shown.
struct Editor {
    QTemporaryDir dir;
    QStringList errors;
    // EditorOptions::askOverwrite: each question asked, and the answer given.
    QStringList overwriteQuestions;
    bool overwriteAnswer = false;
    std::unique_ptr<MainWindow> window;

    // `startupLog`: EditorOptions::startupLog (the plugins loaded and refused).
    explicit Editor(const NodeRegistry& registry, const QStringList& startupLog = {})
    {
        EditorOptions o;
        o.startupLog = startupLog;
        o.askOverwrite = [this](const QString& q) {
            overwriteQuestions << q;
            return overwriteAnswer;
        };
        o.settingsFile = dir.filePath("settings.ini");
        o.recoveryDir = dir.filePath("recovery");
        o.examplesDir = examplesDir();
        o.autosaveMs = 600000;
        o.statusIntervalMs = 50;
        o.askSaveChanges = [](const QString&) { return QMessageBox::Discard; };
        o.askRestore = [](const Recovery&) { return false; };
        o.showError = [this](const QString&, const QString& m) { errors << m; };
        window = std::make_unique<MainWindow>(registry, o);
        window->resize(1500, 920);
        window->show();
        window->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(window.get()));
    }
    MainWindow& w() { return *window; }
    int nodeProblems() const
    {
        int n = 0;
        if (const auto s = window->runtime()->status())
            for (const NodeStatus& st : s->nodes)
                n += st.problem.isEmpty() ? 0 : 1;
        return n;
    }
    void screenshot(const char* name)
    {
        const QString folder = QStringLiteral(KG_BINARY_DIR "/journeys");
        QDir().mkpath(folder);
        QVERIFY(window->screenshot().save(folder + QLatin1Char('/') + QLatin1String(name) + QStringLiteral(".png")));
    }
};

// The pose the "main" channel shows now (empty: none).
inline std::vector<Vec3> mainPose()
{
    static const std::shared_ptr<ChannelReader> reader = ChannelReader::forChannel(QStringLiteral("main"));
    reader->poll();
    std::vector<Vec3> out;
    for (int j = 0; j < reader->latest().pose.jointCount; ++j)
        out.push_back(reader->latest().pose.joints[size_t(j)].position);
    return out;
}

inline QToolButton* buttonText(QWidget* parent, const QString& text)
{
    for (QToolButton* b : parent->findChildren<QToolButton*>())
        if (b->text() == text)
            return b;
    return nullptr;
}

inline QAction* menuAction(QMenuBar* bar, const QString& menu, const QString& item)
{
    for (QAction* m : bar->actions())
        if (m->text().remove('&') == menu && m->menu())
            for (QAction* a : m->menu()->actions()) {
                if (a->text().remove('&') == item)
                    return a;
                if (a->menu())
                    for (QAction* sub : a->menu()->actions())
                        if (sub->text().remove('&') == item)
                            return sub;
            }
    return nullptr;
}


// Right-clicks `node` on the canvas and walks its context menu with the keyboard to
// Replace With > the entry naming `type`, as a user does. True when it was chosen.
inline bool replaceByContextMenu(Editor& e, NodeId node, const QString& type)
{
    GraphView* view = e.w().view();
    NodeItem* item = e.w().scene()->nodeItem(node);
    if (!item)
        return false;
    view->centerOn(item);
    QApplication::processEvents();
    bool chosen = false, done = false;
    // The menu runs its own loop: walk it with keys once it is up.
    QTimer::singleShot(200, view, [&] {
        auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
        if (!menu) {
            done = true;
            return;
        }
        for (QAction* a : menu->actions())
            if (a->text().remove('&') == QLatin1String("Replace With") && a->menu()) {
                menu->setActiveAction(a);
                QTest::keyClick(menu, Qt::Key_Right);
                QTimer::singleShot(150, view, [&, menu, sub = a->menu()] {
                    for (QAction* t : sub->actions())
                        if (t->text().contains(type)) {
                            sub->setActiveAction(t);
                            QTest::keyClick(sub, Qt::Key_Return);
                            chosen = done = true;
                            return;
                        }
                    sub->close();
                    menu->close();
                    done = true;
                });
                return;
            }
        menu->close();
        done = true;
    });
    const QPoint at = view->mapFromScene(item->pos() + QPointF(30, 10));
    QContextMenuEvent right(QContextMenuEvent::Mouse, at, view->viewport()->mapToGlobal(at));
    QApplication::sendEvent(view->viewport(), &right);   // what a right click sends
    for (int i = 0; i < 100 && !done; ++i)
        QTest::qWait(50);
    QApplication::processEvents();
    return chosen;
}

} // namespace kg::test
