#include "hexamill/common/diagnostic.h"

#include <cstdio>

namespace hexamill {

std::string_view severityName(Severity severity)
{
    switch (severity) {
    case Severity::Note:
        return "note";
    case Severity::Warning:
        return "warning";
    case Severity::Error:
        return "error";
    }
    return "error";
}

std::string formatDiagnostic(const Diagnostic &d)
{
    std::string out = d.file.empty() ? std::string("<input>") : d.file;
    if (d.line > 0) {
        out += ':';
        out += std::to_string(d.line);
        out += ':';
        out += std::to_string(d.column > 0 ? d.column : 1);
    }
    out += ": ";
    out += severityName(d.severity);
    out += ": ";
    out += d.code;
    out += ": ";
    out += d.message;
    return out;
}

namespace {

/// Length of the valid UTF-8 character at p (1-4), 0 if there is none (RFC 3629: no overlong
/// forms, no surrogates, nothing above U+10FFFF).
int utf8Length(const unsigned char *p, const unsigned char *end)
{
    const unsigned c = p[0];
    int len = 0;
    unsigned lo = 0x80, hi = 0xBF; // range of the second byte
    if (c < 0x80)
        return 1;
    if (c >= 0xC2 && c <= 0xDF) {
        len = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
        len = 3;
        lo = c == 0xE0 ? 0xA0 : 0x80;
        hi = c == 0xED ? 0x9F : 0xBF;
    } else if (c >= 0xF0 && c <= 0xF4) {
        len = 4;
        lo = c == 0xF0 ? 0x90 : 0x80;
        hi = c == 0xF4 ? 0x8F : 0xBF;
    } else {
        return 0;
    }
    if (end - p < len || p[1] < lo || p[1] > hi)
        return 0;
    for (int i = 2; i < len; ++i)
        if (p[i] < 0x80 || p[i] > 0xBF)
            return 0;
    return len;
}

} // namespace

std::string printableText(std::string_view text, std::size_t maxBytes)
{
    const auto *p = reinterpret_cast<const unsigned char *>(text.data());
    const auto *end = p + text.size();
    const bool cut = text.size() > maxBytes;
    const auto *stop = cut ? p + (maxBytes > 3 ? maxBytes - 3 : 0) : end;
    std::string out;
    out.reserve(static_cast<std::size_t>(stop - p) + 3);
    while (p < stop) {
        const int len = *p < 0x20 || *p == 0x7f ? 0 : utf8Length(p, end);
        if (len == 0) {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02X", static_cast<unsigned>(*p));
            out += hex;
            ++p;
            continue;
        }
        if (p + len > stop)
            break; // never split a character
        out.append(reinterpret_cast<const char *>(p), static_cast<std::size_t>(len));
        p += len;
    }
    if (cut)
        out += "...";
    return out;
}

DiagnosticCounts countDiagnostics(const std::vector<Diagnostic> &diagnostics)
{
    DiagnosticCounts counts;
    for (const Diagnostic &d : diagnostics) {
        switch (d.severity) {
        case Severity::Error:
            ++counts.errors;
            break;
        case Severity::Warning:
            ++counts.warnings;
            break;
        case Severity::Note:
            ++counts.notes;
            break;
        }
    }
    return counts;
}

} // namespace hexamill
