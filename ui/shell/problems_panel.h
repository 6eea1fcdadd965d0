// The problems panel (a dock): every compile error of the latest edit (the last good
// plan keeps running meanwhile), every node's run-time problem, and nodes of unknown
// type, one line each naming the node (and port). Activating a line asks for its node
// to be selected and framed. Also a log of messages (saves, loads, refusals).
//
// Thread: GUI thread.
#pragma once

#include "graph/compile_steps.h"
#include "graph/node_status.h"

#include <QWidget>

#include <memory>

class QListWidget;
class QPlainTextEdit;

namespace kg {
class GraphDocument;
}

namespace kg::ui {

class ProblemsPanel : public QWidget {
    Q_OBJECT
public:
    explicit ProblemsPanel(const GraphDocument& doc, QWidget* parent = nullptr);

    void setCompileErrors(const QList<CompileError>& errors);
    void setStatus(const std::shared_ptr<const NodeStatusSnapshot>& status);
    void log(const QString& message);
    QString logText() const;   // every logged line, oldest first

    int problemCount() const;   // lines listed
    QStringList lines() const;
    QListWidget* list() const { return list_; }

signals:
    void nodeActivated(kg::NodeId id);

private:
    void refill();

    const GraphDocument& doc_;
    QList<CompileError> errors_;
    std::shared_ptr<const NodeStatusSnapshot> status_;
    QListWidget* list_;
    QPlainTextEdit* log_;
};

} // namespace kg::ui
