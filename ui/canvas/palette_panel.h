// The palette panel (a dock): node types by category, filtered by a search field,
// dragged onto the canvas to add them (mime kNodeTypeMimeType), double-clicked to add
// at the view's centre; and the legend of the value types' colours.
//
// Thread: GUI thread. The registry must outlive the panel.
#pragma once

#include <QWidget>

class QLineEdit;
class QTreeWidget;

namespace kg {
class NodeRegistry;
}

namespace kg::ui {

class PalettePanel : public QWidget {
    Q_OBJECT
public:
    // A type item's plugin mark, "plugin LIBRARY VERSION" (pluginMark in node_palette.h),
    // empty for built-in types; drawn as a second, muted line under the name.
    static constexpr int kPluginMarkRole = Qt::UserRole + 2;

    explicit PalettePanel(const NodeRegistry& registry, QWidget* parent = nullptr);
    QTreeWidget* tree() const { return tree_; }
    QLineEdit* searchField() const { return search_; }
    void refill();   // after plugins added types

signals:
    void typeActivated(const QString& typeName);

private:
    const NodeRegistry& registry_;
    QLineEdit* search_;
    QTreeWidget* tree_;
};

} // namespace kg::ui
