#include "indirect_plugin.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace geocover::plugins {
namespace {

class NormalConeCriterion final : public planning::StoppageCriterion {
public:
    explicit NormalConeCriterion(double limitDeg)
        : m_cosLimit(std::cos(limitDeg * std::numbers::pi / 180.0)) {}

    planning::Verdict evaluate(const planning::Node& candidate,
                               const planning::CriterionContext& context) const override {
        const double c = candidate.normal.dot(context.startNode().normal);
        return c < m_cosLimit ? planning::Verdict::Leaf : planning::Verdict::Continue;
    }

private:
    double m_cosLimit;
};

} // namespace

pluginapi::ParameterSchema IndirectCriterionPlugin::parameters() const {
    return {pluginapi::param::number(
        "theta_n", 60.0, 0.0, 180.0, "deg",
        tr("Largest angle between a node's normal and the start node's normal"))};
}

std::unique_ptr<planning::StoppageCriterion>
IndirectCriterionPlugin::create(const pluginapi::ParameterValues& values) const {
    // The schema is the one source of the default; a given value overrides it.
    pluginapi::ParameterValues all = pluginapi::withDefaults(parameters());
    all.insert(values);
    return std::make_unique<NormalConeCriterion>(all.value("theta_n").toDouble());
}

} // namespace geocover::plugins
