// The scope dock: one or more scopes as tabs ("New Scope" adds one), each with the
// list of the document's probes it shows beside its ScopeWidget.
//
// The document's probe list is the one probe model: a probe the document gains goes
// to the current scope (or to the scope showInScope() named); a probe it loses leaves
// every scope. The file saves the document's probes, not the scopes: a reopened
// graph shows all its probes in the first scope.
//
// So that what is saved is what the user sees, a probe stays in the document only
// while a scope shows it: "Remove from Scope" hides a probe in that scope while
// another scope still shows it, and removes it from the document (one undo step:
// Undo shows it again) when that scope was the last to show it. "Remove Probe"
// removes it from the document (one undo step) whichever scopes show it. Either way
// the runtime drops the tap by a plan swap and the stream keeps running. (A probe
// whose type no scope can draw stays in the document: it is refused with a message
// and can only be removed on the canvas.) "Export CSV…" writes the scope's buffer
// (the probe histories) in the format of `kinegraph-cli run --probe-out`, its probes
// in the scope's order.
//
// Data: on GraphRuntime::statusChanged (the runtime drains the probe rings into its
// histories just before) the panel points every scope at the current histories and
// redraws the current one. A probe whose type cannot be drawn is refused with a
// message (message(), and lastMessage()).
//
// Thread: GUI thread. The document must outlive the panel; the runtime is watched
// (it may be replaced or destroyed at any time; call setRuntime with the new one).
#pragma once

#include "graph/graph_document.h"

#include <QPointer>
#include <QWidget>

class QTabWidget;

namespace kg {
class GraphRuntime;
}

namespace kg::ui {

class ScopeWidget;
class ScopePage;

class ScopePanel : public QWidget {
    Q_OBJECT
public:
    explicit ScopePanel(GraphDocument& doc, QWidget* parent = nullptr);
    ~ScopePanel() override;

    // nullptr: no data (the scopes keep their probes). The scopes start over.
    void setRuntime(GraphRuntime* runtime);
    GraphRuntime* runtime() const;

    int scopeCount() const;
    ScopeWidget* scope(int index) const;
    int currentIndex() const;
    void setCurrentIndex(int index);
    ScopeWidget* newScope();   // appended, and made current

    // Shows a port in the current scope; probes it in the document first when it is
    // not (one undo step). False with *error when the port cannot be probed or its
    // type cannot be drawn.
    bool showInScope(NodeId node, const QString& port, QString* error = nullptr);
    // As "Remove from Scope" (above). False when the scope does not show it.
    bool removeFromScope(int scope, const ProbeRef& ref);
    // The probes of a scope, in its order.
    QList<ProbeRef> probesOf(int scope) const;
    bool exportCsv(int scope, const QString& path, QString* error = nullptr);

    void refresh();
    QString lastMessage() const { return lastMessage_; }

signals:
    void message(const QString& text);   // for the problems log

private:
    void probeAdded(NodeId node, const QString& port);
    void probeRemoved(NodeId node, const QString& port);
    void nodeRenamed(NodeId node);
    bool addToScope(int scope, const ProbeRef& ref, QString* error);
    bool hideInScope(int scope, const ProbeRef& ref);   // the document keeps it
    void say(const QString& text);
    ScopePage* page(int index) const;
    void pointAtHistories(ScopeWidget* scope);

    GraphDocument& doc_;
    QPointer<GraphRuntime> runtime_;
    QMetaObject::Connection statusConnection_, rateConnection_;
    QTabWidget* tabs_ = nullptr;
    int scopesMade_ = 0;
    QString lastMessage_;
    QList<QPair<ProbeRef, QList<int>>> justRemoved_;   // probes removed in the edit under way, and their scopes
};

} // namespace kg::ui
