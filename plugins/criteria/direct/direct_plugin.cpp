#include "direct_plugin.h"

#include "geometry/error.h"

namespace geocover::plugins {
namespace {

class NeighbourSpacingCriterion final : public planning::StoppageCriterion {
public:
    NeighbourSpacingCriterion(double rmin, double rmax)
        : m_rmin(rmin)
        , m_rmax(rmax) {}

    planning::Verdict evaluate(const planning::Node& candidate,
                               const planning::CriterionContext& context) const override {
        const double ph = context.camera().stepHorizontalMm();
        const double pv = context.camera().stepVerticalMm();
        const planning::GridIndex g = candidate.index;
        const struct {
            planning::GridIndex at;
            double step;
        } neighbours[4] = {
            {{g.i + 1, g.j}, ph}, {{g.i - 1, g.j}, ph}, {{g.i, g.j + 1}, pv}, {{g.i, g.j - 1}, pv}};
        for (const auto& n : neighbours) {
            const planning::Node* other = context.nodeAt(n.at);
            if (!other)
                continue;
            const double d = (other->position - candidate.position).norm();
            if (d < m_rmin * n.step || d > m_rmax * n.step)
                return planning::Verdict::Leaf;
        }
        return planning::Verdict::Continue;
    }

private:
    double m_rmin;
    double m_rmax;
};

} // namespace

pluginapi::ParameterSchema DirectCriterionPlugin::parameters() const {
    using pluginapi::param::number;
    return {number("rmin", 0.8, 0.0, 10.0, "",
                   tr("Smallest neighbour distance, as a fraction of the step")),
            number("rmax", 1.2, 0.0, 10.0, "",
                   tr("Largest neighbour distance, as a fraction of the step"))};
}

std::unique_ptr<planning::StoppageCriterion>
DirectCriterionPlugin::create(const pluginapi::ParameterValues& values) const {
    // The schema is the one source of the defaults; given values override them.
    pluginapi::ParameterValues all = pluginapi::withDefaults(parameters());
    all.insert(values);
    const double rmin = all.value("rmin").toDouble();
    const double rmax = all.value("rmax").toDouble();
    if (rmin > rmax)
        throw InputError("parameter 'rmin' = " + std::to_string(rmin) +
                         " must not exceed 'rmax' = " + std::to_string(rmax) + " for direct");
    return std::make_unique<NeighbourSpacingCriterion>(rmin, rmax);
}

} // namespace geocover::plugins
