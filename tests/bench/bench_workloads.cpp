#include "bench_workloads.h"

namespace geocover::bench {

std::unique_ptr<geometry::PanelMesh> tracePanel(geometry::TriangleMesh mesh) {
    auto panel = std::make_unique<geometry::PanelMesh>(std::move(mesh));
    panel->prepareWalkLayout();
    return panel;
}

FacePoint randomFacePoint(const geometry::PanelMesh& mesh, std::mt19937_64& rng) {
    std::uniform_int_distribution<std::int32_t> face(
        0, static_cast<std::int32_t>(mesh.faceCount()) - 1);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    FacePoint p{face(rng), 0.0, 0.0};
    p.u = uni(rng);
    p.v = uni(rng);
    if (p.u + p.v > 1.0) { // folded back into the triangle: still uniform
        p.u = 1.0 - p.u;
        p.v = 1.0 - p.v;
    }
    return p;
}

} // namespace geocover::bench
