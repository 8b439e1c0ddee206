#include "hexamill/common/format.h"

#include <cmath>
#include <cstdio>

namespace hexamill {

namespace {

/// Drops the '-' of a number that shows only zeros ("-0", "-0.000").
void dropNegativeZero(std::string &s)
{
    if (!s.empty() && s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos)
        s.erase(0, 1);
}

} // namespace

std::string formatNumber(double value, int decimals, TrailingZeros zeros)
{
    if (!std::isfinite(value))
        return std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
    char buf[64];
    int n = std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
    const bool fits = n >= 0 && static_cast<std::size_t>(n) < sizeof buf;
    if (zeros == TrailingZeros::Keep) {
        std::string s(buf);
        dropNegativeZero(s);
        return s;
    }
    if (!fits) {
        // Beyond ~1e50 fixed notation does not fit (and no program means such a number).
        n = std::snprintf(buf, sizeof buf, "%.6g", value);
        return std::string(buf, n > 0 ? static_cast<std::size_t>(n) : 0);
    }
    std::string s(buf, n > 0 ? static_cast<std::size_t>(n) : 0);
    if (s.find('.') != std::string::npos) {
        while (!s.empty() && s.back() == '0')
            s.pop_back();
        if (!s.empty() && s.back() == '.')
            s.pop_back();
    }
    dropNegativeZero(s);
    return s;
}

std::string formatDuration(double seconds, int decimals, int hourDecimals)
{
    const long long total = static_cast<long long>(std::floor(seconds));
    const long long h = total / 3600, m = (total / 60) % 60;
    // The seconds within the minute, with their fraction.
    const double s = seconds - double(total - total % 60);
    const int places = h > 0 ? hourDecimals : decimals;
    char sec[64];
    if (places > 0)
        std::snprintf(sec, sizeof sec, "%0*.*f", places + 3, places, s);
    else
        std::snprintf(sec, sizeof sec, "%02lld", total % 60);
    char buf[128];
    if (h > 0)
        std::snprintf(buf, sizeof buf, "%lld:%02lld:%s", h, m, sec);
    else
        std::snprintf(buf, sizeof buf, "%lld:%s", m, sec);
    return buf;
}

} // namespace hexamill
