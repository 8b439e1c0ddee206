#pragma once

// Internal to the machine-file reader (machine_json_read.cpp): not part of the API.

#include "hexamill/common/diagnostic.h"

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace hexamill::machine_json {

using nlohmann::json;

/// Walks a JSON object tree, remembering the path of the field being read, and records every
/// problem as a diagnostic naming that field. Reading never throws.
class FieldReader
{
public:
    FieldReader(std::string fileName, std::vector<Diagnostic> &out)
        : m_fileName(std::move(fileName))
        , m_out(out)
    {}

    // Keys and strings come from the file: printableText keeps a message valid UTF-8 without
    // control characters (and of bounded length) whatever they hold.
    void error(const std::string &path, const std::string &why)
    {
        m_out.push_back({m_fileName, 0, 0, Severity::Error, "machine.field",
                         printableText(path + ": " + why, 1000)});
    }
    void warning(const std::string &path, const std::string &why)
    {
        m_out.push_back({m_fileName, 0, 0, Severity::Warning, "machine.field",
                         printableText(path + ": " + why, 1000)});
    }

    static std::string join(const std::string &parent, const std::string &key)
    {
        return parent.empty() ? key : parent + "." + key;
    }

    static std::string typeName(const json &value)
    {
        if (value.is_number())
            return "a number";
        if (value.is_string())
            return "a string";
        if (value.is_boolean())
            return "a boolean";
        if (value.is_array())
            return "an array";
        if (value.is_object())
            return "an object";
        return "null";
    }

    /// The member `key` of `object`, or nullptr (with an error when required).
    const json *member(const json &object, const std::string &parent, const std::string &key,
                       bool required)
    {
        auto it = object.find(key);
        if (it == object.end()) {
            if (required)
                error(join(parent, key), "missing");
            return nullptr;
        }
        return &*it;
    }

    /// Warns about keys that are not in `known` (usually a typo that silently keeps a default).
    void checkKeys(const json &object, const std::string &parent,
                   std::initializer_list<const char *> known)
    {
        for (auto it = object.begin(); it != object.end(); ++it) {
            bool found = false;
            for (const char *k : known)
                found = found || it.key() == k;
            if (!found)
                warning(join(parent, it.key()), "unknown key (ignored)");
        }
    }

    bool object(const json &value, const std::string &path)
    {
        if (!value.is_object()) {
            error(path, "expected an object, got " + typeName(value));
            return false;
        }
        return true;
    }

    /// Reads a number into `target` if present; checks it is finite and within [lo, hi]
    /// (open at the ends marked exclusive). Keeps `target` when absent and optional.
    void number(const json &object, const std::string &parent, const std::string &key,
                double &target, bool required, double lo, double hi, bool loExclusive = false,
                bool hiExclusive = false)
    {
        const json *v = member(object, parent, key, required);
        if (!v)
            return;
        readNumber(*v, join(parent, key), target, lo, hi, loExclusive, hiExclusive);
    }

    bool readNumber(const json &v, const std::string &path, double &target, double lo, double hi,
                    bool loExclusive = false, bool hiExclusive = false)
    {
        if (!v.is_number()) {
            error(path, "expected a number, got " + typeName(v));
            return false;
        }
        const double x = v.get<double>();
        if (!std::isfinite(x)) {
            error(path, "not a finite number");
            return false;
        }
        const bool belowLo = loExclusive ? x <= lo : x < lo;
        const bool aboveHi = hiExclusive ? x >= hi : x > hi;
        if (belowLo || aboveHi) {
            std::ostringstream why;
            why << "out of range: " << x << " is not in " << (loExclusive ? "(" : "[") << lo << ", "
                << hi << (hiExclusive ? ")" : "]");
            error(path, why.str());
            return false;
        }
        target = x;
        return true;
    }

    void integer(const json &object, const std::string &parent, const std::string &key, int &target,
                 bool required, int lo, int hi)
    {
        const json *v = member(object, parent, key, required);
        if (!v)
            return;
        const std::string path = join(parent, key);
        if (!v->is_number_integer()) {
            error(path, "expected an integer, got " + typeName(*v));
            return;
        }
        const auto x = v->get<long long>();
        if (x < lo || x > hi) {
            error(path, "out of range: " + std::to_string(x) + " is not in [" + std::to_string(lo)
                            + ", " + std::to_string(hi) + "]");
            return;
        }
        target = static_cast<int>(x);
    }

    void unsignedInteger(const json &object, const std::string &parent, const std::string &key,
                         std::uint64_t &target)
    {
        const json *v = member(object, parent, key, false);
        if (!v)
            return;
        if (!v->is_number_unsigned()) {
            error(join(parent, key), "expected a non-negative integer, got " + typeName(*v));
            return;
        }
        target = v->get<std::uint64_t>();
    }

    void boolean(const json &object, const std::string &parent, const std::string &key,
                 bool &target)
    {
        const json *v = member(object, parent, key, false);
        if (!v)
            return;
        if (!v->is_boolean()) {
            error(join(parent, key), "expected true or false, got " + typeName(*v));
            return;
        }
        target = v->get<bool>();
    }

    void string(const json &object, const std::string &parent, const std::string &key,
                std::string &target, bool required)
    {
        const json *v = member(object, parent, key, required);
        if (!v)
            return;
        if (!v->is_string()) {
            error(join(parent, key), "expected a string, got " + typeName(*v));
            return;
        }
        target = v->get<std::string>();
    }

    /// An array of exactly N numbers, each within [lo, hi].
    template<std::size_t N>
    bool numbers(const json &v, const std::string &path, std::array<double, N> &target, double lo,
                 double hi)
    {
        if (!v.is_array() || v.size() != N) {
            error(path,
                  "expected an array of " + std::to_string(N) + " numbers, got "
                      + (v.is_array() ? "an array of " + std::to_string(v.size()) : typeName(v)));
            return false;
        }
        std::array<double, N> tmp{};
        bool ok = true;
        for (std::size_t i = 0; i < N; ++i)
            ok = readNumber(v[i], path + "[" + std::to_string(i) + "]", tmp[i], lo, hi) && ok;
        if (ok)
            target = tmp;
        return ok;
    }

    void vector3(const json &object, const std::string &parent, const std::string &key,
                 Eigen::Vector3d &target, bool required, double limit)
    {
        const json *v = member(object, parent, key, required);
        if (!v)
            return;
        std::array<double, 3> tmp{};
        if (numbers(*v, join(parent, key), tmp, -limit, limit))
            target = {tmp[0], tmp[1], tmp[2]};
    }

private:
    std::string m_fileName;
    std::vector<Diagnostic> &m_out;
};

} // namespace hexamill::machine_json
