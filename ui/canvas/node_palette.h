// The searchable node palette: a popup at the cursor (Tab on the canvas, or a wire
// dropped on empty canvas), as in Houdini's Tab menu and Blender's Shift+A search.
// Typing filters; every word must match the type name, palette name, category or
// description (case-insensitive); name matches rank first. Up/Down move, Enter
// chooses, Escape closes.
//
// With a PortFilter only types with a port of that type on the wanted side are
// listed (the wire dropped on empty canvas connects to it).
//
// Thread: GUI thread. The registry must outlive the palette.
#pragma once

#include <QFrame>
#include <QStringList>

class QLineEdit;
class QLabel;
class QListWidget;

namespace kg {
class NodeRegistry;
}

namespace kg::ui {

struct PortFilter {
    QString typeName;        // empty: no filter
    bool wantInput = true;   // the new node needs an input (true) or an output of typeName
    bool active() const { return !typeName.isEmpty(); }
};

// The type names matching `query` under `filter`, best first. Pure: what the popup lists.
// A word matches a type's name, display name, category, description or, for a
// plugin's type, its library's name or "plugin".
QStringList matchNodeTypes(const NodeRegistry& registry, const QString& query, const PortFilter& filter = {});

// "plugin LIBRARY VERSION" for a type a plugin registered, else empty: how the palette
// and the Tab popup mark plugins' types.
QString pluginMark(const NodeRegistry& registry, const QString& typeName);
// The rich-text tooltip of a type in the palette and the popup: its name, its
// description, and for a plugin's type the library, version and file.
QString typeToolTip(const NodeRegistry& registry, const QString& typeName);

class NodePalette : public QFrame {
    Q_OBJECT
public:
    explicit NodePalette(const NodeRegistry& registry, QWidget* parent = nullptr);

    // Shows the popup with its top-left at `globalPos`, the search empty and focused.
    void popup(const QPoint& globalPos, const PortFilter& filter = {});
    void setQuery(const QString& text);
    QStringList listedTypes() const;   // in list order
    QString currentType() const;
    QLineEdit* searchField() const { return search_; }

signals:
    void typeChosen(const QString& typeName);
    void dismissed();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
    void hideEvent(QHideEvent* event) override;

private:
    void refill();
    void choose();

    const NodeRegistry& registry_;
    PortFilter filter_;
    QLineEdit* search_;
    QListWidget* list_;
    QLabel* description_ = nullptr;   // the highlighted type's name and description
    bool chosen_ = false;
};

} // namespace kg::ui
