#include "fuzz_support.h"

#include "geometry/mesh_cleanup.h"
#include "geometry/panel_mesh.h"
#include "geometry/ray_caster.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace geocover::fuzz {

void note(const std::string& outcome) {
    static const bool verbose = std::getenv("GEOCOVER_FUZZ_VERBOSE") != nullptr;
    if (verbose)
        std::fprintf(stderr, "GEOCOVER_FUZZ: %s\n", outcome.c_str());
}

void checkRefusal(const InputError& error, std::string_view name) {
    note(std::string("refused: ") + error.what());
    const std::string_view message = error.what();
    const bool oneLine = message.find_first_of("\r\n") == std::string_view::npos;
    const bool named = name.empty() || message.starts_with(std::string(name) + ": ");
    if (!message.empty() && oneLine && named)
        return;
    std::fprintf(stderr, "bad InputError message (want one line starting with \"%.*s: \"): %s\n",
                 static_cast<int>(name.size()), name.data(), error.what());
    std::abort();
}

void exercisePanel(geometry::TriangleMesh mesh) {
    geometry::cleanupMesh(mesh);
    const geometry::PanelMesh panel(std::move(mesh));
    // Touch what planning reads first, so a NaN or an index out of range shows up here.
    volatile double sink = panel.area() + panel.meanEdgeLength();
    if (panel.faceCount() > 0)
        sink = sink + panel.foldAngle(0) + panel.faceNormal(0).norm();
    const geometry::RayCaster& rays = panel.rayCaster();
    const geometry::Vec3 centre = panel.bounds().center();
    const geometry::Vec3 above =
        centre + geometry::Vec3::UnitZ() * (panel.bounds().diagonal() + 1.0);
    if (const auto hit = rays.intersect(above, -geometry::Vec3::UnitZ()))
        sink = sink + hit->distance;
    sink = sink + rays.closestPoint(above).distance;
    (void)sink;
    note("accepted: " + std::to_string(panel.faceCount()) + " triangles, " +
         std::to_string(panel.vertexCount()) + " vertices");
}

} // namespace geocover::fuzz
