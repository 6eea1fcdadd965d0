// GraphView's clipboard: copy, cut, paste and duplicate as graph fragments
// (graph/graph_fragment.h) on the system clipboard, under kFragmentMimeType and as
// plain text (the JSON, so a fragment can be pasted into a text editor or a file).
#include "graph_view.h"

#include "graph/json_file.h"
#include "graph/graph_fragment.h"

#include <QApplication>
#include <QClipboard>
#include <QJsonArray>
#include <QJsonDocument>
#include <QMimeData>

namespace kg::ui {
namespace {

// The top-left of the fragment's node positions; null when none has one.
QPointF fragmentOrigin(const QJsonObject& fragment)
{
    const QJsonObject positions = fragment.value("layout").toObject().value("nodes").toObject();
    bool any = false;
    QPointF min;
    for (auto it = positions.begin(); it != positions.end(); ++it) {
        const QJsonArray xy = it.value().toArray();
        const QPointF p(xy.at(0).toDouble(), xy.at(1).toDouble());
        min = any ? QPointF(std::min(min.x(), p.x()), std::min(min.y(), p.y())) : p;
        any = true;
    }
    return min;
}

} // namespace

bool GraphView::copySelection()
{
    const QList<NodeId> nodes = scene_->selectedNodes();
    if (nodes.isEmpty())
        return false;
    const QJsonObject fragment = graphFragmentToJson(scene_->document(), nodes);
    const QByteArray json = QJsonDocument(fragment).toJson(QJsonDocument::Compact);
    auto* mime = new QMimeData;
    mime->setData(kFragmentMimeType, json);
    mime->setText(QString::fromUtf8(QJsonDocument(fragment).toJson(QJsonDocument::Indented)));
    QApplication::clipboard()->setMimeData(mime);
    lastPasteOrigin_ = fragmentOrigin(fragment);
    pasteCount_ = 0;
    return true;
}

bool GraphView::cutSelection()
{
    if (!copySelection())
        return false;
    GraphDocument::Gesture gesture(scene_->document(), tr("Cut"));
    scene_->deleteSelection();
    return true;
}

QList<NodeId> GraphView::paste()
{
    const QMimeData* mime = QApplication::clipboard()->mimeData();
    if (!mime)
        return {};
    QByteArray json = mime->data(kFragmentMimeType);
    if (json.isEmpty() && mime->hasText())
        json = mime->text().toUtf8();   // a fragment or graph file pasted as text
    QJsonDocument parsed;
    QString syntax;
    if (!parseJson(json, &parsed, &syntax) || !parsed.isObject()) {
        // Text that is JSON but repeats a key is a damaged fragment, said as such.
        const bool damaged = !syntax.isEmpty() && !syntax.startsWith(QLatin1String("not valid JSON"));
        scene_->showMessage(damaged ? tr("The clipboard's nodes: %1").arg(syntax) : tr("The clipboard holds no Kinegraph nodes"),
                            mapToScene(cursorViewportPos()));
        return {};
    }
    const QJsonObject fragment = parsed.object();
    // At the cursor when it is over the canvas; else offset from where it was copied,
    // further with each paste, so repeated pastes do not stack.
    const QPoint cursor = viewport()->mapFromGlobal(QCursor::pos());
    const QPointF origin = fragmentOrigin(fragment);
    QPointF offset;
    if (viewport()->rect().contains(cursor))
        offset = mapToScene(cursor) - origin;
    else
        offset = QPointF(40.0, 40.0) * double(++pasteCount_);
    QString why;
    const QList<NodeId> ids = pasteIntoCurrentLevel(fragment, offset, &why);
    if (ids.isEmpty() && !why.isEmpty()) {
        scene_->showMessage(why, mapToScene(cursorViewportPos()));
        return {};
    }
    scene_->selectNodes(ids);
    emit fragmentPasted(ids);
    return ids;
}

QList<NodeId> GraphView::duplicateSelection()
{
    const QList<NodeId> nodes = scene_->selectedNodes();
    if (nodes.isEmpty())
        return {};
    QString why;
    const QList<NodeId> ids = pasteIntoCurrentLevel(graphFragmentToJson(scene_->document(), nodes), QPointF(40.0, 40.0), &why);
    if (ids.isEmpty() && !why.isEmpty())
        scene_->showMessage(why, scene_->nodesRect(nodes).bottomLeft());
    scene_->selectNodes(ids);
    return ids;
}

} // namespace kg::ui
