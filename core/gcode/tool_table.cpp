#include "hexamill/gcode/tool_table.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <optional>

// LinuxCNC's reader (learnt by running `rs274 -t`) skips a line it cannot read with one
// message for the whole line and silently takes odd ones (a value glued to the next word,
// "T1.5", a repeated word, CRLF lines are even dropped). HexaMill says what is wrong and
// where, and reads only what is unambiguous; CRLF and a UTF-8 BOM are fine.

namespace hexamill::gcode {

namespace c = tool_table_code;

bool ToolTableFile::hasErrors() const
{
    return std::any_of(diagnostics.begin(), diagnostics.end(),
                       [](const Diagnostic &d) { return d.severity == Severity::Error; });
}

namespace {

/// More than this and the file is not a tool table: the rest are counted, not listed.
constexpr std::size_t kMaxDiagnostics = 200;
/// A length or diameter beyond a kilometre is a typo (or a number meant for another field).
constexpr double kMaxMagnitudeMm = 1e6;
/// A tool table of a thousand tools is some 100 kB.
constexpr std::uintmax_t kMaxFileBytes = 16u << 20;

/// The words of a line: T and P are integers, the rest lengths [file units].
constexpr std::string_view kLetters = "TPXYZABCUVWDIJQ";
/// The offsets HexaMill cannot apply (only the length Z along the tool axis).
constexpr std::string_view kIgnoredOffsets = "XYABCUVW";

bool isBlank(char ch)
{
    return ch == ' ' || ch == '\t';
}

class Reader
{
public:
    Reader(const std::string &fileName, double mmPerUnit, ToolTableFile &out)
        : m_fileName(fileName)
        , m_mmPerUnit(mmPerUnit)
        , m_out(out)
    {}

    void line(std::string_view text, std::uint32_t number);
    void finish();

private:
    void report(Severity severity, std::uint32_t line, std::size_t column, std::string_view code,
                std::string message)
    {
        if (severity == Severity::Error)
            ++m_errors;
        if (m_out.diagnostics.size() >= kMaxDiagnostics) {
            ++m_unlisted;
            return;
        }
        m_out.diagnostics.push_back({m_fileName, line, static_cast<std::uint32_t>(column), severity,
                                     std::string(code), std::move(message)});
    }

    const std::string &m_fileName;
    double m_mmPerUnit;
    ToolTableFile &m_out;
    std::map<int, std::uint32_t> m_toolLines;    ///< tool -> line that defined it
    std::map<long, std::uint32_t> m_pocketLines; ///< pocket -> line that used it first
    std::size_t m_errors = 0;
    std::size_t m_unlisted = 0;
};

std::string trimmed(std::string_view s)
{
    while (!s.empty() && (isBlank(s.front()) || s.front() == '\r'))
        s.remove_prefix(1);
    while (!s.empty() && (isBlank(s.back()) || s.back() == '\r'))
        s.remove_suffix(1);
    return std::string(s);
}

/// The whole of `s` as a finite number ("12", "-0.5", ".5", "+1", "1e-3").
std::optional<double> number(std::string_view s)
{
    if (!s.empty() && s.front() == '+')
        s.remove_prefix(1);
    if (s.empty() || s.front() == '+')
        return std::nullopt;
    // from_chars also takes "inf" and "nan": only digits, '.', signs and exponents here.
    if (s.find_first_not_of("0123456789.-eE+") != std::string_view::npos)
        return std::nullopt;
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v))
        return std::nullopt;
    return v;
}

void Reader::line(std::string_view text, std::uint32_t number_)
{
    const std::size_t semicolon = text.find(';');
    const std::string_view words = text.substr(0, semicolon);
    std::array<std::optional<double>, kLetters.size()> values{};
    std::array<std::size_t, kLetters.size()> columns{};
    bool bad = false;
    bool any = false;
    for (std::size_t i = 0; i < words.size();) {
        if (isBlank(words[i]) || words[i] == '\r') {
            ++i;
            continue;
        }
        std::size_t end = i;
        while (end < words.size() && !isBlank(words[end]) && words[end] != '\r')
            ++end;
        const std::string_view word = words.substr(i, end - i);
        const std::size_t column = i + 1;
        i = end;
        any = true;
        const char letter
            = static_cast<char>(std::toupper(static_cast<unsigned char>(word.front())));
        const std::size_t slot = kLetters.find(letter);
        if (slot == std::string_view::npos) {
            report(Severity::Error, number_, column, c::kUnknownWord,
                   "'" + printableText(word, 40)
                       + "' is not a tool table word (T P X Y Z A B C U V W D I J Q, then ';' "
                         "and a remark).");
            bad = true;
            continue;
        }
        const std::string_view digits = word.substr(1);
        const std::optional<double> v = number(digits);
        if (!v) {
            report(Severity::Error, number_, column, c::kBadNumber,
                   digits.empty()
                       ? std::string(1, letter) + " needs a number right after it (no blank)."
                       : std::string(1, letter) + " needs a number, not '"
                             + printableText(digits, 40) + "' (words are separated by blanks).");
            bad = true;
            continue;
        }
        if (values[slot]) {
            report(Severity::Error, number_, column, c::kRepeatedWord,
                   std::string(1, letter) + " is given twice on this line (first at column "
                       + std::to_string(columns[slot]) + ").");
            bad = true;
            continue;
        }
        values[slot] = *v;
        columns[slot] = column;
    }
    if (!any)
        return; // blank line or remark only
    auto has = [&](char l) { return values[kLetters.find(l)].has_value(); };
    auto value = [&](char l) { return *values[kLetters.find(l)]; };
    auto column = [&](char l) { return columns[kLetters.find(l)]; };

    for (char l : {'T', 'P'}) {
        if (!has(l))
            continue;
        const double v = value(l);
        const double lowest = l == 'T' ? 1.0 : 0.0;
        if (v != std::floor(v) || v < lowest || v > std::numeric_limits<int>::max()) {
            report(Severity::Error, number_, column(l), c::kNumberRange,
                   l == 'T' ? "The tool number must be a whole number from 1 on (T0 is no tool)."
                            : "The pocket number must be a whole number from 0 on.");
            bad = true;
        }
    }
    for (char l : kLetters.substr(2)) {
        if (has(l) && std::abs(value(l) * m_mmPerUnit) > kMaxMagnitudeMm) {
            report(Severity::Error, number_, column(l), c::kNumberRange,
                   std::string(1, l) + " is out of range (at most 1 km either way).");
            bad = true;
        }
    }
    if (!has('T')) {
        if (!bad)
            report(Severity::Error, number_, 1, c::kMissingTool,
                   "The line has no tool number (T word).");
        return;
    }
    if (bad)
        return;
    const int tool = static_cast<int>(value('T'));
    if (const auto it = m_toolLines.find(tool); it != m_toolLines.end()) {
        report(Severity::Error, number_, column('T'), c::kDuplicateTool,
               "Tool " + std::to_string(tool) + " is already defined on line "
                   + std::to_string(it->second) + ".");
        return;
    }
    m_toolLines.emplace(tool, number_);
    if (!has('P')) {
        report(Severity::Warning, number_, column('T'), c::kMissingPocket,
               "Tool " + std::to_string(tool) + " has no pocket (P word); LinuxCNC needs one.");
    } else {
        const long pocket = static_cast<long>(value('P'));
        const auto [it, fresh] = m_pocketLines.emplace(pocket, number_);
        if (!fresh)
            report(Severity::Warning, number_, column('P'), c::kDuplicatePocket,
                   "Pocket " + std::to_string(pocket) + " is also used on line "
                       + std::to_string(it->second) + ".");
    }
    for (char l : kIgnoredOffsets)
        if (has(l) && value(l) != 0.0)
            report(Severity::Warning, number_, column(l), c::kIgnoredOffset,
                   std::string("The ") + l
                       + " offset is ignored: HexaMill's tool offset is the length (Z) only.");

    ToolEntry entry;
    entry.lengthMm = has('Z') ? value('Z') * m_mmPerUnit : 0.0;
    entry.diameterMm = has('D') ? value('D') * m_mmPerUnit : 0.0;
    if (semicolon != std::string_view::npos)
        entry.description = trimmed(text.substr(semicolon + 1));
    m_out.tools.emplace(tool, std::move(entry));
}

void Reader::finish()
{
    if (m_unlisted > 0)
        m_out.diagnostics.push_back(
            {m_fileName, 0, 0, m_errors > 0 ? Severity::Error : Severity::Warning,
             std::string(c::kUnknownWord),
             std::to_string(m_unlisted) + " more problems not listed; is this a tool table?"});
}

/// Shortest text that reads back as exactly `v` ("12.5", "0.1", "1e-07").
std::string shortest(double v)
{
    if (v == 0.0)
        return "0"; // also -0
    std::array<char, 32> buf{};
    const auto [ptr, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
    if (ec != std::errc())
        return "0";
    return std::string(buf.data(), ptr);
}

} // namespace

ToolTableFile parseToolTable(std::string_view text, const std::string &fileName, double mmPerUnit)
{
    ToolTableFile out;
    Reader reader(fileName, mmPerUnit, out);
    if (text.substr(0, 3) == "\xEF\xBB\xBF")
        text.remove_prefix(3);
    std::uint32_t lineNumber = 0;
    while (!text.empty()) {
        ++lineNumber;
        const std::size_t nl = text.find('\n');
        reader.line(text.substr(0, nl), lineNumber);
        if (nl == std::string_view::npos)
            break;
        text.remove_prefix(nl + 1);
    }
    reader.finish();
    return out;
}

ToolTableFile readToolTable(const std::string &path, double mmPerUnit)
{
    auto unreadable = [&](std::string message) {
        ToolTableFile out;
        out.diagnostics.push_back(
            {path, 0, 0, Severity::Error, std::string(c::kUnreadable), std::move(message)});
        return out;
    };
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        return unreadable(std::filesystem::exists(path, ec) ? "The tool table is not a file."
                                                            : "The tool table does not exist.");
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec && size > kMaxFileBytes)
        return unreadable("The file is too large to be a tool table ("
                          + std::to_string(size / (1024 * 1024)) + " MB).");
    std::ifstream f(path, std::ios::binary);
    if (!f)
        return unreadable("The tool table cannot be read.");
    const std::string text{std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
    if (f.bad())
        return unreadable("Reading the tool table failed.");
    return parseToolTable(text, path, mmPerUnit);
}

std::string writeToolTable(const ToolTable &tools, double mmPerUnit)
{
    std::string out;
    for (const auto &[number, entry] : tools) {
        const std::string n = std::to_string(number);
        out += "T" + n + " P" + n + " Z" + shortest(entry.lengthMm / mmPerUnit) + " D"
               + shortest(entry.diameterMm / mmPerUnit);
        if (!entry.description.empty()) {
            std::string remark = entry.description;
            std::replace_if(
                remark.begin(), remark.end(), [](char ch) { return ch == '\n' || ch == '\r'; },
                ' ');
            out += " ;" + remark;
        }
        out += '\n';
    }
    return out;
}

} // namespace hexamill::gcode
