// The one switch from a run-time joint count to the compile-time N of the
// firmware's and the model's templates, and the sets of counts they are
// built for: the model code for every chain the HAL serves (1..kMaxJoints);
// the SIL firmware (the whole application, in three scalars: the heavy
// instantiation) for the built-in robots' counts.
#pragma once

#include <cstddef>
#include <string>
#include <type_traits>

namespace tauq {

template <int... Ns>
struct DofSet {};
using AnyDof = DofSet<1, 2, 3, 4, 5, 6, 7>;  // hal::kMaxJoints = 7
using RobotDofs = DofSet<2, 3, 4, 7>;        // planar2; rrr3, omni3; rprp4; iiwa14 (plant/robots/)

// Calls f(std::integral_constant<int, N>{}) for N == dof; false (f not
// called) when the set has no such count.
template <int... Ns, class F>
bool with_dof(DofSet<Ns...>, int dof, F&& f) {
    return ((dof == Ns ? (f(std::integral_constant<int, Ns>{}), true) : false) || ...);
}

// "2, 3, 4 or 7": the set in words, for an error message.
template <int... Ns>
std::string dof_list(DofSet<Ns...>) {
    const int v[] = {Ns...};
    std::string s;
    for (std::size_t i = 0; i < sizeof...(Ns); ++i)
        s += (i == 0 ? "" : i + 1 == sizeof...(Ns) ? " or " : ", ") + std::to_string(v[i]);
    return s;
}

}  // namespace tauq
