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
    {
        std::lock_guard lock(m_mutex);
        if (m_model && m_mesh == mesh && m_camera == camera && m_options == options)
            return m_model;
        m_model.reset(); // its memory is free for the new one (unless a caller still holds it)
        m_mesh.reset();
    }
    // Built outside the lock, so a caller with other inputs (or one that is cancelled) never
    // waits for this build; two callers with the same inputs at once may both build.
    auto held = std::make_shared<const HeldModel>(mesh, camera, options, keepGoing);
    std::shared_ptr<const CoverageModel> built(held, &held->model);
    std::lock_guard lock(m_mutex);
    m_model = built;
    m_mesh = mesh;
    m_camera = camera;
    m_options = options;
    ++m_builds;
    return built;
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
