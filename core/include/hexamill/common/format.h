#pragma once

#include <cstdint>
#include <string>

// The one number formatter and the one duration formatter of HexaMill: the CLI, the G-code
// messages and dumps and (through QString wrappers in ui/format.h) the UI print with these.

namespace hexamill {

/// What formatNumber() does with the zeros at the end of the decimals.
enum class TrailingZeros : std::uint8_t {
    Keep, ///< "1.500": always `decimals` decimals (tables, columns, the CLI's numbers)
    Trim, ///< "1.5", "2": trailing zeros and a bare '.' dropped (messages, the program dump)
};

/// `value` in fixed notation with `decimals` decimals, never "-0" or "-0.000" (no information,
/// and scripts compare text); "nan", "inf" and "-inf" when not finite. Trim: a number whose
/// fixed form does not fit 63 characters (beyond ~1e50) is given as "%.6g"; Keep: it is cut at
/// 63 characters (as the CLI always printed it).
std::string formatNumber(double value, int decimals, TrailingZeros zeros = TrailingZeros::Keep);

/// A duration [s] as a clock: "m:ss.d" below an hour, "h:mm:ss.d" from an hour on, with
/// `decimals` decimals of the seconds below an hour and `hourDecimals` from an hour on; the
/// seconds are rounded, except with 0 decimals: whole seconds passed (a clock does not show a
/// second before it is over). `seconds` must be finite (the caller says what unknown is).
std::string formatDuration(double seconds, int decimals, int hourDecimals);

} // namespace hexamill
