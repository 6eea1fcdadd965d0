// The path bar above the canvas: "Root" at the root, "Root ▸ <subnetwork>" inside
// one (as Houdini's network path). "Root" is a button that leaves the subnetwork.
// It only shows; GraphView sets the path and acts on rootClicked().
//
// Thread: GUI thread. A child of the GraphView, laid over the top of its viewport.
#pragma once

#include <QWidget>

class QLabel;
class QToolButton;

namespace kg::ui {

class SubnetBreadcrumb : public QWidget {
    Q_OBJECT
public:
    explicit SubnetBreadcrumb(QWidget* parent);

    void setSubnetwork(const QString& name);   // empty: the root
    QString text() const;                      // "Root" or "Root ▸ name"
    QToolButton* rootButton() const { return root_; }

signals:
    void rootClicked();

private:
    QToolButton* root_;
    QLabel* tail_;
};

} // namespace kg::ui
