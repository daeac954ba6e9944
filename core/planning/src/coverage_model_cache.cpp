#include "planning/coverage_model_cache.h"

#include "geometry/error.h"
#include "planning/coverage_model.h"

namespace geocover::planning {
namespace {

// The model and the mesh it refers to, released together.
struct HeldModel {
    std::shared_ptr<const geometry::PanelMesh> mesh;
    CoverageModel model;

    HeldModel(std::shared_ptr<const geometry::PanelMesh> m, const CameraModel& camera,
              const CoverageOptions& options, const std::function<bool(double)>& keepGoing)
        : mesh(std::move(m))
        , model(*mesh, camera, options, keepGoing) {}
};

} // namespace

std::shared_ptr<const CoverageModel>
CoverageModelCache::model(const std::shared_ptr<const geometry::PanelMesh>& mesh,
                          const CameraModel& camera, const CoverageOptions& options,
                          const std::function<bool(double)>& keepGoing) {
    if (!mesh)
        throw InputError("coverage: there is no panel mesh");
    // Held while building: a second caller with the same inputs waits and then shares it.
    const std::lock_guard lock(m_mutex);
    if (m_model && m_mesh == mesh && m_camera == camera && m_options == options)
        return m_model;
    m_model.reset(); // its memory is free for the new one (unless a caller still holds it)
    m_mesh.reset();
    auto held = std::make_shared<const HeldModel>(mesh, camera, options, keepGoing);
    m_model = std::shared_ptr<const CoverageModel>(held, &held->model);
    m_mesh = mesh;
    m_camera = camera;
    m_options = options;
    ++m_builds;
    return m_model;
}

void CoverageModelCache::clear() {
    const std::lock_guard lock(m_mutex);
    m_model.reset();
    m_mesh.reset();
    m_options = {};
}

std::size_t CoverageModelCache::builds() const {
    const std::lock_guard lock(m_mutex);
    return m_builds;
}

} // namespace geocover::planning
