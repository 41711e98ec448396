// Scenario fields by path: see yaml_path.hpp.
#include "host/sweep/yaml_path.hpp"

#include <cctype>
#include <stdexcept>

namespace tauq::sweep {
namespace {

std::string text_of(const std::vector<PathStep>& steps, size_t n) {
    std::string out;
    for (size_t i = 0; i < n && i < steps.size(); ++i) {
        const PathStep& s = steps[i];
        if (!s.key.empty()) {
            out += (out.empty() ? "" : ".") + s.key;
        } else {
            out += s.every() ? "[*]" : "[" + std::to_string(s.index) + "]";
        }
    }
    return out;
}

bool key_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }

// Walks steps[from..] below `node` (at path text `at`), appending concrete paths.
void walk(const YAML::Node& node, const std::vector<PathStep>& steps, size_t from, const std::string& at,
          std::vector<std::string>& out) {
    if (from == steps.size()) {
        out.push_back(at);
        return;
    }
    const PathStep& s = steps[from];
    const std::string here = at.empty() ? "the scenario" : "'" + at + "'";
    if (!s.key.empty()) {
        const std::string next = at.empty() ? s.key : at + "." + s.key;
        if (node.IsDefined() && !node.IsNull() && !node.IsMap())
            throw std::invalid_argument(here + " is not a map, so it has no field '" + s.key + "'");
        const YAML::Node child = node.IsMap() ? node[s.key] : YAML::Node();
        const bool present = child.IsDefined() && !child.IsNull();
        if (!present && from + 1 < steps.size()) {
            // A missing map on the way is created by set(); a missing list cannot be indexed.
            if (!steps[from + 1].key.empty()) {
                walk(YAML::Node(), steps, from + 1, next, out);
                return;
            }
            throw std::invalid_argument("'" + next + "' is not in the base scenario, so it cannot be indexed; give "
                                        "the whole list under set:");
        }
        walk(child, steps, from + 1, next, out);
        return;
    }
    if (!node.IsSequence())
        throw std::invalid_argument(here + " is " + (node.IsScalar() ? "a single value" : "not a list") +
                                    ", so it cannot be indexed; give the whole list under set:");
    const size_t n = node.size();
    if (s.every()) {
        for (size_t i = 0; i < n; ++i) walk(node[i], steps, from + 1, at + "[" + std::to_string(i) + "]", out);
        return;
    }
    if (static_cast<size_t>(s.index) >= n)
        throw std::invalid_argument(here + " has " + std::to_string(n) + " entries; index " + std::to_string(s.index) +
                                    " is out of range (indices are 0-based)");
    walk(node[static_cast<size_t>(s.index)], steps, from + 1, at + "[" + std::to_string(s.index) + "]", out);
}

}  // namespace

std::vector<PathStep> parse_path(const std::string& text) {
    std::vector<PathStep> steps;
    size_t i = 0;
    while (i < text.size()) {
        if (text[i] == '[') {
            const size_t close = text.find(']', i);
            if (close == std::string::npos) throw std::invalid_argument("'[' without ']'");
            const std::string inside = text.substr(i + 1, close - i - 1);
            PathStep s;
            if (inside == "*") {
                s.index = -2;
            } else {
                if (inside.empty() || inside.size() > 6 || inside.find_first_not_of("0123456789") != std::string::npos)
                    throw std::invalid_argument("'[" + inside + "]' is not an index (a whole number >= 0, or *)");
                s.index = std::stoi(inside);
            }
            if (steps.empty()) throw std::invalid_argument("a path starts with a field name, not an index");
            steps.push_back(s);
            i = close + 1;
            if (i < text.size() && text[i] == '.') {
                ++i;
                if (i == text.size()) throw std::invalid_argument("ends with '.'");
            } else if (i < text.size() && text[i] != '[') {
                throw std::invalid_argument(std::string("'") + text[i] + "' after ']' (expected '.', '[' or the end)");
            }
            continue;
        }
        size_t j = i;
        while (j < text.size() && key_char(text[j])) ++j;
        if (j == i) throw std::invalid_argument(std::string("unexpected '") + text[i] + "' (field names are letters, digits and '_')");
        PathStep s;
        s.key = text.substr(i, j - i);
        steps.push_back(s);
        i = j;
        if (i < text.size() && text[i] == '.') {
            ++i;
            if (i == text.size()) throw std::invalid_argument("ends with '.'");
        } else if (i < text.size() && text[i] != '[') {
            throw std::invalid_argument(std::string("unexpected '") + text[i] + "'");
        }
    }
    if (steps.empty()) throw std::invalid_argument("empty path");
    return steps;
}

std::vector<std::string> expand(const YAML::Node& root, const std::vector<PathStep>& steps) {
    std::vector<std::string> out;
    walk(root, steps, 0, "", out);
    return out;
}

void set(YAML::Node root, const std::vector<PathStep>& steps, const YAML::Node& value) {
    std::vector<std::string> check;
    walk(root, steps, 0, "", check);  // same errors as expand()
    if (check.size() != 1) throw std::invalid_argument("set(): '" + text_of(steps, steps.size()) + "' is not one field");
    YAML::Node node = root;
    for (size_t i = 0; i + 1 < steps.size(); ++i) {
        const PathStep& s = steps[i];
        if (!s.key.empty()) {
            YAML::Node child = node[s.key];
            if (!child.IsDefined() || child.IsNull()) node[s.key] = YAML::Node(YAML::NodeType::Map);
            node.reset(node[s.key]);
        } else {
            node.reset(node[static_cast<size_t>(s.index)]);
        }
    }
    const PathStep& last = steps.back();
    if (!last.key.empty()) {
        node[last.key] = YAML::Clone(value);
    } else {
        node[static_cast<size_t>(last.index)] = YAML::Clone(value);
    }
}

}  // namespace tauq::sweep
