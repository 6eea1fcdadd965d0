// GraphView's "Replace with" submenu: the node types that can take every wire of the
// node (GraphDocument::replacementTypes), each replacing it in one undo step that
// keeps its id, name, position, wires and compatible parameters. The running graph
// hands the old node's state to the new one where they share it (the swivel
// estimators blend from the old output).
#include "graph_view.h"

#include "graph/node_registry.h"

#include <QMenu>

namespace kg::ui {

void GraphView::addReplaceMenu(QMenu& menu, NodeId id)
{
    GraphDocument& doc = scene_->document();
    QMenu* sub = menu.addMenu(tr("Replace With"));
    const QStringList types = doc.replacementTypes(id);
    for (const QString& type : types) {
        const NodeTypeInfo* info = doc.registry().find(type);
        QAction* a = sub->addAction(QStringLiteral("%1  (%2)").arg(info ? info->displayName : type, type));
        if (info)
            a->setToolTip(info->description);
        QObject::connect(a, &QAction::triggered, this, [this, id, type] {
            QString why;
            if (!scene_->replaceNode(id, type, &why))
                if (NodeItem* item = scene_->nodeItem(id))
                    scene_->showMessage(why, item->scenePos());
        });
    }
    sub->setEnabled(!types.isEmpty());
}

} // namespace kg::ui
