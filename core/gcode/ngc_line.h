#pragma once

// One source line of the RS274/NGC language compiled once (ARCHITECTURE.md §4.2): its words
// with their values as constants or expressions, its parameter assignments, its message
// comments, or its O-word statement. Plain lines never come here: the lexer reads them.

#include "gcode/expression.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hexamill::gcode::ngc {

enum class OKind : std::uint8_t {
    None, ///< not an O-word line
    Sub,
    EndSub,
    Call,
    Return,
    If,
    ElseIf,
    Else,
    EndIf,
    While,
    EndWhile,
    Do,
    Repeat,
    EndRepeat,
    Break,
    Continue,
};

std::string_view oKindName(OKind kind);

struct WordItem
{
    char letter = 'G';        ///< upper case
    std::uint32_t offset = 0; ///< byte offset of the letter in the line
    bool constant = true;
    double value = 0.0; ///< when constant
    ExprRef expr;       ///< otherwise
};

struct Assignment
{
    ExpressionCompiler::Target target;
    ExprRef value;
};

struct CommentItem
{
    enum class Kind : std::uint8_t { Msg, Debug, Print, Abort };
    Kind kind = Kind::Msg;
    std::uint32_t offset = 0; ///< of the '('
    std::string text;         ///< after "MSG," etc., as written
};

/// A compiled line.
struct NgcLine
{
    bool error = false;            ///< it could not be compiled: it must not run
    std::uint32_t errorOffset = 0; ///< where and why (reported when the line runs)
    std::string errorMessage;
    std::string_view errorCode; ///< when not the usual one (see compileErrorCode)
    bool nonAscii = false;
    OKind okind = OKind::None;
    std::string label;         ///< O-word label: "100" or "<name>" (lower case, no blanks)
    std::uint32_t oOffset = 0; ///< byte offset of the 'O'
    ExprRef labelExpr;         ///< a computed number, o[#1 + 100] (label is then "[]")
    ExprRef condition;         ///< if/elseif/while/repeat count/return and endsub value
    std::vector<ExprRef> args; ///< call arguments
    std::vector<WordItem> words;
    std::vector<Assignment> assigns;
    std::vector<CommentItem> comments;
};

/// The diagnostic code of a line that did not compile: gcode.unsupported for what HexaMill
/// does not run yet ("unsupported: ..."), else gcode.expression.
std::string_view compileErrorCode(const NgcLine &line);

/// A compile error: where and why.
struct CompileError
{
    std::uint32_t offset = 0;
    std::string message;
};

/// Compiles the line `line` (its text without the line break; a leading '/' already removed
/// or kept as the caller decides). Names are interned into `names`, expressions appended to
/// `pool`. On error, `out.error` is set and `error` says why.
void compileLine(std::string_view line, ExpressionPool &pool, NameTable &names, NgcLine &out,
                 CompileError &error);

/// Whether `line` (without its break) is an O-word line: its first character that is not a
/// blank, after an optional '/' and N word, is 'O'. Cheap, for the scan of a file.
bool isOWordLine(std::string_view line);

} // namespace hexamill::gcode::ngc
