// Just enough JSON for metrics.json and summary.json (no JSON library is
// among the project's packages): a value tree, a strict parser (\uXXXX
// outside the BMP is not decoded) and writer helpers. Numbers are doubles;
// in our files null stands for NaN.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace tauq::sil {

struct JsonValue {
    enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject };
    Kind kind = Kind::kNull;
    bool boolean = false;
    double number = 0;
    std::string string;
    std::vector<JsonValue> items;                              // kArray
    std::vector<std::pair<std::string, JsonValue>> members;  // kObject, in file order

    // The member `key` of an object, nullptr if absent (or not an object).
    const JsonValue* find(const std::string& key) const;
};

// Throws std::runtime_error "SOURCE: JSON error at byte N: WHAT".
JsonValue parse_json(const std::string& text, const std::string& source);

// "1.2345678901234567" (%.17g, round-trips); NaN and infinities -> "null".
std::string json_number(double v);
// "[a, b, ...]" of json_number; an empty vector (not measured) -> "null".
std::string json_numbers(const std::vector<double>& v);
// A quoted, escaped JSON string.
std::string json_quote(const std::string& s);

}  // namespace tauq::sil
