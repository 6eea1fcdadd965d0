// The one place Qt's RHI headers are included. In Qt 6.4 the RHI is private API
// (QtGui/private, link Qt6::GuiPrivate); Qt 6.6 made it semi-public as <rhi/qrhi.h>.
#pragma once

#include <QtGlobal>

#if QT_VERSION >= QT_VERSION_CHECK(6, 6, 0)
#include <rhi/qrhi.h>
#else
#include <QtGui/private/qrhi_p.h>
#include <QtGui/private/qrhigles2_p.h>
#include <QtGui/private/qrhinull_p.h>
#include <QtGui/private/qshader_p.h>
#endif

#include <QSurfaceFormat>

namespace kg::ui {

// The GL context the viewport asks for: 3.3 core, where instanced drawing (vertex
// attribute divisors) is core. Without a version Mesa hands out a 3.1 compatibility
// context, on which Qt's GL backend draws instanced attributes per vertex.
inline QSurfaceFormat viewportSurfaceFormat()
{
    QSurfaceFormat f = QSurfaceFormat::defaultFormat();
    f.setRenderableType(QSurfaceFormat::OpenGL);
    f.setVersion(3, 3);
    f.setProfile(QSurfaceFormat::CoreProfile);
    f.setDepthBufferSize(24);
    f.setStencilBufferSize(8);
    return f;
}

} // namespace kg::ui
