// GraphView's subnetwork actions, menu and breadcrumb (graph_view.h).
#include "graph_view.h"

#include "subnet_breadcrumb.h"
#include "subnet_item.h"

#include "graph/graph_fragment.h"
#include "graph/subnetwork_commands.h"

#include <QAction>
#include <QInputDialog>
#include <QLineEdit>
#include <QMenu>

namespace kg::ui {

void GraphView::setupSubnetworks()
{
    collapse_ = makeAction(tr("Collapse into Subnetwork"), QKeySequence(Qt::CTRL | Qt::Key_G), &GraphView::actCollapse);
    explode_ = makeAction(tr("Explode Subnetwork"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_G), &GraphView::actExplode);
    enter_ = makeAction(tr("Enter Subnetwork"), QKeySequence(Qt::Key_I), &GraphView::actEnter);
    leave_ = makeAction(tr("Leave Subnetwork"), QKeySequence(Qt::Key_U), &GraphView::actLeave);
    collapse_->setObjectName(QStringLiteral("collapseSubnetwork"));
    explode_->setObjectName(QStringLiteral("explodeSubnetwork"));

    breadcrumb_ = new SubnetBreadcrumb(this);
    breadcrumb_->move(frameWidth() + 8, frameWidth() + 8);
    breadcrumb_->raise();
    QObject::connect(breadcrumb_, &SubnetBreadcrumb::rootClicked, this, &GraphView::actLeave);

    auto update = [this] {
        const int current = scene_->currentSubnetwork();
        const LayoutSubnetwork* s = scene_->document().subnetwork(current);
        breadcrumb_->setSubnetwork(s ? s->name : QString());
        collapse_->setEnabled(current == 0 && !scene_->selectedNodes().isEmpty());
        explode_->setEnabled(!scene_->selectedSubnetworks().isEmpty());
        enter_->setEnabled(scene_->selectedSubnetworks().size() == 1);
        leave_->setEnabled(current != 0);
    };
    QObject::connect(scene_, &GraphScene::currentSubnetworkChanged, this, update);
    QObject::connect(scene_, &QGraphicsScene::selectionChanged, this, update);
    QObject::connect(&scene_->document(), &GraphDocument::subnetworkChanged, this, update);
    update();
}

void GraphView::actCollapse() { scene_->collapseSelection(); }
void GraphView::actExplode() { scene_->explodeSelection(); }

void GraphView::actEnter()
{
    const QList<int> sel = scene_->selectedSubnetworks();
    if (sel.size() == 1)
        enterSubnetwork(sel.first());
}

void GraphView::actLeave()
{
    const int was = scene_->currentSubnetwork();
    if (was == 0)
        return;
    scene_->leaveSubnetwork();
    if (SubnetItem* item = scene_->subnetItem(was))
        centerOn(item);
    setFocus();
}

void GraphView::enterSubnetwork(int id)
{
    if (!scene_->enterSubnetwork(id))
        return;
    if (const LayoutSubnetwork* s = scene_->document().subnetwork(id))
        fitRect(scene_->nodesRect(s->members));
    setFocus();
}

void GraphView::addSubnetMenu(QMenu& menu, int id)
{
    if (SubnetItem* item = scene_->subnetItem(id); item && !item->isSelected()) {
        scene_->clearSelection();
        item->setSelected(true);
    }
    menu.addAction(enter_);
    menu.addAction(explode_);
    QObject::connect(menu.addAction(tr("Rename Subnetwork…")), &QAction::triggered, this, [this, id] {
        const LayoutSubnetwork* s = scene_->document().subnetwork(id);
        if (!s)
            return;
        bool ok = false;
        const QString name = QInputDialog::getText(this, tr("Rename Subnetwork"), tr("Name:"), QLineEdit::Normal, s->name, &ok);
        if (ok)
            renameSubnetwork(scene_->document(), id, name);
    });
    menu.addSeparator();
    menu.addAction(delete_);
}

QList<NodeId> GraphView::pasteIntoCurrentLevel(const QJsonObject& fragment, const QPointF& offset, QString* why)
{
    GraphDocument& doc = scene_->document();
    if (scene_->currentSubnetwork() == 0)
        return pasteGraphFragment(doc, fragment, offset, why);
    // Inside a subnetwork: paste and join in one step (a refused paste pushes
    // nothing, and an empty gesture leaves nothing on the stack).
    GraphDocument::Gesture gesture(doc, tr("Paste into %1").arg(doc.subnetwork(scene_->currentSubnetwork())->name));
    const QList<NodeId> ids = pasteGraphFragment(doc, fragment, offset, why);
    scene_->joinCurrentSubnetwork(ids);
    return ids;
}

} // namespace kg::ui
