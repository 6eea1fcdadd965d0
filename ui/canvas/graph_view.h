// The canvas's view: zoom to the cursor (wheel), pan (middle mouse, or Space + drag),
// frame all (Home) and frame selected (F), the Tab palette at the cursor, and the
// editing keys of a DCC node editor: Delete, B (bypass), F2 (rename in place),
// Ctrl+C / Ctrl+X / Ctrl+V / Ctrl+D (copy, cut, paste, duplicate: a graph fragment
// on the clipboard). Dropping a wire on empty canvas opens the palette filtered to
// node types with a compatible port and connects the one chosen. Node types dragged
// from the palette panel are dropped as new nodes. The node and wire context menus
// probe an output and ask for it in a scope (showInScopeRequested).
//
// Every edit goes through the scene to the document's undo stack. The actions are
// QActions the main window puts in its menus, so menu and key do the same thing.
//
// Thread: GUI thread. The scene must outlive the view.
#pragma once

#include "graph_scene.h"
#include "node_palette.h"

#include <QGraphicsView>

class QJsonObject;
class QLineEdit;
class QMenu;

namespace kg::ui {

class SubnetBreadcrumb;

inline constexpr const char* kNodeTypeMimeType = "application/x-kinegraph-node-type";

class GraphView : public QGraphicsView {
    Q_OBJECT
public:
    explicit GraphView(GraphScene* scene, QWidget* parent = nullptr);

    GraphScene* graphScene() const { return scene_; }
    NodePalette* palette() const { return palette_; }

    // Opens the Tab palette with its top-left at a viewport position; the chosen type
    // is added there (and wired to `pending` when given).
    void openPalette(const QPoint& viewportPos, const PortRef& pending = {});
    void frameAll();
    void frameSelected();
    void zoomBy(double factor, const QPoint& viewportAnchor);
    // The zoom at which port labels are about 9 px on screen. Frame All (Home), Frame
    // Selected and the opening view never frame below it: a graph too big to fit at
    // it is shown from its top left, the rest a scroll away.
    static double readableZoom();
    double zoom() const;
    // Starts the in-place name editor on a node (F2); Enter commits, Escape cancels.
    void beginRename(NodeId id);
    QLineEdit* renameEditor() const { return renameEditor_; }

    // Clipboard (graph fragments).
    bool copySelection();
    bool cutSelection();
    QList<NodeId> paste();        // at the cursor (or offset from the copied place)
    QList<NodeId> duplicateSelection();

    QAction* deleteAction() const { return delete_; }
    QAction* bypassAction() const { return bypass_; }
    QAction* renameAction() const { return rename_; }
    QAction* copyAction() const { return copy_; }
    QAction* cutAction() const { return cut_; }
    QAction* pasteAction() const { return paste_; }
    QAction* duplicateAction() const { return duplicate_; }
    QAction* frameAllAction() const { return frameAll_; }
    QAction* frameSelectedAction() const { return frameSelected_; }
    QAction* commentAction() const { return comment_; }
    // Subnetworks (graph_view_subnets.cpp): Ctrl+G collapses the selection, Ctrl+Shift+G
    // explodes the selected subnetworks, I (or a double-click) enters the selected one,
    // U leaves to the root; the breadcrumb above the canvas shows where the view is.
    QAction* collapseAction() const { return collapse_; }
    QAction* explodeAction() const { return explode_; }
    QAction* enterAction() const { return enter_; }
    QAction* leaveAction() const { return leave_; }
    SubnetBreadcrumb* breadcrumb() const { return breadcrumb_; }

signals:
    // The user asked to replace a node (context menu); the shell offers the types.
    void nodeDoubleClicked(kg::NodeId id);
    // "Show in Scope" on a node's output or a wire: the shell's scope panel probes the
    // port (when it is not) and shows it.
    void showInScopeRequested(kg::NodeId node, const QString& port);
    // "Calibrate Performer..." on a tracker source or a body.performer node.
    void calibrateRequested(kg::NodeId node);
    // Paste (Ctrl+V) made these nodes from the clipboard (which may come from another
    // program or another graph): the shell keeps their writers from writing until the
    // user's next Play or Record, as for an opened graph.
    void fragmentPasted(const QList<kg::NodeId>& ids);

protected:
    bool event(QEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dragMoveEvent(QDragMoveEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    QAction* makeAction(const QString& text, const QKeySequence& key, void (GraphView::*slot)());
    void actDelete();
    void actBypass();
    void actRename();
    void actCopy();
    void actCut();
    void actPaste();
    void actDuplicate();
    void actComment();
    void fitRect(const QRectF& rect);
    QPoint cursorViewportPos() const;
    void commitRename();
    // The Replace-with submenu of a node (ui/canvas/replace_menu.cpp).
    void addReplaceMenu(QMenu& menu, NodeId id);
    // Subnetworks (graph_view_subnets.cpp).
    void setupSubnetworks();
    void actCollapse();
    void actExplode();
    void actEnter();
    void actLeave();
    void enterSubnetwork(int id);   // and frames its members
    void addSubnetMenu(QMenu& menu, int id);
    // pasteGraphFragment, the pasted nodes joining the subnetwork shown (one step).
    QList<NodeId> pasteIntoCurrentLevel(const QJsonObject& fragment, const QPointF& offset, QString* why);

    GraphScene* scene_;
    NodePalette* palette_;
    PortRef pendingPort_;
    QPointF pendingScenePos_;
    bool spaceHeld_ = false;
    bool panning_ = false;
    QPoint panLast_;
    QLineEdit* renameEditor_ = nullptr;
    NodeId renaming_ = kInvalidNode;
    QPointF lastPasteOrigin_;
    int pasteCount_ = 0;
    QAction *delete_, *bypass_, *rename_, *copy_, *cut_, *paste_, *duplicate_, *frameAll_, *frameSelected_, *comment_;
    QAction *collapse_ = nullptr, *explode_ = nullptr, *enter_ = nullptr, *leave_ = nullptr;
    SubnetBreadcrumb* breadcrumb_ = nullptr;
};

} // namespace kg::ui
