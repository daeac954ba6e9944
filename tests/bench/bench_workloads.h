#pragma once

// What bench_geodesic and bench_walk both build: a traceable panel with its walk layout made
// before the timing starts, and random start points inside its faces.

#include "geometry/mesh.h"
#include "geometry/panel_mesh.h"

#include <cstdint>
#include <memory>
#include <random>

namespace geocover::bench {

/// The panel of `mesh` with its walk layout built now (else the first trace builds it, inside
/// the timing).
std::unique_ptr<geometry::PanelMesh> tracePanel(geometry::TriangleMesh mesh);

/// A uniformly random point inside a random face: (face, u, v) with u + v <= 1.
struct FacePoint {
    std::int32_t face;
    double u, v;
};
FacePoint randomFacePoint(const geometry::PanelMesh& mesh, std::mt19937_64& rng);

} // namespace geocover::bench
