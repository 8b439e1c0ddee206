// The (STOCK ...) comment (hexamill/validate/stock.h): found by a scan of the raw text, since
// the lexer drops comments; a bad comment is a warning and the stock falls back to the
// program's extents.

#include "hexamill/validate/stock.h"
#include "validate/codes.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>

namespace hexamill::validate {

namespace {

/// What one STOCK comment said, in its own units.
struct StockWords
{
    std::array<std::vector<double>, 3> corner; ///< X, Y, Z values in the order written
    std::array<std::optional<double>, 3> size; ///< W, L, H
    std::optional<double> mmPerUnit;           ///< MM or IN in the comment
};

/// Reads one comment's words; a problem is a message and the column (1-based, in the line)
/// where it is.
class StockCommentReader
{
public:
    StockCommentReader(std::string_view body, std::uint32_t firstColumn)
        : m_text(body)
        , m_column0(firstColumn)
    {}

    /// False with `error` and `errorColumn` set on the first problem.
    bool read(StockWords &words)
    {
        while (skipSeparators()) {
            const std::size_t start = m_pos;
            std::string word;
            while (m_pos < m_text.size() && std::isalpha(static_cast<unsigned char>(m_text[m_pos])))
                word += char(std::toupper(static_cast<unsigned char>(m_text[m_pos++])));
            if (word == "MM" || word == "IN" || word == "INCH") {
                words.mmPerUnit = word == "MM" ? 1.0 : 25.4;
                continue;
            }
            if (word.size() != 1 || std::string_view("XYZWLH").find(word[0]) == std::string::npos)
                return fail(start, word.empty() ? "unexpected character '"
                                                      + std::string(1, m_text[start]) + "'"
                                                : "unknown word '" + word + "'");
            const std::size_t afterLetter = m_pos;
            skipEquals();
            const std::optional<double> v = number();
            if (!v)
                return fail(afterLetter, std::string("bad number after ") + word[0]);
            if (!store(word[0], *v, words))
                return fail(start, std::string(1, word[0]) + " given too often");
        }
        return true;
    }

    std::string error;
    std::uint32_t errorColumn = 0;

private:
    bool skipSeparators()
    {
        while (m_pos < m_text.size()
               && (std::isspace(static_cast<unsigned char>(m_text[m_pos])) || m_text[m_pos] == ','
                   || m_text[m_pos] == ':' || m_text[m_pos] == ';'))
            ++m_pos;
        return m_pos < m_text.size();
    }

    void skipEquals()
    {
        while (m_pos < m_text.size() && (m_text[m_pos] == ' ' || m_text[m_pos] == '\t'))
            ++m_pos;
        if (m_pos < m_text.size() && m_text[m_pos] == '=')
            ++m_pos;
        while (m_pos < m_text.size() && (m_text[m_pos] == ' ' || m_text[m_pos] == '\t'))
            ++m_pos;
    }

    /// [+-] digits [. digits]: the G-code number form (no exponent).
    std::optional<double> number()
    {
        std::size_t p = m_pos;
        const bool negative = p < m_text.size() && m_text[p] == '-';
        if (p < m_text.size() && (m_text[p] == '+' || m_text[p] == '-'))
            ++p;
        const std::size_t first = p;
        int digits = 0;
        bool point = false;
        for (; p < m_text.size(); ++p) {
            const char c = m_text[p];
            if (c == '.' && !point)
                point = true;
            else if (c >= '0' && c <= '9')
                ++digits;
            else
                break;
        }
        // A number glued to anything but the next word ("12abc", "1.2.3") is bad.
        const bool ends
            = p >= m_text.size()
              || !(std::isalnum(static_cast<unsigned char>(m_text[p])) || m_text[p] == '.')
              || std::string_view("XYZWLHMIxyzwlhmi").find(m_text[p]) != std::string_view::npos;
        if (digits == 0 || !ends)
            return std::nullopt;
        // from_chars is exact (as the lexer's numbers); "5." and ".5" need a digit beside the
        // point.
        std::string digitsText(m_text.substr(first, p - first));
        if (digitsText.front() == '.')
            digitsText.insert(0, 1, '0');
        double value = 0.0;
        const auto r
            = std::from_chars(digitsText.data(), digitsText.data() + digitsText.size(), value);
        if (r.ec != std::errc() || !std::isfinite(value))
            return std::nullopt;
        m_pos = p;
        return negative ? -value : value;
    }

    static bool store(char letter, double v, StockWords &words)
    {
        const std::size_t axis = std::string_view("XYZ").find(letter);
        if (axis != std::string::npos) {
            words.corner[axis].push_back(v);
            return words.corner[axis].size() <= 2;
        }
        std::optional<double> &size = words.size[std::string_view("WLH").find(letter)];
        if (size)
            return false;
        size = v;
        return true;
    }

    bool fail(std::size_t at, std::string message)
    {
        error = std::move(message);
        errorColumn = m_column0 + std::uint32_t(at);
        return false;
    }

    std::string_view m_text;
    std::uint32_t m_column0;
    std::size_t m_pos = 0;
};

/// The box of what was read, or the reason there is none.
std::optional<StockBox> stockBoxOf(const StockWords &w, double mmPerUnit, std::string &why)
{
    static constexpr char kAxes[] = "XYZ";
    static constexpr char kSizes[] = "WLH";
    StockBox box;
    for (std::size_t i = 0; i < 3; ++i) {
        const std::vector<double> &c = w.corner[i];
        if (c.size() == 2 && w.size[i]) {
            why = std::string("both a second ") + kAxes[i] + " and " + kSizes[i] + " are given";
            return std::nullopt;
        }
        if (c.size() < 2 && !w.size[i]) {
            why = std::string("the size along ") + kAxes[i] + " is missing (" + kSizes[i]
                  + " or a second " + kAxes[i] + ")";
            return std::nullopt;
        }
        double lo = 0.0, hi = 0.0;
        if (c.size() == 2) {
            lo = std::min(c[0], c[1]);
            hi = std::max(c[0], c[1]);
        } else {
            const double size = *w.size[i];
            // Without a corner the stock starts at X0 Y0 and its top is at Z0.
            lo = !c.empty() ? c[0] : (i == 2 ? -size : 0.0);
            hi = lo + size;
        }
        if (!(hi > lo)) {
            why = std::string("the size along ") + kAxes[i] + " is not positive";
            return std::nullopt;
        }
        const double unit = w.mmPerUnit.value_or(mmPerUnit);
        box.min[Eigen::Index(i)] = lo * unit;
        box.max[Eigen::Index(i)] = hi * unit;
    }
    return box;
}

/// `(` at `open` starts a STOCK comment: the offset of the text after the keyword, else npos.
std::size_t stockKeywordEnd(std::string_view text, std::size_t open)
{
    std::size_t p = open + 1;
    while (p < text.size() && (text[p] == ' ' || text[p] == '\t'))
        ++p;
    static constexpr std::string_view kKeyword = "STOCK";
    if (text.size() - p < kKeyword.size())
        return std::string_view::npos;
    for (std::size_t k = 0; k < kKeyword.size(); ++k)
        if (std::toupper(static_cast<unsigned char>(text[p + k])) != kKeyword[k])
            return std::string_view::npos;
    p += kKeyword.size();
    // "(STOCKPILE ...)", "(STOCKS)", "(STOCK2 ...)" are other words; "(STOCKX0..." is not.
    const auto letter = [&](std::size_t i) {
        return i < text.size() && std::isalpha(static_cast<unsigned char>(text[i]));
    };
    if (p < text.size() && std::isdigit(static_cast<unsigned char>(text[p])))
        return std::string_view::npos;
    if (letter(p)
        && (letter(p + 1)
            || std::string_view("XYZWLHxyzwlh").find(text[p]) == std::string_view::npos))
        return std::string_view::npos;
    return p;
}

Diagnostic stockWarning(const std::string &file, std::uint32_t line, std::uint32_t column,
                        const char *code, std::string message)
{
    return Diagnostic{file, line, column, Severity::Warning, code, std::move(message)};
}

} // namespace

StockComment findStockComment(std::string_view text, const std::string &fileName, double mmPerUnit)
{
    StockComment out;
    std::uint32_t line = 1;
    std::size_t lineStart = 0, counted = 0;
    for (std::size_t open = text.find('('); open != std::string_view::npos;
         open = text.find('(', open + 1)) {
        const auto newlines = std::count(text.begin() + std::ptrdiff_t(counted),
                                         text.begin() + std::ptrdiff_t(open), '\n');
        if (newlines > 0) {
            line += std::uint32_t(newlines);
            lineStart = text.rfind('\n', open) + 1;
        }
        counted = open;
        const std::size_t body = stockKeywordEnd(text, open);
        if (body == std::string_view::npos)
            continue;
        const auto column = std::uint32_t(open - lineStart + 1);
        if (out.box) {
            out.diagnostics.push_back(stockWarning(fileName, line, column, codes::kStockRepeated,
                                                   "another STOCK comment: the one on line "
                                                       + std::to_string(out.line) + " is used"));
            continue;
        }
        std::size_t end = body;
        while (end < text.size() && text[end] != ')' && text[end] != '\n' && text[end] != '\r')
            ++end;
        StockCommentReader reader(text.substr(body, end - body),
                                  std::uint32_t(body - lineStart + 1));
        StockWords words;
        std::string why;
        if (!reader.read(words)) {
            out.diagnostics.push_back(
                stockWarning(fileName, line, reader.errorColumn, codes::kStockSyntax,
                             "STOCK comment ignored: " + reader.error
                                 + " (the form is (STOCK X.. Y.. Z.. W.. L.. H..))"));
        } else if (const std::optional<StockBox> box = stockBoxOf(words, mmPerUnit, why)) {
            out.box = box;
            out.line = line;
            out.column = column;
        } else {
            out.diagnostics.push_back(stockWarning(fileName, line, column, codes::kStockSize,
                                                   "STOCK comment ignored: " + why));
        }
    }
    return out;
}

} // namespace hexamill::validate
