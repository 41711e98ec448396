// Typed, located reading of YAML: see yaml_field.hpp.
#include "host/scenario/yaml_field.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace tauq::scenario {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string join(const std::set<std::string>& keys) {
    std::string out;
    for (const std::string& k : keys) out += (out.empty() ? "" : ", ") + k;
    return out;
}

// One factor: a decimal number or "pi".
std::optional<double> factor(const std::string& t) {
    if (t == "pi") return kPi;
    if (t.empty()) return std::nullopt;
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (end == t.c_str() || *end != '\0') return std::nullopt;
    // strtod takes "inf", "nan" and hex: numbers here are plain decimals.
    if (t.find_first_of("xXnN") != std::string::npos) return std::nullopt;
    return v;
}

}  // namespace

std::string location(const std::string& file, const YAML::Mark& mark) {
    if (mark.is_null()) return file + ": ";
    return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1) + ": ";
}

std::string format_number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

std::optional<double> parse_number(const std::string& text) {
    // Blanks may surround '*' and '/', never split a factor ("1 2" is no number).
    const auto trim = [](const std::string& t) {
        const size_t b = t.find_first_not_of(" \t");
        return b == std::string::npos ? std::string() : t.substr(b, t.find_last_not_of(" \t") - b + 1);
    };
    std::string s = trim(text);
    double sign = 1;
    // "-pi/2" is -(pi/2); "-2" stays a number for strtod.
    if (s.size() > 1 && (s[0] == '-' || s[0] == '+') && !(s[1] >= '0' && s[1] <= '9') && s[1] != '.') {
        sign = s[0] == '-' ? -1 : 1;
        s.erase(0, 1);
    }
    double value = 1;
    char op = '*';
    size_t start = 0;
    for (size_t i = 0; i <= s.size(); ++i) {
        if (i < s.size() && s[i] != '*' && s[i] != '/') continue;
        const std::optional<double> f = factor(trim(s.substr(start, i - start)));
        if (!f) return std::nullopt;
        if (op == '/') {
            if (*f == 0) return std::nullopt;
            value /= *f;
        } else {
            value *= *f;
        }
        if (i < s.size()) op = s[i];
        start = i + 1;
    }
    if (!std::isfinite(value)) return std::nullopt;
    return sign * value;
}

// ---------------------------------------------------------------------------

void Field::fail(const std::string& what) const {
    throw ScenarioError(location(*file_, node_.Mark()) + "field '" + path_ + "': " + what);
}

std::string Field::describe() const {
    if (!node_.IsDefined() || node_.IsNull()) return "nothing";
    if (node_.IsMap()) return "a map";
    if (node_.IsSequence()) return "a list of " + std::to_string(node_.size());
    return "'" + node_.Scalar() + "'";
}

double Field::number() const {
    if (!node_.IsScalar()) fail("expected a number, got " + describe());
    const std::optional<double> v = parse_number(node_.Scalar());
    if (!v) fail("expected a number (decimal, or a product/quotient with pi such as -pi/2), got " + describe());
    return *v;
}

double Field::number_at_least(double lo) const {
    const double v = number();
    if (v < lo) fail("must be at least " + format_number(lo) + ", got " + format_number(v));
    return v;
}

double Field::positive() const {
    const double v = number();
    if (!(v > 0)) fail("must be positive, got " + format_number(v));
    return v;
}

int64_t Field::integer(int64_t lo, int64_t hi) const {
    const double v = number();
    if (v != std::floor(v)) fail("expected a whole number, got " + describe());
    if (v < static_cast<double>(lo) || v > static_cast<double>(hi)) {
        fail("must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + describe());
    }
    return static_cast<int64_t>(v);
}

bool Field::boolean() const {
    bool b = false;
    if (!node_.IsScalar() || !YAML::convert<bool>::decode(node_, b)) fail("expected true or false, got " + describe());
    return b;
}

std::string Field::string() const {
    if (!node_.IsScalar() || node_.Scalar().empty()) fail("expected a string, got " + describe());
    return node_.Scalar();
}

std::string Field::one_of(const std::vector<std::string>& choices) const {
    const std::string s = string();
    std::string list;
    for (const std::string& c : choices) {
        if (c == s) return s;
        list += (list.empty() ? "" : ", ") + c;
    }
    fail("unknown value '" + s + "' (one of: " + list + ")");
}

std::vector<Field> Field::items() const {
    if (!node_.IsSequence()) fail("expected a list, got " + describe());
    std::vector<Field> out;
    for (size_t i = 0; i < node_.size(); ++i) out.emplace_back(node_[i], path_ + "[" + std::to_string(i) + "]", file_);
    return out;
}

std::vector<double> Field::numbers(size_t n) const {
    if (!node_.IsSequence()) {
        fail(n ? "expected a list of " + std::to_string(n) + " numbers, got " + describe()
               : "expected a list of numbers, got " + describe());
    }
    if (n != 0 && node_.size() != n) {
        fail("expected " + std::to_string(n) + " values, got " + std::to_string(node_.size()));
    }
    if (node_.size() == 0) fail("expected a list of numbers, got an empty list");
    std::vector<double> out;
    for (const Field& item : items()) out.push_back(item.number());
    return out;
}

// ---------------------------------------------------------------------------

MapReader::MapReader(const Field& map) : map_(map) {
    if (!map.is_map()) map.fail("expected a map, got " + map.describe());
    std::set<std::string> seen;
    for (auto it = map.node().begin(); it != map.node().end(); ++it) {
        const Field key(it->first, map.path(), &map.file());
        if (!it->first.IsScalar()) key.fail("a key must be a plain name, got " + key.describe());
        const std::string k = it->first.Scalar();
        if (!seen.insert(k).second) {
            Field(it->first, map.path().empty() ? k : map.path() + "." + k, &map.file()).fail("duplicate key");
        }
    }
}

bool MapReader::has(const std::string& key) const {
    for (auto it = map_.node().begin(); it != map_.node().end(); ++it) {
        if (it->first.Scalar() == key) return true;
    }
    return false;
}

std::optional<Field> MapReader::get(const std::string& key) {
    asked_.insert(key);
    const std::string path = map_.path().empty() ? key : map_.path() + "." + key;
    for (auto it = map_.node().begin(); it != map_.node().end(); ++it) {
        if (it->first.Scalar() != key) continue;
        const Field value(it->second, path, &map_.file());
        // "key:" with nothing after it: name the key's place, the value has none of its own.
        if (it->second.IsNull()) Field(it->first, path, &map_.file()).fail("has no value");
        return value;
    }
    return std::nullopt;
}

Field MapReader::require(const std::string& key) {
    std::optional<Field> f = get(key);
    if (!f) {
        const std::string path = map_.path().empty() ? key : map_.path() + "." + key;
        Field(map_.node(), path, &map_.file()).fail("missing required field");
    }
    return *f;
}

void MapReader::finish(const std::string& context) {
    for (auto it = map_.node().begin(); it != map_.node().end(); ++it) {
        const std::string k = it->first.Scalar();
        if (asked_.count(k)) continue;
        const std::string path = map_.path().empty() ? k : map_.path() + "." + k;
        Field(it->first, path, &map_.file())
            .fail("unknown field" + (context.empty() ? std::string() : " for " + context) +
                  " (fields: " + join(asked_) + ")");
    }
}

}  // namespace tauq::scenario
