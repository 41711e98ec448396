// Comma-separated numbers on the command line ("0.1,-2,3e-3").
#pragma once

#include <string>
#include <vector>

namespace tauq::cli {

// "a,b,,c" -> {"a", "b", "", "c"}; blank text -> {}.
std::vector<std::string> split_list(const std::string& text);

// One finite number (surrounding blanks allowed); throws InputError
// "<label> is empty", "<label>: 'x' is not a number" or "... not a finite number".
double parse_number(const std::string& label, const std::string& item);

// The whole list; `option` labels the messages ("--vmax: value 2 ...").
std::vector<double> parse_number_list(const std::string& option, const std::string& text);

}  // namespace tauq::cli
