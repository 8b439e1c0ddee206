#pragma once

/// The diagnostic codes of the motion stage (Diagnostic::code): stable identifiers that
/// reports and tools match on. Every code motion emits is listed here, and only here.

namespace hexamill::motion::codes {

/// Warning: a tool offset changed while the platform was tilted (the tip moves sideways).
inline constexpr char kToolOffsetTilted[] = "path.tool-offset-tilted";
/// Error: the planner could not meet a profile's end speed (a bug: please report).
inline constexpr char kInternal[] = "plan.internal";

} // namespace hexamill::motion::codes
