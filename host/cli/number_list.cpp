#include "host/cli/number_list.hpp"

#include <cmath>
#include <cstdlib>

#include "host/cli/input_error.hpp"

namespace tauq::cli {

std::vector<std::string> split_list(const std::string& text) {
    std::vector<std::string> items;
    if (text.find_first_not_of(" \t") == std::string::npos) return items;
    size_t start = 0;
    while (true) {
        const size_t comma = text.find(',', start);
        items.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return items;
}

double parse_number(const std::string& label, const std::string& raw) {
    const size_t b = raw.find_first_not_of(" \t");
    if (b == std::string::npos) throw InputError(label + " is empty");
    const std::string item = raw.substr(b, raw.find_last_not_of(" \t") - b + 1);
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (end == item.c_str() || *end != '\0') throw InputError(label + ": '" + item + "' is not a number");
    if (!std::isfinite(v)) throw InputError(label + ": '" + item + "' is not a finite number");
    return v;
}

std::vector<double> parse_number_list(const std::string& option, const std::string& text) {
    std::vector<double> values;
    const std::vector<std::string> items = split_list(text);
    for (size_t i = 0; i < items.size(); ++i)
        values.push_back(parse_number(option + ": value " + std::to_string(i + 1), items[i]));
    return values;
}

}  // namespace tauq::cli
