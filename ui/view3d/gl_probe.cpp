#include "ui/view3d/gl_probe.h"

#include <QGuiApplication>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>

#include <optional>

namespace hexamill::ui {

namespace {

struct ProbeResult
{
    bool available = false;
    const char *reason = "";
};

std::optional<ProbeResult> g_probe;
QString g_renderer; ///< GL_RENDERER of the probe's context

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
    const auto *name
        = reinterpret_cast<const char *>(context.functions()->glGetString(GL_RENDERER));
    g_renderer = QString::fromLatin1(name ? name : "");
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

QString openGLRenderer()
{
    openGLAvailable();
    return g_renderer;
}

bool isSoftwareRenderer(const QString &renderer)
{
    // Mesa's llvmpipe, softpipe and swrast, Google's SwiftShader, Microsoft's GDI renderer.
    for (const char *name : {"llvmpipe", "softpipe", "swrast", "SwiftShader", "GDI Generic"})
        if (renderer.contains(QLatin1String(name), Qt::CaseInsensitive))
            return true;
    return false;
}

bool softwareOpenGL()
{
    const QByteArray forced = qgetenv("HEXAMILL_SOFTWARE_GL");
    if (forced == "0" || forced == "1")
        return forced == "1";
    return openGLAvailable() && isSoftwareRenderer(g_renderer);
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
