#pragma once

#include "document/path_json.h"

#include <QString>

/// Whether a project's stored travel path still fits the project (issue 16, docs/motion.md
/// "A stale travel path"). The path holds world poses: it goes stale when the panel placement
/// changes after it was planned, or when the saved viewpoints it visits change in another way
/// (a set shown or hidden, viewpoints moved). The robot base and the camera mount do not make
/// it stale: the path is the camera's, in the world, and every simulation solves it anew for
/// the cell it runs with.
namespace geocover::document {

class Document;

enum class TravelStaleness {
    Current,           ///< it visits the saved viewpoints as they are (or there is no path)
    PlacementChanged,  ///< the panel placement differs from the one it was planned under
    ViewpointsChanged, ///< it does not visit the visible saved viewpoints as they are now
};

/// True when `travel` visits exactly the document's visible saved viewpoints (world frame),
/// each once, in any order.
bool travelVisitsViewpoints(const Document& document, const TravelResult& travel);

/// Whether `travel` still fits `document`: the placement recorded with it (TravelResult::
/// placement) names the cause; a path without one is judged by its poses alone.
TravelStaleness travelStaleness(const Document& document, const TravelResult& travel);

/// The same for the document's own stored travel path (Current when there is none). Throws
/// InputError when the stored path cannot be read.
TravelStaleness travelStaleness(const Document& document);

/// What changed, in English, as the end of a sentence ("the panel placement changed since it
/// was planned"); empty for Current. The workstation translates its own.
QString stalenessText(TravelStaleness staleness);

} // namespace geocover::document
