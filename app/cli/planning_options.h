#pragma once

#include "planning/camera_model.h"
#include "planning/stoppage_criterion.h"
#include "pluginapi/parameter_schema.h"

#include <QCommandLineOption>
#include <QCommandLineParser>

#include <memory>

namespace geocover::pluginapi {
class CriterionPlugin;
}

namespace geocover::cli {

class CliContext;

/// The camera and criterion options shared by `plan` and `auto`.
class PlanningOptions {
public:
    PlanningOptions();
    void addTo(QCommandLineParser& parser) const;

    /// The camera from --pf, --d0, --vfov, --width, --height (validated).
    planning::CameraModel camera(const QCommandLineParser& parser) const;
    QString criterionId(const QCommandLineParser& parser) const;
    /// The criterion plugin's values from --param KEY=VALUE (validated against its schema).
    pluginapi::ParameterValues criterionParameters(CliContext& context,
                                                   const QCommandLineParser& parser) const;
    std::unique_ptr<planning::StoppageCriterion> criterion(CliContext& context,
                                                           const QCommandLineParser& parser) const;
    double searchAngleDeg(const QCommandLineParser& parser) const;
    bool flipSide(const QCommandLineParser& parser) const { return parser.isSet(m_flipSide); }
    QString units(const QCommandLineParser& parser) const { return parser.value(m_units); }

private:
    QCommandLineOption m_criterion, m_param, m_pf, m_d0, m_vfov, m_width, m_height,
        m_searchAngle, m_flipSide, m_units;
};

} // namespace geocover::cli
