#include "inspector.h"

#include "file_paths.h"
#include "param_editors.h"

#include "graph/graph_runtime.h"
#include "nodes/io/output_files.h"

#include <QApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QScrollArea>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include <optional>

namespace kg::ui {
namespace {

QLabel* redLabel(const QString& objectName, QWidget* parent)
{
    auto* l = new QLabel(parent);
    l->setObjectName(objectName);
    l->setWordWrap(true);
    l->setTextInteractionFlags(Qt::TextSelectableByMouse);
    l->setStyleSheet(QStringLiteral("color: #e0473c;"));
    l->hide();
    return l;
}

void showText(QLabel* l, const QString& text)
{
    l->setText(text);
    l->setVisible(!text.isEmpty());
}

QString defaultFileDialog(QWidget* parent, const ParamSpec& spec, const QString& startDir)
{
    QFileDialog dialog(parent, Inspector::tr("Choose %1").arg(spec.name), startDir);
    dialog.setFileMode(QFileDialog::AnyFile);
    dialog.setAcceptMode(QFileDialog::AcceptOpen);
    if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty())
        return {};
    return dialog.selectedFiles().constFirst();
}

} // namespace

Inspector::Inspector(GraphDocument& doc, QWidget* parent) : QWidget(parent), doc_(doc)
{
    auto* outer = new QVBoxLayout(this);
    empty_ = new QLabel(tr("No node selected"), this);
    empty_->setObjectName(QStringLiteral("empty"));
    empty_->setAlignment(Qt::AlignCenter);
    outer->addWidget(empty_, 1);

    content_ = new QWidget(this);
    auto* v = new QVBoxLayout(content_);
    v->setContentsMargins(0, 0, 0, 0);
    name_ = new QLineEdit(content_);
    name_->setObjectName(QStringLiteral("name"));
    name_->setToolTip(tr("Node name: letters, digits and '_', at most %1 characters, unique in the graph")
                          .arg(GraphDocument::kMaxNodeNameLength));
    QFont bold = name_->font();
    bold.setBold(true);
    name_->setFont(bold);
    v->addWidget(name_);
    nameError_ = redLabel(QStringLiteral("nameError"), content_);
    v->addWidget(nameError_);
    type_ = new QLabel(content_);
    type_->setObjectName(QStringLiteral("type"));
    type_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    v->addWidget(type_);
    category_ = new QLabel(content_);
    category_->setObjectName(QStringLiteral("category"));
    v->addWidget(category_);
    description_ = new QLabel(content_);
    description_->setObjectName(QStringLiteral("description"));
    description_->setWordWrap(true);
    v->addWidget(description_);
    problem_ = redLabel(QStringLiteral("problem"), content_);
    v->addWidget(problem_);
    warning_ = new QLabel(content_);
    warning_->setObjectName(QStringLiteral("warning"));
    warning_->setWordWrap(true);
    warning_->setStyleSheet(QStringLiteral("color: #d08a1e;"));
    warning_->hide();
    v->addWidget(warning_);
    scroll_ = new QScrollArea(content_);
    scroll_->setWidgetResizable(true);
    scroll_->setFrameShape(QFrame::NoFrame);
    v->addWidget(scroll_, 1);
    outer->addWidget(content_, 1);
    content_->hide();

    connect(name_, &QLineEdit::editingFinished, this, &Inspector::commitName);
    connect(&doc_, &GraphDocument::paramChanged, this, &Inspector::onParamChanged);
    connect(&doc_, &GraphDocument::nodeRemoved, this, [this](NodeId id) {
        if (id == node_)
            setNode(kInvalidNode);
    });
    connect(&doc_, &GraphDocument::nodeRenamed, this, [this](NodeId id) {
        if (id != node_)
            return;
        if (const NodeRecord* r = doc_.node(id))
            name_->setText(r->name);
        showText(nameError_, {});
    });
    connect(&doc_, &GraphDocument::linkAdded, this, [this](const Link& l) {
        if (l.toNode == node_)
            updateDriven();
    });
    connect(&doc_, &GraphDocument::linkRemoved, this, [this](const Link& l) {
        if (l.toNode == node_)
            updateDriven();
    });
}

Inspector::~Inspector()
{
    endGesture();
    detachRows();
    name_->disconnect(this);
}

void Inspector::setNode(NodeId id)
{
    if (!doc_.node(id))
        id = kInvalidNode;
    endGesture();
    if (id == node_)
        return;
    // A value typed but not committed yet goes to the node it was typed for:
    // taking the focus away finishes the edit (editingFinished, a spin box's commit).
    QWidget* focus = QApplication::focusWidget();
    if (focus && (focus == name_ || (scroll_->widget() && scroll_->widget()->isAncestorOf(focus))))
        focus->clearFocus();
    if (id != kInvalidNode && !doc_.node(id))   // that edit's signals may have removed it
        id = kInvalidNode;
    if (id == node_)
        return;
    node_ = id;
    rebuild();
}

void Inspector::setRuntime(GraphRuntime* runtime)
{
    for (const QMetaObject::Connection& c : runtimeConnections_)
        disconnect(c);
    runtimeConnections_.clear();
    runtime_ = runtime;
    if (runtime) {
        runtimeConnections_ << connect(runtime, &GraphRuntime::statusChanged, this, &Inspector::updateProblem)
                            << connect(runtime, &GraphRuntime::compiled, this, &Inspector::updateProblem)
                            << connect(runtime, &GraphRuntime::compileFailed, this, &Inspector::updateProblem);
    }
    updateProblem();
}

GraphRuntime* Inspector::runtime() const
{
    return runtime_.data();
}

void Inspector::detachRows()
{
    // An editor being replaced may still emit (a focused line edit finishes editing
    // as it goes): nothing it says may reach the next node.
    for (Row& r : rows_)
        if (r.editor)
            r.editor->disconnect(this);
    rows_.clear();
}

void Inspector::rebuild()
{
    detachRows();
    if (QWidget* old = scroll_->takeWidget())
        old->deleteLater();   // it may be the sender of the signal that got us here
    showText(nameError_, {});
    const NodeRecord* rec = doc_.node(node_);
    empty_->setVisible(rec == nullptr);
    content_->setVisible(rec != nullptr);
    if (!rec)
        return;

    name_->setText(rec->name);
    auto* host = new QWidget;
    auto* grid = new QGridLayout(host);
    grid->setColumnStretch(1, 1);
    if (const NodeTypeInfo* t = doc_.typeOf(node_)) {
        type_->setText(t->displayName.isEmpty() || t->displayName == t->typeName
                           ? t->typeName
                           : QStringLiteral("%1 (%2)").arg(t->displayName, t->typeName));
        showText(category_, t->category.isEmpty() ? QString() : tr("Category: %1").arg(t->category));
        showText(description_, t->description);
        showText(warning_, {});
        for (const ParamSpec& spec : t->params)
            addParamRow(grid, spec);
        if (t->params.empty()) {
            auto* none = new QLabel(tr("No parameters"), host);
            none->setEnabled(false);
            grid->addWidget(none, 0, 0, 1, 3);
        }
    } else {
        type_->setText(rec->type);
        showText(category_, {});
        showText(description_, {});
        showText(warning_, tr("Node type '%1' is not registered (is its plugin loaded?). Its saved parameters are "
                              "shown read-only and are kept as they are when the graph is saved.")
                               .arg(rec->type));
        for (auto it = rec->params.cbegin(); it != rec->params.cend(); ++it)
            addReadOnlyRow(grid, it.key(), it.value());
    }
    grid->setRowStretch(grid->rowCount(), 1);
    scroll_->setWidget(host);
    updateDriven();
    updateProblem();
}

void Inspector::addParamRow(QGridLayout* grid, const ParamSpec& spec)
{
    QWidget* host = grid->parentWidget();
    const int r = grid->rowCount();
    Row row;
    row.param = spec.name;
    row.label = new QLabel(spec.name, host);
    row.label->setObjectName(QStringLiteral("label:") + spec.name);
    row.label->setToolTip(spec.description);
    row.editor = createParamEditor(spec, host);
    row.editor->setValue(doc_.paramValue(node_, spec.name));
    row.reset = new QToolButton(host);
    row.reset->setObjectName(QStringLiteral("reset:") + spec.name);
    row.reset->setText(QStringLiteral("\u21ba"));
    row.reset->setAutoRaise(true);
    const auto def = checkParamValue(spec, spec.defaultValue, nullptr);
    row.reset->setToolTip(tr("Reset to default (%1)").arg(def ? paramValueText(*def) : QString()));
    row.error = redLabel(QStringLiteral("error:") + spec.name, host);
    grid->addWidget(row.label, r, 0);
    grid->addWidget(row.editor, r, 1);
    grid->addWidget(row.reset, r, 2);
    grid->addWidget(row.error, r + 1, 1, 1, 2);

    const QString name = spec.name;
    connect(row.editor, &ParamEditor::edited, this, [this, name](const QVariant& v) { commitParam(name, v); });
    connect(row.editor, &ParamEditor::gestureStarted, this, [this, name] { beginGesture(name); });
    connect(row.editor, &ParamEditor::gestureFinished, this, &Inspector::endGesture);
    connect(row.editor, &ParamEditor::browseRequested, this, [this, name] { browseFile(name); });
    connect(row.reset, &QToolButton::clicked, this, [this, name] { resetParam(name); });
    row.label->setContextMenuPolicy(Qt::CustomContextMenu);
    connect(row.label, &QLabel::customContextMenuRequested, this, [this, name](const QPoint& pos) {
        const Row* r = findRow(name);
        if (!r)
            return;
        const NodeId target = node_;
        QMenu menu;
        QAction* reset = menu.addAction(r->reset->toolTip());
        reset->setEnabled(r->reset->isEnabled());
        // exec() runs an event loop: reset only if the same node is still shown.
        if (menu.exec(r->label->mapToGlobal(pos)) == reset && node_ == target)
            resetParam(name);
    });
    rows_.push_back(row);
    updateReset(rows_.back());
}

void Inspector::addReadOnlyRow(QGridLayout* grid, const QString& param, const QVariant& value)
{
    QWidget* host = grid->parentWidget();
    const int r = grid->rowCount();
    Row row;
    row.param = param;
    row.label = new QLabel(param, host);
    row.label->setObjectName(QStringLiteral("label:") + param);
    row.readOnly = new QLineEdit(paramValueText(value), host);
    row.readOnly->setObjectName(QStringLiteral("readonly:") + param);
    row.readOnly->setReadOnly(true);
    grid->addWidget(row.label, r, 0);
    grid->addWidget(row.readOnly, r, 1, 1, 2);
    rows_.push_back(row);
}

Inspector::Row* Inspector::findRow(const QString& param)
{
    for (Row& r : rows_)
        if (r.param == param)
            return &r;
    return nullptr;
}

const Inspector::Row* Inspector::findRow(const QString& param) const
{
    return const_cast<Inspector*>(this)->findRow(param);
}

ParamEditor* Inspector::editor(const QString& param) const
{
    const Row* r = findRow(param);
    return r ? r->editor : nullptr;
}

QString Inspector::paramError(const QString& param) const
{
    const Row* r = findRow(param);
    return r && r->error ? r->error->text() : QString();
}

QString Inspector::nameError() const
{
    return nameError_->text();
}

QString Inspector::problemText() const
{
    return problem_->text();
}

void Inspector::setRowError(Row& row, const QString& error)
{
    if (row.error)
        showText(row.error, error);
}

void Inspector::updateReset(Row& row)
{
    if (!row.reset)
        return;
    const NodeTypeInfo* t = doc_.typeOf(node_);
    const ParamSpec* spec = t ? t->param(row.param) : nullptr;
    const auto def = spec ? checkParamValue(*spec, spec->defaultValue, nullptr) : std::nullopt;
    row.reset->setEnabled(def && row.editor->isEnabled() && doc_.paramValue(node_, row.param) != *def);
}

void Inspector::updateDriven()
{
    const NodeTypeInfo* t = doc_.typeOf(node_);
    if (!t)
        return;
    for (Row& row : rows_) {
        if (!row.editor || t->inputIndex(row.param) < 0)
            continue;
        bool driven = false;
        for (const Link& l : doc_.links())
            driven = driven || (l.toNode == node_ && l.toPort == row.param);
        row.editor->setEnabled(!driven);
        row.label->setEnabled(!driven);
        const QString note = tr("Input '%1' is connected: the link drives it, this value applies while it is not.")
                                 .arg(row.param);
        row.label->setToolTip(driven ? row.editor->spec().description + QStringLiteral("\n") + note
                                     : row.editor->spec().description);
        updateReset(row);
    }
}

void Inspector::updateProblem()
{
    QStringList lines;
    if (runtime_ && node_ != kInvalidNode) {
        for (const CompileError& e : runtime_->lastErrors())
            if (e.node == node_)
                lines << tr("Not running: %1").arg(e.message);
        if (const auto status = runtime_->status())
            if (const NodeStatus* s = status->find(node_); s && !s->problem.isEmpty())
                lines << s->problem;
    }
    showText(problem_, lines.join(QLatin1Char('\n')));
}

void Inspector::commitName()
{
    name_->setModified(false);   // committed (or refused and reset): Ctrl+Z is the document's
    const NodeRecord* rec = doc_.node(node_);
    if (!rec)
        return;
    const QString text = name_->text().trimmed();
    // editingFinished comes again on focus-out: an unchanged name keeps the message.
    if (text == rec->name)
        return;
    QString why;
    if (doc_.renameNode(node_, text, &why)) {
        showText(nameError_, {});
    } else {
        showText(nameError_, why);
        name_->setText(rec->name);
    }
}

bool Inspector::commitParam(const QString& param, const QVariant& value)
{
    const NodeId target = node_;
    // The document checks the value (the one place edits are validated), pushes one
    // step (or a step of the open gesture), and pushes nothing for the value in effect.
    QString error;
    const bool ok = doc_.setParam(target, param, value, &error);
    // The document's signals may have changed what is shown (another node, rebuilt rows).
    if (node_ != target)
        return ok;
    if (Row* row = findRow(param); row && row->editor) {
        if (!ok)
            row->editor->setValue(doc_.paramValue(target, param));
        setRowError(*row, ok ? QString() : error);
        updateReset(*row);
    }
    return ok;
}

bool Inspector::resetParam(const QString& param)
{
    const NodeTypeInfo* t = doc_.typeOf(node_);
    const ParamSpec* spec = t ? t->param(param) : nullptr;
    if (!spec)
        return false;
    return commitParam(param, spec->defaultValue);
}

bool Inspector::browseFile(const QString& param)
{
    const NodeId target = node_;
    const NodeTypeInfo* t = doc_.typeOf(target);
    const ParamSpec* spec = t ? t->param(param) : nullptr;
    if (!spec)
        return false;
    const ParamSpec specCopy = *spec;
    const QString start = fileDialogStart(doc_.paramValue(target, param).toString(), doc_.baseDirectory());
    const QString chosen = fileDialog_ ? fileDialog_(this, specCopy, start) : defaultFileDialog(this, specCopy, start);
    // The dialog ran an event loop: the node may be gone or another one shown.
    if (chosen.isEmpty() || node_ != target)
        return false;
    // A file picked here is the user's own choice: a writer may replace it
    // (nodes/io/output_files.h), where a path that came with the graph file may not.
    nodes::allowOverwriting(QFileInfo(chosen).absoluteFilePath());
    return commitParam(param, storedFilePath(chosen, doc_.baseDirectory()));
}

void Inspector::onParamChanged(NodeId id, const QString& param)
{
    if (id != node_)
        return;
    Row* row = findRow(param);
    if (!doc_.typeOf(id)) {
        // Unknown type: only raw edits change these; show what is there now.
        if (row && row->readOnly && doc_.node(id)->params.contains(param))
            row->readOnly->setText(paramValueText(doc_.node(id)->params.value(param)));
        else
            rebuild();
        return;
    }
    if (!row || !row->editor)
        return;
    row->editor->setValue(doc_.paramValue(id, param));   // emits nothing: no edit goes back
    setRowError(*row, {});
    updateReset(*row);
}

void Inspector::beginGesture(const QString& param)
{
    endGesture();
    const NodeRecord* rec = doc_.node(node_);
    if (!rec)
        return;
    doc_.beginGesture(tr("Set %1.%2").arg(rec->name, param));
    gesture_ = true;
}

void Inspector::endGesture()
{
    if (!gesture_)
        return;
    gesture_ = false;
    doc_.endGesture();
}

} // namespace kg::ui
