#pragma once

// RS274/NGC expressions (ARCHITECTURE.md §4.2): compiled once per source line into a flat
// postfix program, evaluated every time the line runs. LinuxCNC 2.9's reading: binary
// operators in three levels of precedence above the logical ones (`**`; `* / MOD`; `+ -`;
// `EQ NE GT GE LT LE`; `AND OR XOR`), left to right within a level; unary functions with their
// argument in brackets; angles in degrees; a sign directly in front of a value belongs to it.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hexamill::gcode::ngc {

/// One postfix instruction.
enum class Op : std::uint8_t {
    Constant,    ///< push value
    Numbered,    ///< push numbered parameter #index
    NumberedDyn, ///< pop i, push #i
    Named,       ///< push named parameter (index = its id in the NameTable)
    Exists,      ///< push 1 if the named parameter exists, else 0
    Negate,
    // binary, in precedence order
    Power,
    Multiply,
    Divide,
    Modulo,
    Add,
    Subtract,
    Equal,
    NotEqual,
    Greater,
    GreaterEqual,
    Less,
    LessEqual,
    And,
    Or,
    Xor,
    // unary functions
    Abs,
    Acos,
    Asin,
    Atan2, ///< ATAN[y]/[x]: pops x, then y
    Cos,
    Exp,
    Fix,
    Fup,
    Round,
    Ln,
    Sin,
    Sqrt,
    Tan,
};

struct Instruction
{
    Op op = Op::Constant;
    std::uint32_t offset = 0; ///< byte offset of the operator or value in its line (errors)
    std::uint32_t index = 0;  ///< parameter number or name id
    double value = 0.0;
};

/// A compiled expression: `count` instructions from `first` in an ExpressionPool.
struct ExprRef
{
    std::uint32_t first = 0;
    std::uint32_t count = 0;
    std::uint16_t depth = 0; ///< stack depth it needs
    bool empty() const { return count == 0; }
};

/// Interned parameter names: "_x" and "foo" (lower case, blanks removed, no brackets).
class NameTable
{
public:
    std::uint32_t intern(std::string_view name);
    const std::string &name(std::uint32_t id) const { return m_names[id]; }
    std::size_t size() const { return m_names.size(); }
    static bool isGlobal(std::string_view name) { return !name.empty() && name[0] == '_'; }

private:
    std::vector<std::string> m_names;
    std::vector<std::uint32_t> m_buckets; ///< open addressing, 0 = empty, else id + 1
};

/// Everything evaluation needs from the outside: parameter reads.
class ParameterReader
{
public:
    virtual ~ParameterReader() = default;
    /// #index; false (and `error` set) when it cannot be read.
    virtual bool numbered(double index, std::uint32_t offset, double &value) = 0;
    virtual bool named(std::uint32_t id, std::uint32_t offset, double &value) = 0;
    virtual bool exists(std::uint32_t id) = 0;
};

/// An evaluation error: where (byte offset in the line) and why.
struct EvalError
{
    std::uint32_t offset = 0;
    std::string message;
};

/// Holds the instructions of every expression of a program.
class ExpressionPool
{
public:
    std::vector<Instruction> code;

    /// Evaluates; false with `error` set on a domain error (division by zero, SQRT of a
    /// negative, ...) or a parameter that cannot be read. Stack in `stack` (reused).
    bool evaluate(const ExprRef &expr, ParameterReader &params, double &out, EvalError &error,
                  std::vector<double> &stack) const;
};

/// Compiles expressions from a squeezed line (blanks removed, letters lower case outside
/// comments; see ngc_line.cpp). `origin[i]` is the byte offset in the real line of squeezed
/// character i (for columns).
class ExpressionCompiler
{
public:
    ExpressionCompiler(ExpressionPool &pool, NameTable &names, std::string_view text,
                       const std::vector<std::uint32_t> &origin);

    /// Deepest bracket nesting accepted (LinuxCNC has a small fixed limit; hostile files have
    /// 10^5 levels, which must not overflow the C++ stack).
    static constexpr int kMaxNesting = 64;

    /// `[expr]` at `pos`; advances `pos` past the closing bracket.
    bool bracketed(std::size_t &pos, ExprRef &out);
    /// A value as a word takes it: a number, `[expr]`, a parameter, a unary function, with an
    /// optional sign in front.
    bool realValue(std::size_t &pos, ExprRef &out);
    /// The parameter reference after '#' at `pos` (pos is at '#'): emits its read; `index`
    /// and `named` tell what it is when it is a constant reference, for assignments.
    struct Target
    {
        bool named = false;
        bool dynamic = false; ///< #[expr] or ##n: the index is the expression `indexExpr`
        std::uint32_t id = 0; ///< name id
        double index = 0.0;   ///< constant number
        ExprRef indexExpr;
        std::uint32_t offset = 0;
    };
    bool parameterTarget(std::size_t &pos, Target &out);

    const std::string &error() const { return m_error; }
    std::uint32_t errorOffset() const { return m_errorOffset; }

private:
    bool expression(std::size_t &pos, int nesting);
    bool value(std::size_t &pos, int nesting);
    bool parameter(std::size_t &pos, int nesting);
    bool function(std::size_t &pos, int nesting);
    bool number(std::size_t &pos);
    bool binaryOperator(std::size_t &pos, Op &op, int &level);
    bool fail(std::size_t pos, std::string message);
    void emit(Op op, std::size_t pos, double value = 0.0, std::uint32_t index = 0);
    std::uint32_t originOf(std::size_t pos) const;
    ExprRef finish(std::uint32_t first);

    ExpressionPool &m_pool;
    NameTable &m_names;
    std::string_view m_text;
    const std::vector<std::uint32_t> &m_origin;
    std::string m_error;
    std::uint32_t m_errorOffset = 0;
};

/// "5.000000" the way LinuxCNC writes a value into a (DEBUG, ...) message.
std::string debugNumber(double value);

} // namespace hexamill::gcode::ngc
