#include "ui/view3d/gl_probe.h"

#include <QGuiApplication>
#include <QOffscreenSurface>
#include <QOpenGLContext>

#include <optional>

namespace hexamill::ui {

namespace {

struct ProbeResult
{
    bool available = false;
    const char *reason = "";
};

std::optional<ProbeResult> g_probe;

ProbeResult probe()
{
    if (qEnvironmentVariableIntValue("HEXAMILL_NO_3D") == 1)
        return {false, QT_TRANSLATE_NOOP("hexamill::ui::MachineView3D",
                                         "3D view unavailable: disabled by HEXAMILL_NO_3D=1")};
    const QString platform = QGuiApplication::platformName();
    if (platform == QLatin1String("offscreen") || platform == QLatin1String("minimal"))
        return {false,
                QT_TRANSLATE_NOOP("hexamill::ui::MachineView3D",
                                  "3D view unavailable: no OpenGL context (running offscreen)")};
    // Qt3D's renderers abort (or crash) without a working context: try one first.
    QOpenGLContext context;
    if (!context.create())
        return {false, QT_TRANSLATE_NOOP("hexamill::ui::MachineView3D",
                                         "3D view unavailable: cannot create an OpenGL context")};
    QOffscreenSurface surface;
    surface.setFormat(context.format());
    surface.create();
    if (!surface.isValid() || !context.makeCurrent(&surface))
        return {false, QT_TRANSLATE_NOOP(
                           "hexamill::ui::MachineView3D",
                           "3D view unavailable: the OpenGL context cannot be made current")};
    context.doneCurrent();
    return {true, ""};
}

} // namespace

bool openGLAvailable()
{
    if (!g_probe) {
        if (!qGuiApp)
            return false;
        g_probe = probe();
    }
    return g_probe->available;
}

const char *openGLUnavailableReason()
{
    openGLAvailable(); // probes when it has not yet
    if (!g_probe)
        return QT_TRANSLATE_NOOP("hexamill::ui::MachineView3D",
                                 "3D view unavailable: no GUI application");
    return g_probe->reason;
}

} // namespace hexamill::ui
