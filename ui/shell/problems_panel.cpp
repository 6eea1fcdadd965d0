#include "problems_panel.h"

#include "graph/graph_document.h"

#include <QDateTime>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QSplitter>
#include <QVBoxLayout>

namespace kg::ui {
namespace {

constexpr int kNodeRole = Qt::UserRole + 1;

} // namespace

ProblemsPanel::ProblemsPanel(const GraphDocument& doc, QWidget* parent)
    : QWidget(parent), doc_(doc), list_(new QListWidget(this)), log_(new QPlainTextEdit(this))
{
    setObjectName(QStringLiteral("problemsPanel"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    auto* split = new QSplitter(Qt::Horizontal, this);
    split->addWidget(list_);
    split->addWidget(log_);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);
    layout->addWidget(split);
    log_->setReadOnly(true);
    log_->setMaximumBlockCount(2000);
    log_->setPlaceholderText(tr("Log"));
    QObject::connect(list_, &QListWidget::itemActivated, this, [this](QListWidgetItem* item) {
        const NodeId id = item->data(kNodeRole).toInt();
        if (id != kInvalidNode)
            emit nodeActivated(id);
    });
    refill();
}

void ProblemsPanel::setCompileErrors(const QList<CompileError>& errors)
{
    errors_ = errors;
    refill();
}

void ProblemsPanel::setStatus(const std::shared_ptr<const NodeStatusSnapshot>& status)
{
    // Refill only when what is listed changes (the status arrives several times a second).
    QStringList before;
    if (status_)
        for (const NodeStatus& s : status_->nodes)
            before << s.problem;
    QStringList after;
    if (status)
        for (const NodeStatus& s : status->nodes)
            after << s.problem;
    status_ = status;
    if (before != after)
        refill();
}

void ProblemsPanel::log(const QString& message)
{
    log_->appendPlainText(QStringLiteral("%1  %2").arg(QTime::currentTime().toString(QStringLiteral("HH:mm:ss")), message));
}

int ProblemsPanel::problemCount() const
{
    int n = 0;
    for (int i = 0; i < list_->count(); ++i)
        n += list_->item(i)->data(kNodeRole).isValid() ? 1 : 0;
    return n;
}

QStringList ProblemsPanel::lines() const
{
    QStringList out;
    for (int i = 0; i < list_->count(); ++i)
        out << list_->item(i)->text();
    return out;
}

void ProblemsPanel::refill()
{
    list_->clear();
    auto add = [this](const QString& kind, const QString& text, NodeId node, const QColor& color) {
        auto* item = new QListWidgetItem(QStringLiteral("%1  %2").arg(kind, text), list_);
        item->setData(kNodeRole, node);
        item->setForeground(color);
        item->setToolTip(text);
    };
    for (const CompileError& e : errors_)
        add(tr("error"), e.message, e.node, QColor(0xe5, 0x48, 0x48));
    if (status_)
        for (const NodeStatus& s : status_->nodes)
            if (!s.problem.isEmpty()) {
                const NodeRecord* r = doc_.node(s.id);
                for (const QString& line : s.problem.split(QLatin1Char('\n')))   // one row per problem
                    add(tr("problem"), QStringLiteral("%1: %2").arg(r ? r->name : QString::number(s.id), line), s.id,
                        QColor(0xe8, 0x8a, 0x39));
            }
    for (NodeId id : doc_.nodeIds())
        if (!doc_.typeOf(id))
            add(tr("warning"),
                QStringLiteral("%1: unknown type %2 (plugin not loaded); kept as saved").arg(doc_.node(id)->name, doc_.node(id)->type),
                id, QColor(0xe8, 0xb3, 0x39));
    if (list_->count() == 0) {
        auto* item = new QListWidgetItem(tr("No problems"), list_);
        item->setForeground(QColor(0x8a, 0xc0, 0x8a));
    }
}

QString ProblemsPanel::logText() const { return log_->toPlainText(); }

} // namespace kg::ui
