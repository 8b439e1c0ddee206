#pragma once

#include <QString>

namespace hexamill::ui {

/// Whether this process can show a Qt3D scene: false when HEXAMILL_NO_3D=1, when the Qt
/// platform is "offscreen" or "minimal", or when an OpenGL context cannot be created and made
/// current on an offscreen surface. Probed once (needs a QGuiApplication; without one it
/// answers false and probes again next time), then cached. GUI thread only.
bool openGLAvailable();

/// The OpenGL renderer's name (GL_RENDERER of the probe's context; empty without OpenGL).
QString openGLRenderer();

/// Whether `renderer` (a GL_RENDERER string) names a software rasteriser: Mesa's llvmpipe,
/// softpipe or swrast, SwiftShader, Windows' GDI Generic.
bool isSoftwareRenderer(const QString &renderer);

/// Whether the 3D view draws with a software rasteriser (isSoftwareRenderer() of the probe's
/// renderer). Every frame then costs the GUI thread tens to hundreds of milliseconds (Qt 6's
/// Qt3D renders on the GUI thread), so the view draws less: no multisampling, one pass per
/// path buffer, a lower vertex cap, a coarser level while the camera moves.
/// HEXAMILL_SOFTWARE_GL=1 or 0 forces the answer (benchmarks, tests).
bool softwareOpenGL();

/// Why openGLAvailable() is false, as a sentence for the placeholder ("" when it is true).
const char *openGLUnavailableReason();

} // namespace hexamill::ui
