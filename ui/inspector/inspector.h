// The inspector: the selected node's name, type, description and run-time problem,
// and one typed editor per declared parameter (param_editors.h), in declaration
// order, each with a label, its unit and description, a "reset to default" button
// (also on the label's context menu) and an inline reason when an edit is refused.
//
// Edits. Every edit is a document command, GraphDocument::setParam (or renameNode),
// made through commitParam(). A refused value is not applied: the reason shows in
// red under the editor and the editor shows the document's value again. The
// inspector listens to the document: a parameter changed by anyone (undo, redo,
// another view, a script) is shown at once, without an edit going back (editors'
// setValue emits nothing); a rename updates the name; the node's removal empties the
// inspector.
//
// Undo steps. The document merges consecutive setParam of one parameter into one
// command, so the inspector decides the steps by wrapping its edits in macros on the
// document's undo stack (a macro never merges with its neighbours):
//  - A discrete edit is exactly one undo step: a typed value committed with Enter or
//    focus-out (spin boxes do not commit per keystroke), one arrow key, arrow click,
//    wheel notch or page step, a combo choice, a check box toggle, a line edit's
//    editingFinished, a picked file, a reset.
//  - A mouse gesture is one undo step: a slider drag from press to release, or
//    holding a spin box's arrow button (auto-repeat), of one parameter. Its macro
//    opens at the gesture's first change (a click that changes nothing pushes
//    nothing) and closes at release, or when the inspector shows another node.
//  - An edit that changes nothing (the value already set) pushes nothing.
// Reset to default sets the declared default as the value: setParam cannot remove a
// value (an invalid QVariant is refused), so a reset parameter is saved explicitly.
//
// A parameter named like one of the node's inputs only applies while that input is
// unconnected; while it is connected its editor is disabled (the link drives it).
// A node of an unregistered type (plugin not loaded) shows a warning and its saved
// parameters read-only; they are kept as they are.
//
// Thread: GUI thread only, like the document. Ownership: the inspector does not own
// the document, which must outlive it, nor the runtime (held by QPointer: it may go
// first). Its editors are its children.
#pragma once

#include "graph/graph_document.h"

#include <QPointer>
#include <QWidget>

#include <functional>
#include <vector>

class QGridLayout;
class QLabel;
class QLineEdit;
class QScrollArea;
class QToolButton;

namespace kg {
class GraphRuntime;
}

namespace kg::ui {

class ParamEditor;

class Inspector : public QWidget {
    Q_OBJECT
public:
    // Asks the user for a file for `spec` (a file parameter), starting in `startDir`;
    // returns the chosen path, or an empty string when cancelled.
    using FileDialogHook = std::function<QString(QWidget* parent, const ParamSpec& spec, const QString& startDir)>;

    explicit Inspector(GraphDocument& doc, QWidget* parent = nullptr);
    ~Inspector() override;

    // Shows node `id`; kInvalidNode (or a node the document lacks) shows
    // "No node selected". An open gesture ends first.
    void setNode(NodeId id);
    NodeId node() const { return node_; }

    // Optional. Shows the node's run-time problem (GraphRuntime::status(), refreshed
    // on statusChanged) and, while the document does not compile, the compile
    // errors that name the node (refreshed on compiled / compileFailed). nullptr: none.
    void setRuntime(GraphRuntime* runtime);
    GraphRuntime* runtime() const;

    // The file dialog the "..." buttons open; unset (default) or empty: a QFileDialog
    // that accepts new names too (a writer's output file need not exist yet). Tests
    // set a hook that returns a path without showing anything.
    void setFileDialogHook(FileDialogHook hook) { fileDialog_ = std::move(hook); }

    // The path every editor's edit takes: checks `value`, sets it on the document as
    // one undo step (or as a step of the open gesture, see above), and shows or
    // clears the refusal under the editor; on refusal the editor shows the
    // document's value again. False when refused.
    bool commitParam(const QString& param, const QVariant& value);
    // Sets the declared default (one undo step); true when nothing was to do.
    bool resetParam(const QString& param);
    // The "..." button of a file parameter: asks the hook (or a QFileDialog) and
    // commits the chosen file, relative to the document's base directory when it is
    // inside or near it (storedFilePath in file_paths.h). False when cancelled or refused.
    bool browseFile(const QString& param);

    // The editor of `param` of the node shown; nullptr when none (no node, an
    // unknown type, no such parameter).
    ParamEditor* editor(const QString& param) const;
    // The refusal shown under `param`'s editor; empty when none.
    QString paramError(const QString& param) const;
    // The refused rename shown under the name; empty when none.
    QString nameError() const;
    // The problem line(s) shown in red under the header; empty when none.
    QString problemText() const;

private:
    struct Row {
        QString param;
        QLabel* label = nullptr;
        ParamEditor* editor = nullptr;   // null for an unknown type's read-only row
        QLineEdit* readOnly = nullptr;   // unknown type only
        QToolButton* reset = nullptr;
        QLabel* error = nullptr;
    };

    void rebuild();
    void detachRows();
    void addParamRow(QGridLayout* grid, const ParamSpec& spec);
    void addReadOnlyRow(QGridLayout* grid, const QString& param, const QVariant& value);
    Row* findRow(const QString& param);
    const Row* findRow(const QString& param) const;
    void setRowError(Row& row, const QString& error);
    void updateReset(Row& row);
    void updateDriven();
    void updateProblem();
    void commitName();
    void onParamChanged(NodeId id, const QString& param);

    void beginGesture(const QString& param);
    void endGesture();

    GraphDocument& doc_;
    QPointer<GraphRuntime> runtime_;
    QList<QMetaObject::Connection> runtimeConnections_;
    NodeId node_ = kInvalidNode;
    FileDialogHook fileDialog_;

    QLabel* empty_ = nullptr;
    QWidget* content_ = nullptr;
    QLineEdit* name_ = nullptr;
    QLabel* nameError_ = nullptr;
    QLabel* type_ = nullptr;
    QLabel* category_ = nullptr;
    QLabel* description_ = nullptr;
    QLabel* problem_ = nullptr;
    QLabel* warning_ = nullptr;
    QScrollArea* scroll_ = nullptr;
    std::vector<Row> rows_;

    bool gesture_ = false;      // a mouse gesture (slider drag) holds a document gesture open
};

} // namespace kg::ui
