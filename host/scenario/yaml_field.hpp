// Typed, located reading of a YAML document: every value is read through a
// Field that knows its dotted path ("reference.points[2].q") and its place
// in the file, so every complaint becomes
//   FILE:LINE:COL: field 'PATH': WHAT
// (lines and columns 1-based). A MapReader remembers which keys were asked
// for; finish() rejects the rest as unknown fields, and duplicate keys are
// rejected up front (yaml-cpp keeps the last one silently).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace tauq::scenario {

// Every problem with a scenario file; what() is the full located message.
class ScenarioError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// "FILE:LINE:COL: " for a yaml-cpp mark (0-based inside yaml-cpp).
std::string location(const std::string& file, const YAML::Mark& mark);

// A number as messages and reports show it (%g: six significant digits).
std::string format_number(double v);

// A number in a scenario: a YAML number, or a product / quotient of numbers
// and `pi` ("-pi/2", "3*pi/4", "0.5*pi"). Returns nothing if `text` is not one.
std::optional<double> parse_number(const std::string& text);

class Field {
public:
    Field(YAML::Node node, std::string path, const std::string* file)
        : node_(node), path_(std::move(path)), file_(file) {}

    const YAML::Node& node() const { return node_; }
    const std::string& path() const { return path_; }
    const std::string& file() const { return *file_; }
    YAML::Mark mark() const { return node_.Mark(); }

    [[noreturn]] void fail(const std::string& what) const;

    bool is_map() const { return node_.IsMap(); }
    bool is_sequence() const { return node_.IsSequence(); }
    bool is_scalar() const { return node_.IsScalar(); }

    // Typed values; each fails with "expected ..., got ..." otherwise.
    double number() const;                          // finite
    double number_at_least(double lo) const;        // >= lo
    double positive() const;                        // > 0
    int64_t integer(int64_t lo, int64_t hi) const;  // whole number in [lo, hi]
    bool boolean() const;
    std::string string() const;
    std::string one_of(const std::vector<std::string>& choices) const;  // a string among choices
    std::vector<double> numbers(size_t n) const;  // a list of exactly n numbers (n == 0: any length >= 1)
    std::vector<Field> items() const;             // the elements of a list

    // "what is in the node", for messages: "a map", "a list", "'abc'", "nothing".
    std::string describe() const;

private:
    YAML::Node node_;
    std::string path_;
    const std::string* file_;
};

// The keys of a map field, read at most once each.
class MapReader {
public:
    explicit MapReader(const Field& map);  // fails unless the field is a map; rejects duplicate keys

    const Field& self() const { return map_; }
    bool has(const std::string& key) const;
    std::optional<Field> get(const std::string& key);
    Field require(const std::string& key);  // "missing required field"
    // Rejects the first key never asked for, naming the allowed ones.
    // `context` (e.g. "reference kind 'step'") says whose fields they are.
    void finish(const std::string& context = "");

private:
    Field map_;
    std::set<std::string> asked_;
};

}  // namespace tauq::scenario
