#pragma once

#include "document/path_json.h"

#include <QCommandLineOption>
#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <optional>

namespace geocover::document {
class Document;
}

namespace geocover::cli {

class CliContext;

/// Runs the travel planner `plannerId` with "key=value" parameters over every viewpoint of the
/// plan. When the planner checks links against the panel (link=checked) the panel is loaded
/// from meshPath, or else from the plan's mesh file beside the plan. Throws InputError naming
/// the planner, parameter or file at fault.
document::TravelResult planTravel(CliContext& context, const document::Plan& plan,
                                  const QString& planPath, const QString& plannerId,
                                  const QStringList& parameters, const QString& meshPath,
                                  const QString& units);

/// The saved values `saved` as "key=value" assignments, then `given` (which thus win).
QStringList parameterAssignments(const QJsonObject& saved, const QStringList& given);

/// --replan of `simulate` and `export`: a project's travel path planned afresh for the run.
QCommandLineOption replanOption();

/// The travel path of the project `input` (loaded as `project`) that `simulate` and `export`
/// run: its stored path, or with `replan` one planned afresh over its visible saved sets (the
/// workstation's Plan Path: `plannerId`, empty for the project's, with the project's planner
/// values followed by `parameters`), not saved; nullopt when it has none and `replan` is false.
/// A stored path that no longer fits the project (document::travelStaleness: the panel moved
/// since it was planned, ...) is refused in one InputError naming what changed and what to do.
std::optional<document::TravelResult>
projectTravel(CliContext& context, const document::Document& project, const QString& input,
              bool replan, const QString& plannerId, const QStringList& parameters,
              const QString& meshPath, const QString& units);

} // namespace geocover::cli
