#pragma once

#include "pluginapi/parameter_schema.h"
#include "planning/stoppage_criterion.h"

#include <QObject>

#include <memory>

/// The interface id of CriterionPlugin; bump the suffix on any incompatible change.
#define GEOCOVER_CRITERION_IID "org.geocover.StoppageCriterion/1"

namespace geocover::pluginapi {

/// A node-propagation stoppage criterion (kind "criterion", docs/plugins.md): declares its
/// parameters as data and makes the Qt-free planning::StoppageCriterion that node insertion calls.
/// The host validates the values against parameters() before create().
class CriterionPlugin {
public:
    virtual ~CriterionPlugin() = default;
    virtual ParameterSchema parameters() const = 0;
    virtual std::unique_ptr<planning::StoppageCriterion> create(const ParameterValues& values) const = 0;
};

} // namespace geocover::pluginapi

Q_DECLARE_INTERFACE(geocover::pluginapi::CriterionPlugin, GEOCOVER_CRITERION_IID)
