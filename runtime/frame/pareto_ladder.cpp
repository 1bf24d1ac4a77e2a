#include "runtime/frame/pareto_ladder.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace parallax {

void check_curves(const std::vector<KnobCurve>& knobs) {
    for (const KnobCurve& k : knobs) {
        if (k.cost.empty() || k.cost.size() != k.error.size())
            throw std::invalid_argument("knob curve '" + k.name + "': cost and error need one value per level");
        for (size_t l = 0; l < k.cost.size(); ++l) {
            if (!(k.cost[l] > 0.0) || !std::isfinite(k.cost[l]))
                throw std::invalid_argument("knob curve '" + k.name + "': cost must be positive and finite");
            if (!(k.error[l] >= 0.0) || !std::isfinite(k.error[l]))
                throw std::invalid_argument("knob curve '" + k.name + "': error must be finite and >= 0");
        }
    }
}

double joint_cost(const std::vector<KnobCurve>& knobs, const JointLevels& levels) {
    double cost = 1.0;
    for (size_t k = 0; k < knobs.size(); ++k) cost *= knobs[k].cost[size_t(levels[k])] / knobs[k].cost[0];
    return cost;
}

double joint_error(const std::vector<KnobCurve>& knobs, const JointLevels& levels) {
    double squared = 0.0;
    for (size_t k = 0; k < knobs.size(); ++k) squared += knobs[k].error[size_t(levels[k])] * knobs[k].error[size_t(levels[k])];
    return std::sqrt(squared);
}

std::vector<JointLevels> plan_pareto_ladder(const std::vector<KnobCurve>& knobs) {
    check_curves(knobs);
    JointLevels levels(knobs.size(), 0);
    std::vector<JointLevels> ladder{levels};
    for (;;) {
        const double cost = joint_cost(knobs, levels);
        const double error_sq = std::pow(joint_error(knobs, levels), 2.0);
        double best_price = std::numeric_limits<double>::infinity(), best_saving = 0.0;
        size_t best_knob = 0;
        int best_level = -1;
        for (size_t k = 0; k < knobs.size(); ++k) {
            for (int to = levels[k] + 1; to < int(knobs[k].cost.size()); ++to) {
                JointLevels next = levels;
                next[k] = to;
                // In log cost: costs multiply, so log costs add like the squared errors,
                // and the greedy path is the Lagrangian one, min Σe² + λ·Σ log c, as λ grows.
                const double saving = std::log(cost) - std::log(joint_cost(knobs, next));
                if (!(saving > 0.0)) continue;
                const double price = (std::pow(joint_error(knobs, next), 2.0) - error_sq) / saving;
                if (price < best_price || (price == best_price && saving > best_saving)) {
                    best_price = price;
                    best_saving = saving;
                    best_knob = k;
                    best_level = to;
                }
            }
        }
        if (best_level < 0) break;
        levels[best_knob] = best_level;
        ladder.push_back(levels);
    }
    return ladder;
}

std::vector<JointLevels> fixed_order_ladder(const std::vector<KnobCurve>& knobs) {
    check_curves(knobs);
    JointLevels levels(knobs.size(), 0);
    std::vector<JointLevels> ladder{levels};
    for (size_t k = 0; k < knobs.size(); ++k)
        for (int l = 1; l < int(knobs[k].cost.size()); ++l) {
            levels[k] = l;
            ladder.push_back(levels);
        }
    return ladder;
}

}  // namespace parallax
