#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace hexamill::cli {

/// How many values an option takes: exactly `min` when min == max, otherwise a range (the
/// values are the following tokens that parse as numbers, up to `max`).
struct OptionSpec
{
    std::string name; ///< with the leading "--"
    int min = 0;
    int max = 0;
};

/// Parsed command line of one subcommand: positional tokens and options with their values.
struct Args
{
    std::vector<std::string> positional;
    std::map<std::string, std::vector<std::string>> options;

    bool has(const std::string &name) const { return options.count(name) > 0; }
    const std::vector<std::string> *values(const std::string &name) const
    {
        auto it = options.find(name);
        return it == options.end() ? nullptr : &it->second;
    }
};

/// Parses `tokens` against `specs`. A token starting with "--" must be a known option; a
/// token like "-5" is a (negative number) positional. Returns nullopt and sets `error` on a
/// usage error.
std::optional<Args> parseArgs(const std::vector<std::string> &tokens,
                              const std::vector<OptionSpec> &specs, std::string &error);

/// A search path "DIR:DIR" as its folders (empty parts dropped).
std::vector<std::string> splitSearchPath(const std::string &path);

/// Strict number: the whole token must be a finite decimal number ("1", "-2.5", ".5", "1e3").
std::optional<double> parseNumber(const std::string &token);

} // namespace hexamill::cli
