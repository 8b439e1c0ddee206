#pragma once

namespace hexamill::ui {

/// Whether this process can show a Qt3D scene: false when HEXAMILL_NO_3D=1, when the Qt
/// platform is "offscreen" or "minimal", or when an OpenGL context cannot be created and made
/// current on an offscreen surface. Probed once (needs a QGuiApplication; without one it
/// answers false and probes again next time), then cached. GUI thread only.
bool openGLAvailable();

/// Why openGLAvailable() is false, as a sentence for the placeholder ("" when it is true).
const char *openGLUnavailableReason();

} // namespace hexamill::ui
