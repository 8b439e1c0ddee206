#pragma once

#include "gcode/diagnostic_sink.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace hexamill::gcode {

// ---------------------------------------------------------------------------------------------
// Numbers

enum class NumberStatus : std::uint8_t {
    Ok,            ///< a number, `value` holds it
    Missing,       ///< no digit at all ("X", "X-", "X.")
    TwoPoints,     ///< "1.2.3"
    Exponent,      ///< "1.5e-3": exponent notation is not G-code
    DecimalComma,  ///< "0,8128"
    TooManyDigits, ///< more than kMaxNumberDigits digits
};

/// More digits than this in one number are rejected (no real program needs them; 40-digit
/// numbers are garbage or an attack on the parser).
inline constexpr int kMaxNumberDigits = 32;

/// A decimal number as read from the text.
struct ScannedNumber
{
    double value = 0.0;              ///< correctly rounded value (when status == Ok)
    std::uint64_t mantissa = 0;      ///< all digits as one integer (exact when digits <= 19)
    std::int32_t fractionDigits = 0; ///< digits after the decimal point
    std::int32_t digits = 0;         ///< digit characters read
    bool negative = false;
    NumberStatus status = NumberStatus::Ok;
    const char *end = nullptr; ///< first character after the number (after the junk on error)
};

/// Reads a number at `p` the way LinuxCNC does: optional sign, digits with at most one decimal
/// point, leading/trailing digits optional (".5", "5.", "-.5", "+1"), and spaces or tabs
/// allowed between any of these characters ("1 0" is 10). No exponent. Exact decimal fast
/// path (Clinger: mantissa <= 2^53 and <= 22 fraction digits give one correctly rounded
/// division), std::from_chars otherwise. Never reads at or beyond `end`. For the numbers of
/// G and M codes (`integerCode`) a following 'e' is a new word, as in LinuxCNC ("M66E0").
ScannedNumber scanNumber(const char *p, const char *end, bool integerCode = false);

/// `value` in tenths when the number is a valid G/M code number (integer or one decimal:
/// "1", "01", "59.1", "92.10"); -1 otherwise (negative, G1.25, too big).
int codeTenths(const ScannedNumber &number);

// ---------------------------------------------------------------------------------------------
// Blocks

/// A slice of the source text (no copy).
struct TextSlice
{
    const char *begin = nullptr;
    std::uint32_t size = 0;
    std::uint32_t offset = 0; ///< byte offset of the slice from the start of its line

    std::string_view view() const { return {begin, size}; }
};

/// One line of G-code, split into words. Reused for every line: only the scalars are reset,
/// the arrays are valid where `words` (or the counts) say so. No heap memory.
struct Block
{
    enum class Kind : std::uint8_t {
        Normal,  ///< words, comments or nothing
        Percent, ///< a '%' delimiter line
        Deleted, ///< starts with '/' and block delete is on: not executed
    };
    static constexpr int kMaxCodes = 16;   ///< G or M codes on one line
    static constexpr int kMaxMessages = 4; ///< (MSG, ...) comments on one line

    const char *lineStart = nullptr;
    std::uint32_t line = 0; ///< 1-based
    Kind kind = Kind::Normal;
    bool error = false;    ///< a lexical error was reported: the block must not run
    bool nonAscii = false; ///< the line has UTF-8 before some word (columns count code points)
    bool content = false;  ///< any word, code or comment
    /// The line uses the RS274/NGC language (a parameter, an expression, an O-word, a DEBUG,
    /// PRINT or ABORT comment): the lexer stopped there, the language path reads it.
    bool language = false;
    /// Once-per-line errors already reported (a bit set of OnceFlags).
    std::uint8_t unsupportedKinds = 0;
    /// Bits of `unsupportedKinds` (the same form as MotionFlags).
    enum OnceFlags : std::uint8_t {
        kOnceParameters = 1 << 0,  ///< "#1", "#<name>"
        kOnceExpressions = 1 << 1, ///< "[1 + 2]"
        kOnceUvwAxes = 1 << 2,     ///< U, V and W words
        kOnceOWords = 1 << 4,      ///< O-words
        kOnceManyG = 1 << 5,       ///< more than kMaxCodes G codes
        kOnceManyM = 1 << 6,       ///< more than kMaxCodes M codes
    };
    /// An O-word that opens (+1: sub, if, while, do, repeat) or closes (-1: endsub, endif,
    /// endwhile, endrepeat) a block of lines that may not run as written.
    std::int8_t nesting = 0;

    std::uint32_t words = 0; ///< bit i: letter 'A' + i present (not G and M)
    /// Letters whose value could not be read (a parameter, an expression, a bad number): the
    /// interpreter treats what they would have set as unknown rather than wrong.
    std::uint32_t unknown = 0;
    std::array<double, 26> value;
    std::array<std::uint32_t, 26> offset; ///< byte offset of each word's letter in the line

    std::uint8_t gCount = 0;
    std::uint8_t mCount = 0;
    std::uint8_t messageCount = 0;
    std::array<std::uint16_t, kMaxCodes> g;       ///< G codes in tenths (G59.1 -> 591)
    std::array<std::uint32_t, kMaxCodes> gOffset; ///< their byte offsets
    std::array<std::uint16_t, kMaxCodes> m;       ///< M codes in tenths
    std::array<std::uint32_t, kMaxCodes> mOffset;
    std::array<TextSlice, kMaxMessages> messages; ///< (MSG, text): the text
    /// Polar coordinates (the language path reads them): bit 0 "@distance", bit 1 "^angle";
    /// the interpreter turns them into X and Y.
    std::uint8_t polar = 0;
    std::array<double, 2> polarValue;
    std::array<std::uint32_t, 2> polarOffset; ///< byte offsets of '@' and '^'

    static constexpr std::uint32_t bit(char letter) { return 1u << (letter - 'A'); }
    bool has(char letter) const { return (words & bit(letter)) != 0; }
    double get(char letter) const { return value[static_cast<std::size_t>(letter - 'A')]; }
    std::uint32_t offsetOf(char letter) const
    {
        return offset[static_cast<std::size_t>(letter - 'A')];
    }
    /// 1-based column of a byte offset of this line (in characters, not bytes).
    std::uint32_t column(std::uint32_t byteOffset) const;
    std::uint32_t columnOf(char letter) const { return column(offsetOf(letter)); }

    void reset(const char *start, std::uint32_t lineNumber)
    {
        lineStart = start;
        line = lineNumber;
        kind = Kind::Normal;
        error = nonAscii = content = language = false;
        unsupportedKinds = 0;
        nesting = 0;
        words = unknown = 0;
        gCount = mCount = messageCount = 0;
        polar = 0;
    }
};

struct LexerOptions
{
    bool blockDelete = true;
    std::size_t maxLineLength = 4096;
};

/// The one-pass tokenizer: splits the text into lines (LF, CRLF or CR) and each line into
/// words, comments and messages, reporting every lexical problem with line and column.
/// Never allocates, never copies the text.
class Lexer
{
public:
    /// `text` is the whole file (for byte offsets in messages); lexing starts at `begin`
    /// (after a BOM).
    Lexer(std::string_view text, std::size_t begin, DiagnosticSink &sink,
          const LexerOptions &options);

    /// Reads the next line into `block`. False at the end of the text.
    bool next(Block &block);

    /// After the program end (M2/M30, or the closing % when `strict`): finds the first line with
    /// anything that would be a block (`strict`: anything but white space). Reports nothing;
    /// returns that line (0 if none) and its column, and consumes the rest of the text.
    std::uint32_t findContent(bool strict, std::uint32_t *column);

    std::uint32_t lineCount() const { return m_line; }
    /// Goes on at byte `offset` of the text (the start of a line), which is line `line`.
    void seek(std::size_t offset, std::uint32_t line)
    {
        m_p = m_text + offset;
        m_line = line - 1;
    }
    /// Byte offset of the next character to read.
    std::size_t position() const { return static_cast<std::size_t>(m_p - m_text); }
    std::size_t size() const { return static_cast<std::size_t>(m_end - m_text); }

private:
    [[gnu::always_inline]] inline const char *quickWord(Block &b, const char *q);
    // lexer.cpp: lines and words
    const char *lexWord(Block &b, const char *q);
    const char *storeCode(Block &b, char letter, const ScannedNumber &n, std::uint32_t offset);
    // lexer_comments.cpp
    const char *lexComment(Block &b, const char *q);
    const char *lexLineComment(Block &b, const char *q);
    // lexer_errors.cpp: what is not a word, and what is not supported
    const char *numberError(Block &b, char letter, const ScannedNumber &n, std::uint32_t offset);
    const char *unsupportedAxis(Block &b, const char *start, const char *q, std::uint32_t offset);
    const char *lexOther(Block &b, const char *q);
    const char *language(Block &b, const char *q);
    const char *binary(Block &b, const char *q);
    const char *invalidUtf8(Block &b, const char *q, bool inComment);
    /// The end of the line at q (its line break or the end of the text).
    const char *skipLine(const char *q) const
    {
        while (q < m_end && *q != '\n' && *q != '\r')
            ++q;
        return q;
    }
    /// After the line break at q (LF, CRLF or CR), if any.
    const char *endLine(const char *q) const
    {
        if (q < m_end) {
            if (*q == '\r') {
                ++q;
                if (q < m_end && *q == '\n')
                    ++q;
            } else if (*q == '\n') {
                ++q;
            }
        }
        return q;
    }
    void tooLong(Block &b, const char *q);
    std::uint32_t col(const Block &b, const char *q) const
    {
        return b.column(static_cast<std::uint32_t>(q - b.lineStart));
    }

    const char *m_text;
    const char *m_p;
    const char *m_end;
    const char *m_digitStop; ///< a non-digit at or after every digit run that starts before it
    DiagnosticSink &m_sink;
    LexerOptions m_options;
    std::uint32_t m_line = 0;
    DiagnosticSink::Mark m_lineMark; ///< the diagnostics before the current line
};

/// Length of the valid UTF-8 sequence at p (1-4), or 0 if the bytes are not valid UTF-8.
int utf8SequenceLength(const char *p, const char *end);

} // namespace hexamill::gcode
