#pragma once

#include "document/criterion_provider.h"
#include "document/document.h"
#include "host/plugin_coverage_planner_provider.h"
#include "host/plugin_manager.h"

#include <QByteArray>
#include <QString>
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>

namespace geocover::pluginapi {
class CriterionPlugin;
}

namespace geocover::document::test {

/// A criterion whose first evaluate() blocks until released: lets a test cancel a preview
/// while it is provably running.
struct Gate {
    std::mutex mutex;
    std::condition_variable cv;
    bool entered = false;
    bool released = false;
    std::atomic<int> calls{0};

    void reset();
    void release();
    /// Waits until the criterion has been entered (false after the timeout).
    bool waitEntered(int timeoutMs);
};

/// The real criterion plugins (direct, indirect) from the build tree's plugin folder, plus
/// "gate" (continue everywhere, first call blocks on gate()).
class TestCriteria final : public CriterionProvider {
public:
    TestCriteria();
    QStringList ids() const override;
    QVariantMap validate(const QString& id, const QVariantMap& values) const override;
    std::unique_ptr<planning::StoppageCriterion> create(const QString& id,
                                                        const QVariantMap& values) const override;
    static Gate& gate();

private:
    const pluginapi::CriterionPlugin& plugin(const QString& id) const;
    host::PluginManager m_plugins;
};

/// The real coverage planner plugins (geodesic, optimise) from the build tree's plugin folder,
/// for the Document's automatic coverage.
class TestPlanners {
public:
    TestPlanners();
    const CoveragePlannerProvider* provider() const { return &m_provider; }

private:
    host::PluginManager m_plugins;
    host::PluginCoveragePlannerProvider m_provider{m_plugins};
};

/// A cleaned sample panel, shared (built once per name and density).
std::shared_ptr<const geometry::PanelMesh> samplePanel(const char* name, double density);

/// The document's canonical JSON without the mesh data (compact): equal documents, equal bytes.
QByteArray canonical(const Document& document);

/// A saved set with `count` synthetic nodes on a grid (valid frames, unit vectors).
SavedSet syntheticSet(int count, double offsetMm, const QString& name);

/// A document with a flat-plate panel, two sessions with start points (the first with a ready
/// preview), two saved sets, travel and export settings; the undo stack is then cleared.
void makeRichDocument(Document& document);

} // namespace geocover::document::test
