#include "gui/parameters_dock.h"

#include "document/document.h"
#include "geometry/error.h"
#include "host/plugin_manager.h"
#include "pluginapi/criterion_plugin.h"
#include "widgets/parameter_form.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

namespace geocover::gui {
namespace {

QDoubleSpinBox* doubleBox(QWidget* parent, const char* name, double lo, double hi, double step,
                          int decimals, const QString& suffix, const QString& tip) {
    auto* box = new QDoubleSpinBox(parent);
    box->setObjectName(QString::fromLatin1(name));
    box->setRange(lo, hi);
    box->setSingleStep(step);
    box->setDecimals(decimals);
    box->setSuffix(suffix);
    box->setToolTip(tip);
    box->setKeyboardTracking(false); // one edit when the user is done typing, not per key
    return box;
}

QSpinBox* intBox(QWidget* parent, const char* name, int lo, int hi, const QString& suffix,
                 const QString& tip) {
    auto* box = new QSpinBox(parent);
    box->setObjectName(QString::fromLatin1(name));
    box->setRange(lo, hi);
    box->setSuffix(suffix);
    box->setToolTip(tip);
    box->setKeyboardTracking(false);
    return box;
}

} // namespace

ParametersPanel::ParametersPanel(document::Document& document,
                                 const host::PluginManager& plugins, QWidget* parent)
    : QWidget(parent), m_document(document), m_plugins(plugins) {
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(makeCameraGroup());
    layout->addWidget(makeSessionGroup());
    layout->addStretch(1);

    using document::Document;
    connect(&document, &Document::cameraChanged, this, &ParametersPanel::refreshCamera);
    connect(&document, &Document::planningSettingsChanged, this, &ParametersPanel::refreshCamera);
    connect(&document, &Document::documentReset, this, [this] {
        refreshCamera();
        refreshSession();
    });
    connect(&document, &Document::currentSessionChanged, this, &ParametersPanel::refreshSession);
    connect(&document, &Document::sessionChanged, this, [this](document::SessionId id) {
        if (id == m_document.currentSession())
            refreshSession();
    });
    refreshCamera();
    refreshSession();
}

QGroupBox* ParametersPanel::makeCameraGroup() {
    auto* group = new QGroupBox(tr("Camera"), this);
    auto* form = new QFormLayout(group);
    m_width = intBox(group, "cameraWidth", 16, 100000, tr(" px"), tr("Image width in pixels"));
    m_height = intBox(group, "cameraHeight", 16, 100000, tr(" px"), tr("Image height in pixels"));
    m_vfov = doubleBox(group, "cameraVfov", 0.1, 179.0, 0.5, 2, tr(" °"),
                       tr("Vertical field of view"));
    m_standoff = doubleBox(group, "cameraStandoff", 1.0, 100000.0, 10.0, 1, tr(" mm"),
                           tr("Stand-off d0: distance from the surface along the normal"));
    m_searchAngle =
        doubleBox(group, "searchAngle", 1.0, 89.0, 1.0, 1, tr(" °"),
                  tr("A fold sharper than this ends a geodesic (sharp edges bound the grid)"));
    form->addRow(tr("Width"), m_width);
    form->addRow(tr("Height"), m_height);
    form->addRow(tr("Vertical FOV"), m_vfov);
    form->addRow(tr("Stand-off d0"), m_standoff);
    form->addRow(tr("Search angle"), m_searchAngle);
    for (QSpinBox* box : {m_width, m_height})
        connect(box, &QSpinBox::valueChanged, this, &ParametersPanel::applyCamera);
    for (QDoubleSpinBox* box : {m_vfov, m_standoff})
        connect(box, &QDoubleSpinBox::valueChanged, this, &ParametersPanel::applyCamera);
    connect(m_searchAngle, &QDoubleSpinBox::valueChanged, this, [this](double deg) {
        attempt([&] {
            document::PlanningSettings settings = m_document.planningSettings();
            settings.searchAngleDeg = deg;
            m_document.setPlanningSettings(settings);
        });
    });
    return group;
}

QGroupBox* ParametersPanel::makeSessionGroup() {
    m_sessionGroup = new QGroupBox(tr("Start session"), this);
    auto* form = new QFormLayout(m_sessionGroup);
    using namespace planning::camera_limits;
    m_pf = doubleBox(m_sessionGroup, "projectionFactor", kMinProjectionFactor,
                     kMaxProjectionFactor, kProjectionFactorStep, 2, {},
                     tr("Projection factor pf: above 1 leaves gaps between footprints, below 1 "
                        "overlaps them"));
    m_angle = doubleBox(m_sessionGroup, "startAngle", -360.0, 360.0, 5.0, 1, tr(" °"),
                        tr("Start direction, turned about the normal (right button + wheel)"));
    m_criterion = new QComboBox(m_sessionGroup);
    m_criterion->setObjectName("criterion");
    m_criterion->setToolTip(tr("Stoppage criterion: when node insertion stops growing the grid"));
    for (const auto& [record, plugin] : m_plugins.instancesOf<pluginapi::CriterionPlugin>())
        m_criterion->addItem(record->meta.displayName, record->meta.id);
    m_criterionForm = new ParameterForm(m_sessionGroup);
    m_criterionForm->setObjectName("criterionForm");
    form->addRow(tr("Projection factor"), m_pf);
    form->addRow(tr("Start angle"), m_angle);
    form->addRow(tr("Criterion"), m_criterion);
    form->addRow(m_criterionForm);
    for (QDoubleSpinBox* box : {m_pf, m_angle})
        connect(box, &QDoubleSpinBox::valueChanged, this, &ParametersPanel::applySession);
    connect(m_criterion, &QComboBox::currentIndexChanged, this, [this] {
        // A new criterion starts from its defaults (an empty map is completed by validation).
        applyCriterion(m_criterion->currentData().toString(), {});
    });
    connect(m_criterionForm, &ParameterForm::valuesEdited, this, [this](const QVariantMap& v) {
        applyCriterion(m_formCriterion, v);
    });
    return m_sessionGroup;
}

pluginapi::ParameterSchema ParametersPanel::criterionSchema(const QString& criterionId) const {
    for (const auto& [record, plugin] : m_plugins.instancesOf<pluginapi::CriterionPlugin>())
        if (record->meta.id == criterionId)
            return plugin->parameters();
    return {};
}

void ParametersPanel::attempt(const std::function<void()>& edit) {
    try {
        edit();
    } catch (const InputError& e) {
        emit problem(QString::fromStdString(e.what()));
        refreshCamera();
        refreshSession();
    }
}

void ParametersPanel::applyCamera() {
    attempt([&] {
        planning::CameraModel camera = m_document.camera();
        camera.widthPx = m_width->value();
        camera.heightPx = m_height->value();
        camera.vfovDeg = m_vfov->value();
        camera.standoffMm = m_standoff->value();
        if (!document::sameCamera(camera, m_document.camera()))
            m_document.setCamera(camera);
    });
}

void ParametersPanel::applySession() {
    const document::SessionId id = m_document.currentSession();
    const document::StartSession* session = m_document.session(id);
    if (!session)
        return;
    attempt([&] {
        if (m_pf->value() != session->projectionFactor)
            m_document.setProjectionFactor(id, m_pf->value());
        if (m_angle->value() != session->angleDeg)
            m_document.setStartAngle(id, m_angle->value());
    });
}

void ParametersPanel::applyCriterion(const QString& id, const QVariantMap& values) {
    const document::SessionId session = m_document.currentSession();
    if (!m_document.session(session) || id.isEmpty())
        return;
    attempt([&] { m_document.setCriterion(session, id, values); });
}

void ParametersPanel::refreshCamera() {
    const planning::CameraModel& camera = m_document.camera();
    const QSignalBlocker b1(m_width), b2(m_height), b3(m_vfov), b4(m_standoff), b5(m_searchAngle);
    m_width->setValue(camera.widthPx);
    m_height->setValue(camera.heightPx);
    m_vfov->setValue(camera.vfovDeg);
    m_standoff->setValue(camera.standoffMm);
    m_searchAngle->setValue(m_document.planningSettings().searchAngleDeg);
}

void ParametersPanel::refreshSession() {
    const document::StartSession* session = m_document.session(m_document.currentSession());
    m_sessionGroup->setEnabled(session != nullptr);
    if (!session)
        return;
    const QSignalBlocker b1(m_pf), b2(m_angle), b3(m_criterion), b4(m_criterionForm);
    m_pf->setValue(session->projectionFactor);
    m_angle->setValue(session->angleDeg);
    m_criterion->setCurrentIndex(m_criterion->findData(session->criterionId));
    try {
        // Same criterion: new values in the same editors (keeps focus while the user edits);
        // another criterion: a new form from its schema.
        if (m_formCriterion == session->criterionId)
            m_criterionForm->setValues(session->criterionParameters);
        else
            m_criterionForm->setSchema(criterionSchema(session->criterionId),
                                       session->criterionParameters, session->criterionId);
        m_formCriterion = session->criterionId;
    } catch (const InputError& e) {
        emit problem(QString::fromStdString(e.what()));
    }
}

} // namespace geocover::gui
