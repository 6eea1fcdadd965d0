#include "scope_panel.h"

#include "port_unit.h"
#include "scope_palette.h"
#include "scope_widget.h"

#include "graph/graph_runtime.h"
#include "graph/probe_csv.h"

#include <QFileDialog>
#include <QHBoxLayout>
#include <QListWidget>
#include <QPainter>
#include <QPixmap>
#include <QPushButton>
#include <QSplitter>
#include <QTabWidget>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

namespace kg::ui {

// One tab: the scope's probe list and buttons beside its ScopeWidget.
class ScopePage : public QWidget {
public:
    explicit ScopePage(QWidget* parent) : QWidget(parent)
    {
        auto* side = new QWidget(this);
        list_ = new QListWidget(side);
        list_->setObjectName(QStringLiteral("scopeProbes"));
        removeFromScope_ = new QPushButton(tr("Remove from Scope"), side);
        removeFromScope_->setObjectName(QStringLiteral("removeFromScope"));
        removeFromScope_->setToolTip(
            tr("Hide the probe in this scope; in the last scope that shows it, remove the probe from the graph"));
        removeProbe_ = new QPushButton(tr("Remove Probe"), side);
        removeProbe_->setObjectName(QStringLiteral("removeProbe"));
        removeProbe_->setToolTip(tr("Remove the probe from the graph (the stream keeps running)"));
        export_ = new QPushButton(tr("Export CSV…"), side);
        export_->setObjectName(QStringLiteral("exportCsv"));
        export_->setToolTip(tr("The scope's buffer, as kinegraph-cli run --probe-out writes it"));
        auto* sideLayout = new QVBoxLayout(side);
        sideLayout->setContentsMargins(0, 0, 0, 0);
        sideLayout->addWidget(list_, 1);
        sideLayout->addWidget(removeFromScope_);
        sideLayout->addWidget(removeProbe_);
        sideLayout->addWidget(export_);
        scope_ = new ScopeWidget(this);
        auto* split = new QSplitter(Qt::Horizontal, this);
        split->addWidget(side);
        split->addWidget(scope_);
        split->setStretchFactor(1, 1);
        split->setSizes({190, 800});
        auto* layout = new QVBoxLayout(this);
        layout->setContentsMargins(2, 2, 2, 2);
        layout->addWidget(split);
    }

    // The list again from the model (after the scope's probes changed).
    void rebuildList()
    {
        list_->clear();
        const ScopeModel& m = scope_->model();
        int trace = 0;
        for (const ScopeProbe& p : m.probes()) {
            QPixmap swatch(12, 12);
            swatch.fill(p.channels.isState ? scope_palette::state(1) : scope_palette::trace(trace));
            auto* item = new QListWidgetItem(QIcon(swatch), p.channels.isState ? tr("%1 (states)").arg(p.label) : p.label);
            item->setToolTip(tr("%1 channel(s)").arg(p.channels.channels.size()));
            list_->addItem(item);
            trace += int(p.channels.channels.size());
        }
        if (list_->count() > 0)
            list_->setCurrentRow(list_->count() - 1);
    }
    // The probe selected in the list; nullptr when none.
    const ScopeProbe* selected() const
    {
        const int row = list_->currentRow();
        const auto& probes = scope_->model().probes();
        return row >= 0 && row < int(probes.size()) ? &probes[size_t(row)] : nullptr;
    }

    ScopeWidget* scope_ = nullptr;
    QListWidget* list_ = nullptr;
    QPushButton* removeFromScope_ = nullptr;
    QPushButton* removeProbe_ = nullptr;
    QPushButton* export_ = nullptr;
};

ScopePanel::ScopePanel(GraphDocument& doc, QWidget* parent) : QWidget(parent), doc_(doc)
{
    tabs_ = new QTabWidget(this);
    tabs_->setObjectName(QStringLiteral("scopeTabs"));
    tabs_->setDocumentMode(true);
    auto* add = new QToolButton(tabs_);
    add->setObjectName(QStringLiteral("newScope"));
    add->setText(tr("New Scope"));
    QObject::connect(add, &QToolButton::clicked, this, [this] { newScope(); });
    tabs_->setCornerWidget(add, Qt::TopRightCorner);
    QObject::connect(tabs_, &QTabWidget::currentChanged, this, [this] { refresh(); });
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(tabs_);

    newScope();
    for (const ProbeRef& p : doc_.probes())
        probeAdded(p.node, p.port);
    QObject::connect(&doc_, &GraphDocument::probeAdded, this, &ScopePanel::probeAdded);
    QObject::connect(&doc_, &GraphDocument::probeRemoved, this, &ScopePanel::probeRemoved);
    QObject::connect(&doc_, &GraphDocument::nodeRenamed, this, &ScopePanel::nodeRenamed);
}

ScopePanel::~ScopePanel() = default;

// ---- scopes ---------------------------------------------------------------------------------

int ScopePanel::scopeCount() const { return tabs_->count(); }
ScopePage* ScopePanel::page(int index) const { return static_cast<ScopePage*>(tabs_->widget(index)); }
ScopeWidget* ScopePanel::scope(int index) const { return index >= 0 && index < scopeCount() ? page(index)->scope_ : nullptr; }
int ScopePanel::currentIndex() const { return tabs_->currentIndex(); }
void ScopePanel::setCurrentIndex(int index) { tabs_->setCurrentIndex(index); }

ScopeWidget* ScopePanel::newScope()
{
    auto* p = new ScopePage(tabs_);
    if (runtime_)
        p->scope_->setFrameRate(runtime_->rate());
    QObject::connect(p->removeFromScope_, &QPushButton::clicked, this, [this, p] {
        if (const ScopeProbe* s = p->selected())
            removeFromScope(tabs_->indexOf(p), s->ref);
    });
    QObject::connect(p->removeProbe_, &QPushButton::clicked, this, [this, p] {
        if (const ScopeProbe* s = p->selected()) {
            const ProbeRef ref = s->ref;   // the removal deletes *s
            doc_.removeProbe(ref.node, ref.port);
        }
    });
    QObject::connect(p->export_, &QPushButton::clicked, this, [this, p] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Export scope"), QString(), tr("CSV (*.csv)"));
        QString why;
        if (path.isEmpty())
            return;
        if (exportCsv(tabs_->indexOf(p), path, &why))
            say(tr("Scope exported to %1").arg(path));
        else
            say(why);
    });
    tabs_->addTab(p, tr("Scope %1").arg(++scopesMade_));
    tabs_->setCurrentWidget(p);
    return p->scope_;
}

// ---- probes ---------------------------------------------------------------------------------

bool ScopePanel::addToScope(int index, const ProbeRef& ref, QString* error)
{
    ScopeWidget* s = scope(index);
    const NodeTypeInfo* t = doc_.typeOf(ref.node);
    const int out = t ? t->outputIndex(ref.port) : -1;
    const QString label = doc_.describePort(ref.node, ref.port);
    QString why;
    if (!s)
        why = tr("no scope %1").arg(index + 1);
    else if (out < 0)
        why = tr("%1: not an output of a known node type (is its plugin loaded?)").arg(label);
    else if (s->model().addProbe(ref, label, t->outputs[size_t(out)].type, outputUnit(*t, out), &why)) {
        s->probesChanged();
        page(index)->rebuildList();
        pointAtHistories(s);
        s->refresh();
        return true;
    }
    if (error)
        *error = why;
    return false;
}

bool ScopePanel::showInScope(NodeId node, const QString& port, QString* error)
{
    QString why;
    bool ok = false;
    if (!doc_.hasProbe(node, port))
        ok = doc_.addProbe(node, port, &why) && scope(currentIndex())->model().indexOf({node, port}) >= 0;
    else
        ok = addToScope(currentIndex(), {node, port}, &why);
    if (!ok && why.isEmpty())
        why = lastMessage_;   // probeAdded refused it and said why
    if (!ok && error)
        *error = why;
    return ok;
}

bool ScopePanel::removeFromScope(int index, const ProbeRef& ref)
{
    const ScopeWidget* s = scope(index);
    if (!s || s->model().indexOf(ref) < 0)
        return false;
    for (int i = 0; i < scopeCount(); ++i)
        if (i != index && scope(i)->model().indexOf(ref) >= 0)
            return hideInScope(index, ref);   // another scope still shows it
    if (doc_.removeProbe(ref.node, ref.port))
        return true;   // probeRemoved took it off this scope
    return hideInScope(index, ref);
}

bool ScopePanel::hideInScope(int index, const ProbeRef& ref)
{
    ScopeWidget* s = scope(index);
    if (!s || !s->model().removeProbe(ref))
        return false;
    s->probesChanged();
    page(index)->rebuildList();
    return true;
}

QList<ProbeRef> ScopePanel::probesOf(int index) const
{
    QList<ProbeRef> out;
    if (const ScopeWidget* s = scope(index))
        for (const ScopeProbe& p : s->model().probes())
            out << p.ref;
    return out;
}

void ScopePanel::probeAdded(NodeId node, const QString& port)
{
    const ProbeRef ref{node, port};
    // A probe that comes back in the same edit (Replace With removes and re-adds a
    // node's probes) returns to the scopes it was in; a new one goes to the current.
    QList<int> scopes{currentIndex()};
    for (qsizetype i = 0; i < justRemoved_.size(); ++i)
        if (justRemoved_[i].first == ref) {
            scopes = justRemoved_[i].second;
            justRemoved_.removeAt(i);
            break;
        }
    for (int s : scopes) {
        QString why;
        if (s < scopeCount() && !addToScope(s, ref, &why))
            say(tr("Scope: %1").arg(why));
    }
}

void ScopePanel::probeRemoved(NodeId node, const QString& port)
{
    const ProbeRef ref{node, port};
    QList<int> had;
    for (int i = 0; i < scopeCount(); ++i)
        if (scope(i)->model().indexOf(ref) >= 0) {
            had << i;
            hideInScope(i, ref);
        }
    if (had.isEmpty())
        return;
    if (justRemoved_.isEmpty())   // forgotten once the edit is over (the next event-loop pass)
        QTimer::singleShot(0, this, [this] { justRemoved_.clear(); });
    justRemoved_.append({ref, had});
}

void ScopePanel::nodeRenamed(NodeId node)
{
    for (int i = 0; i < scopeCount(); ++i) {
        ScopeModel& m = scope(i)->model();
        bool any = false;
        for (const ScopeProbe& p : std::vector<ScopeProbe>(m.probes()))
            if (p.ref.node == node) {
                m.setLabel(p.ref, doc_.describePort(p.ref.node, p.ref.port));
                any = true;
            }
        if (any) {
            scope(i)->probesChanged();
            page(i)->rebuildList();
        }
    }
}

void ScopePanel::say(const QString& text)
{
    lastMessage_ = text;
    emit message(text);
}

// ---- data -----------------------------------------------------------------------------------

GraphRuntime* ScopePanel::runtime() const { return runtime_.data(); }

void ScopePanel::setRuntime(GraphRuntime* runtime)
{
    QObject::disconnect(statusConnection_);
    QObject::disconnect(rateConnection_);
    runtime_ = runtime;
    for (int i = 0; i < scopeCount(); ++i) {
        ScopeWidget* s = scope(i);
        s->model().clearSources();
        s->resetData();
        if (runtime)
            s->setFrameRate(runtime->rate());
    }
    if (runtime) {
        statusConnection_ = QObject::connect(runtime, &GraphRuntime::statusChanged, this, &ScopePanel::refresh);
        // The rate changes under a running graph: the histories go on (kept by the
        // runtime), only the frame rate the scopes read them at changes.
        rateConnection_ = QObject::connect(runtime, &GraphRuntime::rateChanged, this, [this](double hz) {
            for (int i = 0; i < scopeCount(); ++i)
                scope(i)->setFrameRate(hz);
        });
    }
    refresh();
}

void ScopePanel::pointAtHistories(ScopeWidget* s)
{
    ScopeModel& m = s->model();
    if (!runtime_) {
        m.clearSources();
        return;
    }
    for (const ScopeProbe& p : m.probes()) {
        const std::shared_ptr<ProbeRing> ring = runtime_->ring(p.ref.node, p.ref.port);
        m.setSource(p.ref, runtime_->history(p.ref.node, p.ref.port), ring ? ring->dropped() : 0);
    }
}

void ScopePanel::refresh()
{
    // Every scope's sources, so none keeps a pointer to a history that went; only
    // the scope on screen copies and redraws (the others catch up when shown).
    for (int i = 0; i < scopeCount(); ++i)
        pointAtHistories(scope(i));
    if (ScopeWidget* s = scope(currentIndex()))
        s->refresh();
}

bool ScopePanel::exportCsv(int index, const QString& path, QString* error)
{
    ScopeWidget* s = scope(index);
    auto fail = [error](const QString& why) {
        if (error)
            *error = why;
        return false;
    };
    if (!s)
        return fail(tr("%1: no scope %2").arg(path).arg(index + 1));
    if (s->model().probes().empty())
        return fail(tr("%1: the scope shows no probe to export").arg(path));
    if (!runtime_)
        return fail(tr("%1: nothing recorded (the graph is not running)").arg(path));
    std::vector<ProbeHistoryColumn> columns;
    for (const ScopeProbe& p : s->model().probes())
        columns.push_back({doc_.describePort(p.ref.node, p.ref.port), runtime_->history(p.ref.node, p.ref.port)});
    return writeProbeHistoriesCsv(path, columns, error);
}

} // namespace kg::ui
