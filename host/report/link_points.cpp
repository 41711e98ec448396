// Forward kinematics of every link for the plots and the replay: see link_points.hpp.
#include "host/report/link_points.hpp"
#include "host/dof_dispatch.hpp"

// Before any Eigen header: the firmware's Eigen configuration.
#include "fx/eigen.hpp"
#include "model/chain_params.hpp"
#include "model/kinematics.hpp"

#include <stdexcept>
#include <string>

namespace tauq::report {
namespace {

template <int N>
std::vector<std::vector<Point>> points_n(const plant::Chain& chain, const std::vector<std::vector<double>>& qs) {
    const model::ChainParams<double, N> p = plant::to_params<N>(chain);  // converted once for all samples
    std::vector<std::vector<Point>> out;
    out.reserve(qs.size());
    for (const std::vector<double>& q : qs) {
        if (q.size() != static_cast<size_t>(N))
            throw std::invalid_argument("link_points: a joint vector of " + std::to_string(q.size()) + " values for " +
                                        std::to_string(N) + " joints");
        model::VecN<double, N> qv;
        for (int i = 0; i < N; ++i) qv(i) = q[static_cast<size_t>(i)];
        const model::ChainPoses<double, N> poses = model::forward_kinematics(p, qv);
        std::vector<Point> pts;
        pts.reserve(N + 2);
        pts.push_back({0, 0, 0});
        for (int i = 0; i < N; ++i) pts.push_back({poses.link_pos[i](0), poses.link_pos[i](1), poses.link_pos[i](2)});
        pts.push_back({poses.ee_pos(0), poses.ee_pos(1), poses.ee_pos(2)});
        out.push_back(std::move(pts));
    }
    return out;
}

}  // namespace

std::vector<std::vector<Point>> link_points(const plant::Chain& chain, const std::vector<std::vector<double>>& qs) {
    std::vector<std::vector<Point>> points;
    if (!with_dof(AnyDof{}, chain.dof(), [&](auto dof) { points = points_n<decltype(dof)::value>(chain, qs); }))
        throw plant::ModelError("robot '" + chain.name + "' has " + std::to_string(chain.dof()) +
                                " movable joints; the model supports " + dof_list(AnyDof{}));
    return points;
}

}  // namespace tauq::report
