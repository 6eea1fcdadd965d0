#include "node_palette.h"

#include "node_geometry.h"
#include "type_colors.h"

#include "graph/node_registry.h"
#include "graph/value_types.h"

#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace kg::ui {
namespace {

bool hasPort(const NodeTypeInfo& t, const PortFilter& f)
{
    for (const PortSpec& p : f.wantInput ? t.inputs : t.outputs)
        if (valueTypeName(p.type) == f.typeName)
            return true;
    return false;
}

} // namespace

QString pluginMark(const NodeRegistry& registry, const QString& typeName)
{
    const NodeLibraryInfo* library = registry.libraryInfoOf(typeName);
    if (!library || !library->isPlugin())
        return {};
    return QStringLiteral("plugin %1 %2").arg(library->name, library->version);
}

QString typeToolTip(const NodeRegistry& registry, const QString& typeName)
{
    const NodeTypeInfo* t = registry.find(typeName);
    if (!t)
        return {};
    QString tip = QStringLiteral("<b>%1</b><br>%2").arg(typeName.toHtmlEscaped(), t->description.toHtmlEscaped());
    const NodeLibraryInfo* library = registry.libraryInfoOf(typeName);
    if (library && library->isPlugin())
        tip += QStringLiteral("<br><i>Plugin %1 %2</i><br>%3")
                   .arg(library->name.toHtmlEscaped(), library->version.toHtmlEscaped(), library->file.toHtmlEscaped());
    return tip;
}

QStringList matchNodeTypes(const NodeRegistry& registry, const QString& query, const PortFilter& filter)
{
    const QStringList words = query.simplified().split(QLatin1Char(' '), Qt::SkipEmptyParts);
    struct Hit {
        int rank;
        QString type;
    };
    std::vector<Hit> hits;
    for (const QString& name : registry.typeNames()) {
        const NodeTypeInfo* t = registry.find(name);
        if (!t || (filter.active() && !hasPort(*t, filter)))
            continue;
        int rank = 0;
        bool all = true;
        for (const QString& w : words) {
            const bool inName = t->typeName.contains(w, Qt::CaseInsensitive) || t->displayName.contains(w, Qt::CaseInsensitive);
            const bool inRest = t->category.contains(w, Qt::CaseInsensitive) || t->description.contains(w, Qt::CaseInsensitive)
                || pluginMark(registry, name).contains(w, Qt::CaseInsensitive);
            if (!inName && !inRest) {
                all = false;
                break;
            }
            const bool prefix = t->displayName.startsWith(w, Qt::CaseInsensitive)
                || t->typeName.section(QLatin1Char('.'), -1).startsWith(w, Qt::CaseInsensitive);
            rank += prefix ? 0 : inName ? 1 : 3;
        }
        if (all)
            hits.push_back({rank, name});
    }
    std::stable_sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) { return a.rank < b.rank; });
    QStringList out;
    for (const Hit& h : hits)
        out << h.type;
    return out;
}

NodePalette::NodePalette(const NodeRegistry& registry, QWidget* parent)
    : QFrame(parent, Qt::Popup), registry_(registry), search_(new QLineEdit(this)), list_(new QListWidget(this))
{
    setFrameShape(QFrame::StyledPanel);
    setObjectName(QStringLiteral("nodePalette"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->setSpacing(3);
    search_->setPlaceholderText(tr("Search nodes…"));
    search_->setClearButtonEnabled(true);
    layout->addWidget(search_);
    layout->addWidget(list_, 1);
    // What the highlighted type does, under the list (Houdini's Tab menu shows it in
    // a tooltip; a pane reads without hovering).
    description_ = new QLabel(this);
    description_->setObjectName(QStringLiteral("paletteDescription"));
    description_->setWordWrap(true);
    description_->setTextFormat(Qt::RichText);
    description_->setMinimumHeight(3 * description_->fontMetrics().height() + 8);
    description_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    description_->setStyleSheet(QStringLiteral("color: #b8bcc4; padding: 3px;"));
    layout->addWidget(description_);
    list_->setUniformItemSizes(true);
    resize(380, 420);
    search_->installEventFilter(this);
    QObject::connect(search_, &QLineEdit::textChanged, this, &NodePalette::refill);
    QObject::connect(list_, &QListWidget::itemActivated, this, [this] { choose(); });
    QObject::connect(list_, &QListWidget::itemClicked, this, [this] { choose(); });
    QObject::connect(list_, &QListWidget::currentRowChanged, this, [this] {
        const QListWidgetItem* item = list_->currentItem();
        const NodeTypeInfo* t = item ? registry_.find(item->data(Qt::UserRole).toString()) : nullptr;
        description_->setText(t ? QStringLiteral("<b>%1</b> <span style='color:#80848c'>%2</span><br>%3")
                                      .arg(t->displayName.toHtmlEscaped(), t->typeName.toHtmlEscaped(), t->description.toHtmlEscaped())
                                : QString());
    });
}

void NodePalette::popup(const QPoint& globalPos, const PortFilter& filter)
{
    filter_ = filter;
    chosen_ = false;
    search_->clear();
    refill();
    move(globalPos);
    show();
    raise();
    activateWindow();
    search_->setFocus(Qt::PopupFocusReason);
}

void NodePalette::setQuery(const QString& text) { search_->setText(text); }

void NodePalette::refill()
{
    list_->clear();
    for (const QString& name : matchNodeTypes(registry_, search_->text(), filter_)) {
        const NodeTypeInfo* t = registry_.find(name);
        const QString mark = pluginMark(registry_, name);
        const QString text = QStringLiteral("%1    %2").arg(t->displayName, t->category);
        auto* item = new QListWidgetItem(mark.isEmpty() ? text : QStringLiteral("%1    (%2)").arg(text, mark), list_);
        item->setData(Qt::UserRole, name);
        item->setToolTip(typeToolTip(registry_, name));
        item->setForeground(QColor(0xe0, 0xe2, 0xe6));
        QPixmap swatch(10, 10);
        swatch.fill(categoryColor(t->category));
        item->setIcon(QIcon(swatch));
    }
    if (list_->count() > 0)
        list_->setCurrentRow(0);
}

QStringList NodePalette::listedTypes() const
{
    QStringList out;
    for (int i = 0; i < list_->count(); ++i)
        out << list_->item(i)->data(Qt::UserRole).toString();
    return out;
}

QString NodePalette::currentType() const
{
    const QListWidgetItem* item = list_->currentItem();
    return item ? item->data(Qt::UserRole).toString() : QString();
}

void NodePalette::choose()
{
    const QString type = currentType();
    if (type.isEmpty())
        return;
    chosen_ = true;
    hide();
    emit typeChosen(type);
}

bool NodePalette::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == search_ && event->type() == QEvent::KeyPress) {
        auto* key = static_cast<QKeyEvent*>(event);
        const int row = list_->currentRow();
        switch (key->key()) {
        case Qt::Key_Down:
            list_->setCurrentRow(std::min(row + 1, list_->count() - 1));
            return true;
        case Qt::Key_Up:
            list_->setCurrentRow(std::max(row - 1, 0));
            return true;
        case Qt::Key_Return:
        case Qt::Key_Enter:
            choose();
            return true;
        case Qt::Key_Escape:
            hide();
            return true;
        default:
            break;
        }
    }
    return QFrame::eventFilter(watched, event);
}

void NodePalette::hideEvent(QHideEvent* event)
{
    QFrame::hideEvent(event);
    if (!chosen_)
        emit dismissed();
}

} // namespace kg::ui
