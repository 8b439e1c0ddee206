// RS274/NGC expressions: the compiler (text -> postfix) and the evaluator (ARCHITECTURE.md §4.2).

#include "gcode/expression.h"

#include "gcode/diagnostic_sink.h"
#include "gcode/lexer.h"
#include "hexamill/common/units.h"

#include <cmath>
#include <cstdio>

namespace hexamill::gcode::ngc {

namespace {

// Trigonometry in long double, as LinuxCNC's interpreter computes it (measured with rs274:
// SIN[30] is 0.5 exactly, SIN[180] a little below zero, ASIN[0.5] 30 exactly); in double the
// last bit differs, and a sign of a result near zero with it (which MOD, FIX and EQ show).
constexpr long double kPiL = 3.141592653589793238462643383279502884L;

long double radians(double degrees)
{
    return static_cast<long double>(degrees) * kPiL / 180.0L;
}

double degrees(long double radians)
{
    return static_cast<double>(radians * 180.0L / kPiL);
}

} // namespace

namespace {

/// LinuxCNC compares with a tolerance: EQ and NE treat values closer than this as equal.
constexpr double kEqualTolerance = 1e-4;

std::uint64_t hashName(std::string_view s)
{
    std::uint64_t h = 1469598103934665603ull; // FNV-1a
    for (const char c : s) {
        h ^= static_cast<unsigned char>(c);
        h *= 1099511628211ull;
    }
    return h;
}

struct FunctionName
{
    std::string_view name;
    Op op;
};
constexpr FunctionName kFunctions[] = {
    {"abs", Op::Abs},     {"acos", Op::Acos},     {"asin", Op::Asin}, {"atan", Op::Atan2},
    {"cos", Op::Cos},     {"exp", Op::Exp},       {"fix", Op::Fix},   {"fup", Op::Fup},
    {"round", Op::Round}, {"ln", Op::Ln},         {"sin", Op::Sin},   {"sqrt", Op::Sqrt},
    {"tan", Op::Tan},     {"exists", Op::Exists},
};

bool isLetter(char c)
{
    return c >= 'a' && c <= 'z';
}

} // namespace

std::uint32_t NameTable::intern(std::string_view name)
{
    if (m_names.size() * 2 >= m_buckets.size()) {
        // Grow and rehash: keep the table at most half full.
        std::vector<std::uint32_t> buckets(std::max<std::size_t>(64, m_buckets.size() * 2), 0);
        for (std::uint32_t id = 0; id < m_names.size(); ++id) {
            std::size_t i = hashName(m_names[id]) & (buckets.size() - 1);
            while (buckets[i] != 0)
                i = (i + 1) & (buckets.size() - 1);
            buckets[i] = id + 1;
        }
        m_buckets.swap(buckets);
    }
    std::size_t i = hashName(name) & (m_buckets.size() - 1);
    while (m_buckets[i] != 0) {
        const std::uint32_t id = m_buckets[i] - 1;
        if (m_names[id] == name)
            return id;
        i = (i + 1) & (m_buckets.size() - 1);
    }
    const auto id = static_cast<std::uint32_t>(m_names.size());
    m_names.emplace_back(name);
    m_buckets[i] = id + 1;
    return id;
}

ExpressionCompiler::ExpressionCompiler(ExpressionPool &pool, NameTable &names,
                                       std::string_view text,
                                       const std::vector<std::uint32_t> &origin)
    : m_pool(pool)
    , m_names(names)
    , m_text(text)
    , m_origin(origin)
{}

std::uint32_t ExpressionCompiler::originOf(std::size_t pos) const
{
    if (m_origin.empty())
        return static_cast<std::uint32_t>(pos);
    return pos < m_origin.size() ? m_origin[pos] : m_origin.back() + 1;
}

bool ExpressionCompiler::fail(std::size_t pos, std::string message)
{
    if (m_error.empty()) {
        m_error = std::move(message);
        m_errorOffset = originOf(pos);
    }
    return false;
}

void ExpressionCompiler::emit(Op op, std::size_t pos, double value, std::uint32_t index)
{
    m_pool.code.push_back({op, originOf(pos), index, value});
}

ExprRef ExpressionCompiler::finish(std::uint32_t first)
{
    ExprRef ref;
    ref.first = first;
    ref.count = static_cast<std::uint32_t>(m_pool.code.size() - first);
    int depth = 0, most = 0;
    for (std::size_t i = first; i < m_pool.code.size(); ++i) {
        switch (m_pool.code[i].op) {
        case Op::Constant:
        case Op::Numbered:
        case Op::Named:
        case Op::Exists:
            ++depth;
            break;
        case Op::NumberedDyn:
        case Op::Negate:
        case Op::Abs:
        case Op::Acos:
        case Op::Asin:
        case Op::Cos:
        case Op::Exp:
        case Op::Fix:
        case Op::Fup:
        case Op::Round:
        case Op::Ln:
        case Op::Sin:
        case Op::Sqrt:
        case Op::Tan:
            break;
        default: // binary operators and ATAN
            --depth;
            break;
        }
        most = std::max(most, depth);
    }
    ref.depth = static_cast<std::uint16_t>(most);
    return ref;
}

bool ExpressionCompiler::bracketed(std::size_t &pos, ExprRef &out)
{
    const auto first = static_cast<std::uint32_t>(m_pool.code.size());
    if (!expression(pos, 0)) {
        m_pool.code.resize(first);
        return false;
    }
    out = finish(first);
    return true;
}

bool ExpressionCompiler::realValue(std::size_t &pos, ExprRef &out)
{
    const auto first = static_cast<std::uint32_t>(m_pool.code.size());
    if (!value(pos, 0)) {
        m_pool.code.resize(first);
        return false;
    }
    out = finish(first);
    return true;
}

bool ExpressionCompiler::expression(std::size_t &pos, int nesting)
{
    // pos is at '['. Precedence climbing over the five levels with an explicit operator stack,
    // so that long flat expressions need no recursion.
    if (nesting >= kMaxNesting)
        return fail(pos, "Expressions nested more than " + std::to_string(kMaxNesting)
                             + " brackets deep are not allowed.");
    const std::size_t open = pos;
    ++pos;
    struct Pending
    {
        Op op;
        int level;
        std::size_t at;
    };
    Pending stack[8];
    int top = 0;
    if (!value(pos, nesting + 1))
        return false;
    for (;;) {
        if (pos >= m_text.size())
            return fail(open, "The expression that starts here is not closed with ']'.");
        if (m_text[pos] == ']') {
            ++pos;
            break;
        }
        Op op{};
        int level = 0;
        const std::size_t at = pos;
        if (!binaryOperator(pos, op, level))
            return false;
        while (top > 0 && stack[top - 1].level >= level) {
            --top;
            emit(stack[top].op, stack[top].at);
        }
        stack[top++] = {op, level, at};
        if (!value(pos, nesting + 1))
            return false;
    }
    while (top > 0) {
        --top;
        emit(stack[top].op, stack[top].at);
    }
    return true;
}

bool ExpressionCompiler::binaryOperator(std::size_t &pos, Op &op, int &level)
{
    const std::string_view rest = m_text.substr(pos);
    struct Entry
    {
        std::string_view text;
        Op op;
        int level;
    };
    static constexpr Entry kOperators[] = {
        {"**", Op::Power, 5},        {"*", Op::Multiply, 4},  {"/", Op::Divide, 4},
        {"mod", Op::Modulo, 4},      {"+", Op::Add, 3},       {"-", Op::Subtract, 3},
        {"eq", Op::Equal, 2},        {"ne", Op::NotEqual, 2}, {"gt", Op::Greater, 2},
        {"ge", Op::GreaterEqual, 2}, {"lt", Op::Less, 2},     {"le", Op::LessEqual, 2},
        {"and", Op::And, 1},         {"or", Op::Or, 1},       {"xor", Op::Xor, 1},
    };
    for (const Entry &e : kOperators) {
        if (rest.substr(0, e.text.size()) == e.text) {
            op = e.op;
            level = e.level;
            pos += e.text.size();
            return true;
        }
    }
    if (rest.empty())
        return fail(pos, "The expression is not closed with ']'.");
    return fail(pos, cat("'", printableText(rest.substr(0, 1)),
                         "' is not an operator; expected one of + - * / ** MOD EQ NE GT GE LT "
                         "LE AND OR XOR or ']'."));
}

bool ExpressionCompiler::value(std::size_t &pos, int nesting)
{
    if (pos >= m_text.size())
        return fail(pos, "A value is missing at the end of the line.");
    const char c = m_text[pos];
    if (c == '[')
        return expression(pos, nesting);
    if (c == '#')
        return parameter(pos, nesting);
    if ((c == '-' || c == '+') && pos + 1 < m_text.size() && m_text[pos + 1] != '.'
        && !(m_text[pos + 1] >= '0' && m_text[pos + 1] <= '9')) {
        if (nesting >= kMaxNesting)
            return fail(pos, "Too many signs in a row.");
        const std::size_t at = pos++;
        if (!value(pos, nesting + 1))
            return false;
        if (c == '-')
            emit(Op::Negate, at);
        return true;
    }
    if (isLetter(c))
        return function(pos, nesting);
    return number(pos);
}

bool ExpressionCompiler::number(std::size_t &pos)
{
    const char *begin = m_text.data() + pos;
    const char *end = m_text.data() + m_text.size();
    const ScannedNumber n = scanNumber(begin, end, false);
    switch (n.status) {
    case NumberStatus::Ok:
        break;
    case NumberStatus::Missing:
        if (pos < m_text.size() && m_text[pos] == ']')
            return fail(pos, "A value is missing before ']'.");
        return fail(pos, pos < m_text.size()
                             ? cat("'", printableText(m_text.substr(pos, 1)),
                                   "' cannot start a value; expected a number, '[', '#' or a "
                                   "function.")
                             : std::string("A value is missing at the end of the line."));
    case NumberStatus::TwoPoints:
        return fail(pos, "This number has two decimal points.");
    case NumberStatus::Exponent:
        return fail(pos, "Exponent notation (e.g. 1.5e-3) is not G-code; write the number out "
                         "in full.");
    case NumberStatus::DecimalComma:
        return fail(pos, "G-code numbers use a decimal point, not a comma.");
    case NumberStatus::TooManyDigits:
        return fail(pos,
                    "This number has more than " + std::to_string(kMaxNumberDigits) + " digits.");
    }
    emit(Op::Constant, pos, n.value);
    pos = static_cast<std::size_t>(n.end - m_text.data());
    return true;
}

bool ExpressionCompiler::function(std::size_t &pos, int nesting)
{
    std::size_t e = pos;
    while (e < m_text.size() && isLetter(m_text[e]))
        ++e;
    const std::string_view name = m_text.substr(pos, e - pos);
    const FunctionName *found = nullptr;
    for (const FunctionName &f : kFunctions)
        if (f.name == name)
            found = &f;
    if (!found)
        return fail(pos, cat("'", printableText(name, 40),
                             "' is not a function; the functions are ABS ACOS ASIN ATAN COS "
                             "EXISTS EXP FIX FUP LN ROUND SIN SQRT TAN."));
    const std::size_t at = pos;
    pos = e;
    if (pos >= m_text.size() || m_text[pos] != '[')
        return fail(pos, cat(std::string(name), " needs its argument in brackets, e.g. ",
                             std::string(name), "[1]."));
    if (found->op == Op::Exists) {
        // EXISTS[#<name>]: the argument is a name, not a value.
        std::size_t p = pos + 1;
        if (p + 1 >= m_text.size() || m_text[p] != '#' || m_text[p + 1] != '<')
            return fail(p, "EXISTS takes a named parameter, e.g. EXISTS[#<depth>].");
        const std::size_t close = m_text.find('>', p + 2);
        if (close == std::string_view::npos)
            return fail(p, "The parameter name is not closed with '>'.");
        const std::string_view pname = m_text.substr(p + 2, close - p - 2);
        if (pname.empty())
            return fail(p, "The parameter name is empty.");
        p = close + 1;
        if (p >= m_text.size() || m_text[p] != ']')
            return fail(p, "EXISTS[...] is not closed with ']'.");
        emit(Op::Exists, at, 0.0, m_names.intern(pname));
        pos = p + 1;
        return true;
    }
    if (!expression(pos, nesting + 1))
        return false;
    if (found->op == Op::Atan2) {
        if (pos >= m_text.size() || m_text[pos] != '/')
            return fail(pos, "ATAN takes two arguments: ATAN[y]/[x].");
        ++pos;
        if (pos >= m_text.size() || m_text[pos] != '[')
            return fail(pos, "ATAN takes two arguments: ATAN[y]/[x].");
        if (!expression(pos, nesting + 1))
            return false;
    }
    emit(found->op, at);
    return true;
}

bool ExpressionCompiler::parameter(std::size_t &pos, int nesting)
{
    Target t;
    if (!parameterTarget(pos, t))
        return false;
    (void) nesting;
    if (t.named)
        emit(Op::Named, t.offset, 0.0, t.id);
    else if (!t.dynamic)
        emit(Op::Numbered, t.offset, 0.0, static_cast<std::uint32_t>(t.index));
    else
        emit(Op::NumberedDyn, t.offset);
    return true;
}

bool ExpressionCompiler::parameterTarget(std::size_t &pos, Target &out)
{
    // pos at '#'. Forms: #12, #<name>, #[expr], ##12 (the parameter whose number #12 holds).
    const std::size_t at = pos;
    out.offset = originOf(at);
    ++pos;
    if (pos >= m_text.size())
        return fail(at, "'#' needs a parameter number or <name> after it.");
    const char c = m_text[pos];
    if (c == '<') {
        const std::size_t close = m_text.find('>', pos + 1);
        if (close == std::string_view::npos)
            return fail(at, "The parameter name is not closed with '>'.");
        const std::string_view name = m_text.substr(pos + 1, close - pos - 1);
        if (name.empty())
            return fail(at, "The parameter name between '<' and '>' is empty.");
        out.named = true;
        out.id = m_names.intern(name);
        pos = close + 1;
        return true;
    }
    if (c == '[' || c == '#') {
        const auto first = static_cast<std::uint32_t>(m_pool.code.size());
        const bool ok = c == '[' ? expression(pos, 1) : parameter(pos, 1);
        if (!ok)
            return false;
        out.dynamic = true;
        out.indexExpr = finish(first);
        return true;
    }
    const char *begin = m_text.data() + pos;
    const ScannedNumber n = scanNumber(begin, m_text.data() + m_text.size(), true);
    if (n.status != NumberStatus::Ok || n.negative || c == '+' || c == '-')
        return fail(at, "'#' needs a parameter number or <name> after it.");
    const double rounded = std::nearbyint(n.value);
    if (std::abs(n.value - rounded) > 1e-4)
        return fail(at,
                    cat("#", formatNumber(n.value, 6), ": parameter numbers are whole numbers."));
    if (rounded < 1 || rounded > 5601)
        return fail(at, cat("#", formatNumber(n.value, 6),
                            " is out of range: numbered parameters are #1 ... #5601."));
    out.index = rounded;
    pos = static_cast<std::size_t>(n.end - m_text.data());
    return true;
}

bool ExpressionPool::evaluate(const ExprRef &expr, ParameterReader &params, double &out,
                              EvalError &error, std::vector<double> &stack) const
{
    if (stack.size() < static_cast<std::size_t>(expr.depth) + 1)
        stack.resize(static_cast<std::size_t>(expr.depth) + 1);
    double *s = stack.data();
    int top = 0; // number of values on the stack
    const Instruction *ins = code.data() + expr.first;
    const Instruction *end = ins + expr.count;
    const auto bad = [&](const Instruction &i, std::string message) {
        error.offset = i.offset;
        error.message = std::move(message);
        return false;
    };
    // Every step is checked, as LinuxCNC does ("Calculation resulted in 'infinity'"): an
    // overflow inside the expression is an error even when a later step would hide it.
    const auto notFinite = [&](const Instruction &i, double v) {
        return bad(i, std::isnan(v) ? "The calculation here gives no number (NaN)."
                                    : "The calculation here overflows to infinity.");
    };
    for (; ins < end; ++ins) {
        const Instruction &i = *ins;
        switch (i.op) {
        case Op::Constant:
            s[top++] = i.value;
            continue;
        case Op::Numbered:
            if (!params.numbered(static_cast<double>(i.index), i.offset, s[top]))
                return false;
            ++top;
            continue;
        case Op::NumberedDyn:
            if (!params.numbered(s[top - 1], i.offset, s[top - 1]))
                return false;
            continue;
        case Op::Named:
            if (!params.named(i.index, i.offset, s[top]))
                return false;
            ++top;
            continue;
        case Op::Exists:
            s[top++] = params.exists(i.index) ? 1.0 : 0.0;
            continue;
        case Op::Negate:
            s[top - 1] = -s[top - 1];
            continue;
        default:
            break;
        }
        if (i.op >= Op::Power && i.op <= Op::Xor) {
            const double r = s[--top];
            double &l = s[top - 1];
            switch (i.op) {
            case Op::Power:
                if (l < 0.0 && r != std::floor(r))
                    return bad(i, "A negative number cannot be raised to a fractional power.");
                l = std::pow(l, r);
                break;
            case Op::Multiply:
                l *= r;
                break;
            case Op::Divide:
                if (r == 0.0)
                    return bad(i, "Division by zero.");
                l /= r;
                break;
            case Op::Modulo:
                if (r == 0.0)
                    return bad(i, "MOD by zero.");
                l = std::fmod(l, r);
                if (l < 0.0)
                    l += std::abs(r);
                break;
            case Op::Add:
                l += r;
                break;
            case Op::Subtract:
                l -= r;
                break;
            case Op::Equal:
                l = std::abs(l - r) < kEqualTolerance ? 1.0 : 0.0;
                break;
            case Op::NotEqual:
                l = std::abs(l - r) < kEqualTolerance ? 0.0 : 1.0;
                break;
            case Op::Greater:
                l = l > r ? 1.0 : 0.0;
                break;
            case Op::GreaterEqual:
                l = l >= r ? 1.0 : 0.0;
                break;
            case Op::Less:
                l = l < r ? 1.0 : 0.0;
                break;
            case Op::LessEqual:
                l = l <= r ? 1.0 : 0.0;
                break;
            case Op::And:
                l = (l != 0.0 && r != 0.0) ? 1.0 : 0.0;
                break;
            case Op::Or:
                l = (l != 0.0 || r != 0.0) ? 1.0 : 0.0;
                break;
            default: // Xor
                l = ((l != 0.0) != (r != 0.0)) ? 1.0 : 0.0;
                break;
            }
            if (!std::isfinite(l)) [[unlikely]]
                return notFinite(i, l);
            continue;
        }
        double &v = s[top - 1];
        switch (i.op) {
        case Op::Abs:
            v = std::abs(v);
            break;
        case Op::Acos:
            if (v < -1.0 || v > 1.0)
                return bad(i, cat("ACOS of ", formatNumber(v, 6),
                                  ": the argument must be within -1 ... 1."));
            v = degrees(std::acos(static_cast<long double>(v)));
            break;
        case Op::Asin:
            if (v < -1.0 || v > 1.0)
                return bad(i, cat("ASIN of ", formatNumber(v, 6),
                                  ": the argument must be within -1 ... 1."));
            v = degrees(std::asin(static_cast<long double>(v)));
            break;
        case Op::Atan2: {
            const double x = s[--top];
            double &y = s[top - 1];
            y = degrees(std::atan2(static_cast<long double>(y), static_cast<long double>(x)));
            break;
        }
        case Op::Cos:
            v = static_cast<double>(std::cos(radians(v)));
            break;
        case Op::Exp:
            v = std::exp(v);
            break;
        case Op::Fix:
            v = std::floor(v);
            break;
        case Op::Fup:
            v = std::ceil(v);
            break;
        case Op::Round:
            v = std::round(v);
            break;
        case Op::Ln:
            if (v <= 0.0)
                return bad(
                    i, cat("LN of ", formatNumber(v, 6), ": the argument must be greater than 0."));
            v = std::log(v);
            break;
        case Op::Sin:
            v = static_cast<double>(std::sin(radians(v)));
            break;
        case Op::Sqrt:
            if (v < 0.0)
                return bad(
                    i, cat("SQRT of ", formatNumber(v, 6), ": the argument cannot be negative."));
            v = std::sqrt(v);
            break;
        case Op::Tan:
            v = static_cast<double>(std::tan(radians(v)));
            break;
        default:
            break;
        }
        if (!std::isfinite(v)) [[unlikely]]
            return notFinite(i, v);
    }
    out = s[0];
    if (!std::isfinite(out)) {
        error.offset = expr.count ? code[expr.first + expr.count - 1].offset : 0;
        error.message = "The expression's value is not a finite number.";
        return false;
    }
    return true;
}

std::string debugNumber(double value)
{
    // LinuxCNC prints values within 1e-4 of zero as 0.000000 (measured with rs274: 0.00005
    // and -0.0 print so, 0.0001 prints 0.000100); the value itself keeps its digits.
    if (std::fabs(value) < 1e-4)
        value = 0.0;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%f", value);
    return buf;
}

} // namespace hexamill::gcode::ngc
