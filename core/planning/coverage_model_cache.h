#pragma once

#include "planning/camera_model.h"
#include "planning/coverage.h"

#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>

namespace geocover::geometry {
class PanelMesh;
}

namespace geocover::planning {

class CoverageModel;

/// One CoverageModel kept between evaluations of a panel: building the samples is a fixed cost
/// of every evaluation (tens of milliseconds at 1M triangles), while the model depends only on
/// the mesh, the camera and the coverage options, not on the viewpoints. The kept model also
/// keeps the probe answers it has settled (docs/design.md), so a re-evaluation traces fewer rays.
/// Keyed by the mesh object (a PanelMesh never changes: an edited panel is a new one) and by
/// the whole camera and options (zone, side, sample spacing, limits): any change builds anew.
/// Thread-safe (a build runs outside the lock: no caller waits for another's build); a model
/// handed out stays valid (it holds its mesh) after the cache moves on.
class CoverageModelCache {
public:
    /// The kept model when mesh, camera and options are those it was built for, else a new one
    /// built here (in the caller's thread) that replaces it. Throws what CoverageModel throws
    /// (InputError, Cancelled); then nothing is kept.
    std::shared_ptr<const CoverageModel>
    model(const std::shared_ptr<const geometry::PanelMesh>& mesh, const CameraModel& camera,
          const CoverageOptions& options, const std::function<bool(double)>& keepGoing = {});
    /// Lets the kept model go (its memory is freed once nobody else holds it).
    void clear();
    /// How many models were built so far (for tests and progress figures).
    std::size_t builds() const;

private:
    mutable std::mutex m_mutex;
    std::shared_ptr<const geometry::PanelMesh> m_mesh;
    CameraModel m_camera;
    CoverageOptions m_options;
    std::shared_ptr<const CoverageModel> m_model;
    std::size_t m_builds = 0;
};

} // namespace geocover::planning
