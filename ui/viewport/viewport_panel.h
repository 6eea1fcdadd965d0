// The viewport as an editor panel: a toolbar (channel picker, Front / Side / Top,
// Frame, Follow, Ghost, Trackers) over a ViewportWindow embedded with
// createWindowContainer. The channel picker lists the `channel` of every
// body.skeleton_render node in the document (kept current as the graph is edited).
// Several panels may show one channel (ChannelReader shares the channel's reader).
//
// Without OpenGL (no GL context can be made: no display, no driver) the panel says so
// in place of the view and makes no window; the rest of the editor is unaffected.
// Thread: GUI thread. The document must outlive the panel.
#pragma once

#include "ui/viewport/orbit_camera.h"

#include <QWidget>

class QComboBox;
class QLabel;
class QToolButton;

namespace kg {
class GraphDocument;
}

namespace kg::ui {

class ViewportWindow;

class ViewportPanel : public QWidget {
    Q_OBJECT
public:
    explicit ViewportPanel(const GraphDocument& doc, QWidget* parent = nullptr);

    // Null when OpenGL is not available (message() says why).
    ViewportWindow* viewport() const { return window_; }
    QWidget* viewContainer() const { return container_; }   // null without OpenGL
    // The panel as it looks, with the viewport's last frame read back into its place
    // (QWidget::grab() cannot see the native GL window).
    QImage snapshot();
    QString message() const;
    QStringList channels() const;
    QString channel() const;
    void setChannel(const QString& name);
    void forgetFrame();   // ViewportWindow::forgetFrame (no-op without OpenGL)

    // Whether a GL context can be made here (probed once per process).
    static bool openGlAvailable(QString* why = nullptr);

private:
    void refreshChannels();

    const GraphDocument& doc_;
    ViewportWindow* window_ = nullptr;
    QWidget* container_ = nullptr;
    QLabel* message_ = nullptr;
    QComboBox* channelBox_ = nullptr;
};

} // namespace kg::ui
