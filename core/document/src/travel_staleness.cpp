#include "document/travel_staleness.h"

#include "document/document.h"

namespace geocover::document {
namespace {

/// In mm (translation) and as a rotation matrix entry: a saved placement reads back exactly, a
/// real change is far above this.
constexpr double kPlacementTolerance = 1e-6;

} // namespace

bool travelVisitsViewpoints(const Document& document, const TravelResult& travel) {
    std::vector<planning::TravelStop> stops;
    for (const planning::ViewpointPose& pose : document.plan(PlanFrame::World, true).viewpoints())
        stops.push_back({0, {}, pose});
    stops = planning::withoutRepeatedPoses(stops);
    if (stops.empty() || stops.size() != travel.path.order.size())
        return false;
    std::vector<bool> visited(stops.size(), false);
    for (const planning::TravelStop& stop : travel.path.order) {
        std::size_t k = 0;
        while (k < stops.size() && (visited[k] || !planning::samePose(stops[k].pose, stop.pose)))
            ++k;
        if (k == stops.size())
            return false;
        visited[k] = true;
    }
    return true;
}

TravelStaleness travelStaleness(const Document& document, const TravelResult& travel) {
    if (travel.placement &&
        (*travel.placement - document.placement()).cwiseAbs().maxCoeff() > kPlacementTolerance)
        return TravelStaleness::PlacementChanged;
    if (!travelVisitsViewpoints(document, travel))
        return TravelStaleness::ViewpointsChanged;
    return TravelStaleness::Current;
}

TravelStaleness travelStaleness(const Document& document) {
    const QJsonObject& stored = document.travelSettings().result;
    if (stored.isEmpty())
        return TravelStaleness::Current;
    return travelStaleness(document, travelFromJson(stored, QStringLiteral("travel path")));
}

QString stalenessText(TravelStaleness staleness) {
    switch (staleness) {
    case TravelStaleness::Current:
        return {};
    case TravelStaleness::PlacementChanged:
        return QStringLiteral("the panel placement changed since it was planned");
    case TravelStaleness::ViewpointsChanged:
        return QStringLiteral("it does not visit the saved viewpoints as they are now (moved, "
                              "or a set shown or hidden since it was planned)");
    }
    return {};
}

} // namespace geocover::document
