#include "palette_panel.h"

#include "graph_view.h"
#include "node_palette.h"
#include "type_colors.h"

#include "graph/node_registry.h"

#include <QDrag>
#include <QGridLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMimeData>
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
    // Column 1 marks a plugin's types with their library and version.
    tree_->setColumnCount(2);
    tree_->setHeaderHidden(true);
    tree_->header()->setStretchLastSection(false);
    tree_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
    tree_->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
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
            const QString mark = pluginMark(registry_, t);
            auto* item = new QTreeWidgetItem(group, {info->displayName, mark});
            item->setData(0, kTypeRole, t);
            item->setToolTip(0, typeToolTip(registry_, t));
            if (!mark.isEmpty()) {
                item->setToolTip(1, item->toolTip(0));
                item->setForeground(1, QColor(0xa8, 0xab, 0xb3));
                QFont italic = item->font(1);
                italic.setItalic(true);
                item->setFont(1, italic);
            }
            item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsDragEnabled);
        }
    }
    tree_->expandAll();
}

} // namespace kg::ui
