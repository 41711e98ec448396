// Bad command-line input: every subcommand throws it, the CLI prints the
// message and exits with status 2.
#pragma once

#include <stdexcept>

namespace tauq::cli {

class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace tauq::cli
