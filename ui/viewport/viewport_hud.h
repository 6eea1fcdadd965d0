// The viewport's heads-up display: frame, time, the upper/lower body states, the
// swing phase and the ghost's mean joint error, as text painted into an image the
// renderer draws in the top-left corner (the same in the live window and in
// `kinegraph-cli render` images). Thread: GUI thread (QPainter on a QImage needs a
// QGuiApplication for fonts).
#pragma once

#include "nodes/body/view_frame.h"

#include <QImage>
#include <QStringList>

namespace kg::ui {

class SkeletonScene;

// One line per item; a state whose label is empty (its input unconnected) is left out.
QStringList hudLines(const nodes::ViewFrame& frame, const SkeletonScene& scene, const QString& channel);
// Premultiplied RGBA image of the lines on a translucent dark panel, sized to fit
// (device pixels at `scale`).
QImage paintHud(const QStringList& lines, qreal scale = 1.0);

} // namespace kg::ui
