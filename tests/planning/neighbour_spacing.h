#pragma once

// The direct criterion's rule (plugins/criteria/direct, its defaults) for tests and benchmarks
// that plan without the plugins: a node whose distance to a grid neighbour leaves [0.8, 1.2]
// steps is a leaf. `geocover-cli results` plans with the plugin itself.

#include "planning/node.h"
#include "planning/stoppage_criterion.h"

namespace geocover::planning {

class NeighbourSpacing final : public StoppageCriterion {
public:
    Verdict evaluate(const Node& candidate, const CriterionContext& context) const override {
        const double ph = context.camera().stepHorizontalMm();
        const double pv = context.camera().stepVerticalMm();
        const GridIndex g = candidate.index;
        const struct {
            GridIndex at;
            double step;
        } neighbours[4] = {
            {{g.i + 1, g.j}, ph}, {{g.i - 1, g.j}, ph}, {{g.i, g.j + 1}, pv}, {{g.i, g.j - 1}, pv}};
        for (const auto& n : neighbours)
            if (const Node* other = context.nodeAt(n.at)) {
                const double d = (other->position - candidate.position).norm();
                if (d < 0.8 * n.step || d > 1.2 * n.step)
                    return Verdict::Leaf;
            }
        return Verdict::Continue;
    }
};

} // namespace geocover::planning
