#include "palette_panel.h"

#include "graph_view.h"
#include "node_palette.h"
#include "type_colors.h"

#include "graph/node_registry.h"

#include <QApplication>
#include <QDrag>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMimeData>
#include <QPainter>
#include <QStyledItemDelegate>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <map>

namespace kg::ui {
namespace {

constexpr int kTypeRole = Qt::UserRole + 1;

// A tree whose type items drag out as node types.
class TypeTree : public QTreeWidget {
public:
    using QTreeWidget::QTreeWidget;

protected:
    QStringList mimeTypes() const override { return {QLatin1String(kNodeTypeMimeType)}; }
    QMimeData* mimeData(const QList<QTreeWidgetItem*>& items) const override
    {
        if (items.isEmpty() || items.first()->data(0, kTypeRole).toString().isEmpty())
            return nullptr;
        auto* mime = new QMimeData;
        mime->setData(QLatin1String(kNodeTypeMimeType), items.first()->data(0, kTypeRole).toString().toUtf8());
        return mime;
    }
};

// Paints an item as the tree does and, when it carries a plugin mark
// (PalettePanel::kPluginMarkRole), the mark under its name in a smaller, muted italic,
// elided only when the dock is narrower than the mark.
class PluginMarkDelegate : public QStyledItemDelegate {
public:
    using QStyledItemDelegate::QStyledItemDelegate;

    QSize sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const override
    {
        QSize size = QStyledItemDelegate::sizeHint(option, index);
        if (!index.data(PalettePanel::kPluginMarkRole).toString().isEmpty())
            size.rheight() += QFontMetrics(markFont(option.font)).height();
        return size;
    }

    void paint(QPainter* painter, const QStyleOptionViewItem& option, const QModelIndex& index) const override
    {
        const QString mark = index.data(PalettePanel::kPluginMarkRole).toString();
        if (mark.isEmpty()) {
            QStyledItemDelegate::paint(painter, option, index);
            return;
        }
        QStyleOptionViewItem o(option);
        initStyleOption(&o, index);
        const QWidget* widget = o.widget;
        QStyle* style = widget ? widget->style() : QApplication::style();
        style->drawPrimitive(QStyle::PE_PanelItemViewItem, &o, painter, widget);   // the whole row's background
        const QFont small = markFont(o.font);
        const int markHeight = QFontMetrics(small).height();
        QStyleOptionViewItem name(o);
        name.rect.setBottom(o.rect.bottom() - markHeight);
        style->drawControl(QStyle::CE_ItemViewItem, &name, painter, widget);
        const int left = style->subElementRect(QStyle::SE_ItemViewItemText, &name, widget).left();
        const QRect markRect(left, name.rect.bottom() - 1, o.rect.right() - left - 2, markHeight);
        painter->save();
        painter->setFont(small);
        painter->setPen(o.state & QStyle::State_Selected ? o.palette.color(QPalette::HighlightedText) : QColor(0x9a, 0x9e, 0xa8));
        painter->drawText(markRect, Qt::AlignLeft | Qt::AlignTop,
                          QFontMetrics(small).elidedText(mark, Qt::ElideRight, markRect.width()));
        painter->restore();
    }

private:
    static QFont markFont(QFont f)
    {
        f.setItalic(true);
        f.setPointSizeF(f.pointSizeF() * 0.85);
        return f;
    }
};

QPixmap swatch(const QColor& c, int size = 10)
{
    QPixmap p(size, size);
    p.fill(c);
    return p;
}

} // namespace

PalettePanel::PalettePanel(const NodeRegistry& registry, QWidget* parent)
    : QWidget(parent), registry_(registry), search_(new QLineEdit(this)), tree_(new TypeTree(this))
{
    setObjectName(QStringLiteral("palettePanel"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    search_->setPlaceholderText(tr("Filter node types…"));
    search_->setClearButtonEnabled(true);
    layout->addWidget(search_);
    tree_->setHeaderHidden(true);
    // A plugin's type shows its library and version on a second, muted line.
    tree_->setUniformRowHeights(false);
    tree_->setItemDelegate(new PluginMarkDelegate(tree_));
    tree_->setDragEnabled(true);
    tree_->setDragDropMode(QAbstractItemView::DragOnly);
    tree_->setRootIsDecorated(true);
    layout->addWidget(tree_, 1);

    auto* legendTitle = new QLabel(tr("Wire types"), this);
    legendTitle->setStyleSheet(QStringLiteral("color: #a8abb3; font-weight: bold;"));
    layout->addWidget(legendTitle);
    auto* legend = new QGridLayout;
    legend->setHorizontalSpacing(6);
    legend->setVerticalSpacing(2);
    const QList<LegendEntry> entries = typeLegend();
    for (int i = 0; i < entries.size(); ++i) {
        auto* chip = new QLabel(this);
        chip->setPixmap(swatch(entries[i].color, 12));
        auto* name = new QLabel(entries[i].typeName, this);
        legend->addWidget(chip, i / 2, (i % 2) * 2);
        legend->addWidget(name, i / 2, (i % 2) * 2 + 1);
    }
    legend->setColumnStretch(1, 1);
    legend->setColumnStretch(3, 1);
    layout->addLayout(legend);

    QObject::connect(search_, &QLineEdit::textChanged, this, &PalettePanel::refill);
    QObject::connect(tree_, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem* item) {
        const QString type = item->data(0, kTypeRole).toString();
        if (!type.isEmpty())
            emit typeActivated(type);
    });
    refill();
}

void PalettePanel::refill()
{
    tree_->clear();
    const QStringList types = matchNodeTypes(registry_, search_->text());
    std::map<QString, QStringList> byCategory;
    for (const QString& t : types)
        byCategory[registry_.find(t)->category] << t;
    for (auto& [category, list] : byCategory) {
        auto* group = new QTreeWidgetItem(tree_, {category});
        group->setIcon(0, QIcon(swatch(categoryColor(category))));
        group->setFlags(Qt::ItemIsEnabled);
        list.sort();
        for (const QString& t : list) {
            const NodeTypeInfo* info = registry_.find(t);
            auto* item = new QTreeWidgetItem(group, {info->displayName});
            item->setData(0, kTypeRole, t);
            item->setData(0, kPluginMarkRole, pluginMark(registry_, t));
            item->setToolTip(0, typeToolTip(registry_, t));
            item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsDragEnabled);
        }
    }
    tree_->expandAll();
}

} // namespace kg::ui
