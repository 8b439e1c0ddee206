#include "cli/args.h"

#include <charconv>
#include <cmath>

namespace hexamill::cli {

std::optional<double> parseNumber(const std::string &token)
{
    if (token.empty())
        return std::nullopt;
    const char *begin = token.data();
    const char *end = begin + token.size();
    if (*begin == '+')
        ++begin;
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(begin, end, value, std::chars_format::general);
    if (ec != std::errc() || ptr != end || !std::isfinite(value))
        return std::nullopt;
    return value;
}

std::optional<Args> parseArgs(const std::vector<std::string> &tokens,
                              const std::vector<OptionSpec> &specs, std::string &error)
{
    Args args;
    for (std::size_t i = 0; i < tokens.size(); ++i) {
        const std::string &t = tokens[i];
        if (t.rfind("--", 0) != 0) {
            args.positional.push_back(t);
            continue;
        }
        const OptionSpec *spec = nullptr;
        for (const OptionSpec &s : specs)
            if (s.name == t)
                spec = &s;
        if (!spec) {
            error = "unknown option " + t;
            return std::nullopt;
        }
        if (args.has(t)) {
            error = "option " + t + " given twice";
            return std::nullopt;
        }
        std::vector<std::string> values;
        if (spec->min == spec->max) {
            for (int k = 0; k < spec->max; ++k) {
                if (i + 1 >= tokens.size() || tokens[i + 1].rfind("--", 0) == 0) {
                    error = "option " + t + " needs " + std::to_string(spec->max) + " value"
                            + (spec->max == 1 ? "" : "s");
                    return std::nullopt;
                }
                values.push_back(tokens[++i]);
            }
        } else {
            while (static_cast<int>(values.size()) < spec->max && i + 1 < tokens.size()
                   && parseNumber(tokens[i + 1]))
                values.push_back(tokens[++i]);
            if (static_cast<int>(values.size()) < spec->min) {
                error = "option " + t + " needs " + std::to_string(spec->min) + " to "
                        + std::to_string(spec->max) + " numbers";
                return std::nullopt;
            }
        }
        args.options.emplace(t, std::move(values));
    }
    return args;
}

std::vector<std::string> splitSearchPath(const std::string &path)
{
    std::vector<std::string> out;
    std::size_t from = 0;
    while (from <= path.size()) {
        const std::size_t colon = std::min(path.find(':', from), path.size());
        if (colon > from)
            out.push_back(path.substr(from, colon - from));
        from = colon + 1;
    }
    return out;
}

} // namespace hexamill::cli
