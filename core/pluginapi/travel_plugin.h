#pragma once

#include "planning/travel_path.h"
#include "pluginapi/parameter_schema.h"

#include <QObject>
#include <functional>
#include <vector>

/// The interface id of TravelPlugin; bump the suffix on any incompatible change.
#define GEOCOVER_TRAVEL_IID "org.geocover.TravelPlanner/1"

namespace geocover::pluginapi {

/// What a planner is given: every viewpoint of the plan (TravelStop::set indexes the plan's
/// sets), a check of straight moves against the panel when the panel is at hand, and a cancel
/// flag polled during long work (the planner then throws planning::Cancelled).
struct TravelRequest {
    std::vector<planning::TravelStop> stops;
    planning::SegmentCheck collision;
    std::function<bool()> cancelled;
};

/// A travel planner (kind "travel", docs/plugins.md): orders the viewpoints and builds the moves
/// that visit them. Declares its parameters as data; the host validates the values against
/// parameters() before plan(). Throws InputError for values it cannot use together.
class TravelPlugin {
public:
    virtual ~TravelPlugin() = default;
    virtual ParameterSchema parameters() const = 0;
    virtual planning::TravelPath plan(const TravelRequest& request,
                                      const ParameterValues& values) const = 0;
};

} // namespace geocover::pluginapi

Q_DECLARE_INTERFACE(geocover::pluginapi::TravelPlugin, GEOCOVER_TRAVEL_IID)
