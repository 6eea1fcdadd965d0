#include "viewport_hud.h"

#include "graph/graph_rate.h"

#include "skeleton_scene.h"

#include "body/skeleton.h"

#include <QFontDatabase>
#include <QFontMetrics>
#include <QPainter>

#include <algorithm>

namespace kg::ui {
namespace {

QString label(const State& s) { return QString::fromLatin1(s.label.data(), int(strnlen(s.label.data(), s.label.size()))); }

} // namespace

QStringList hudLines(const nodes::ViewFrame& frame, const SkeletonScene& scene, const QString& channel)
{
    QStringList lines;
    lines << QStringLiteral("frame %1   %2 s   %3").arg(frameAt(frame.time, frame.rate)).arg(frame.time, 0, 'f', 3).arg(channel);
    QStringList states;
    if (!label(frame.upperState).isEmpty())
        states << QStringLiteral("upper %1").arg(label(frame.upperState));
    if (!label(frame.lowerState).isEmpty())
        states << QStringLiteral("lower %1").arg(label(frame.lowerState));
    if (!label(frame.phase).isEmpty())
        states << QStringLiteral("phase %1").arg(label(frame.phase));
    if (!states.isEmpty())
        lines << states.join(QStringLiteral("   "));
    if (scene.hasGhost()) {
        double sum = 0;
        int n = 0;
        for (int j = 0; j < scene.jointCount(); ++j) {
            const float e = scene.jointError(j);
            if (e >= 0) {
                sum += e;
                ++n;
            }
        }
        if (n > 0)
            lines << QStringLiteral("truth (ghost): mean joint error %1 cm").arg(100.0 * sum / n, 0, 'f', 1);
    }
    if (!scene.hasPose())
        lines << QStringLiteral("no pose on this channel yet");
    return lines;
}

QImage paintHud(const QStringList& lines, qreal scale)
{
    QFont font = QFontDatabase::systemFont(QFontDatabase::FixedFont);
    font.setPointSizeF(8.5);
    const QFontMetrics fm(font);
    int width = 0;
    for (const QString& l : lines)
        width = std::max(width, fm.horizontalAdvance(l));
    const int pad = 6;
    // A few pixels beyond the measured width: hinting can draw a line slightly wider.
    const QSize logical(width + 2 * pad + 6, int(lines.size()) * fm.lineSpacing() + 2 * pad);
    QImage image(logical * scale, QImage::Format_RGBA8888_Premultiplied);
    image.setDevicePixelRatio(scale);
    image.fill(Qt::transparent);
    QPainter p(&image);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(20, 22, 26, 170));
    p.drawRoundedRect(QRectF(QPointF(0, 0), QSizeF(logical)), 4, 4);
    p.setFont(font);
    p.setPen(QColor(230, 232, 236));
    int y = pad + fm.ascent();
    for (const QString& l : lines) {
        p.drawText(pad, y, l);
        y += fm.lineSpacing();
    }
    return image;
}

} // namespace kg::ui
