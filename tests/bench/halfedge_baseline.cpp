#include "halfedge_baseline.h"

#include "geometry/mesh_topology.h"

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <numbers>

namespace geocover::bench {

using geometry::Vec3;

HalfedgeWalkBaseline::HalfedgeWalkBaseline(const geometry::TriangleMesh& mesh)
    : m_position(mesh.positions)
    , m_cosFoldLimit(std::cos(30.0 * std::numbers::pi / 180.0)) {
    const geometry::MeshTopology topology(mesh.triangles, mesh.vertexCount());
    const auto faces = static_cast<std::int32_t>(mesh.triangleCount());
    m_heNext.resize(3 * faces);
    m_heTwin.resize(3 * faces);
    m_heVertex.resize(3 * faces);
    m_heFace.resize(3 * faces);
    m_faceHalfedge.resize(faces);
    m_faceNormal.resize(faces);
    for (std::int32_t f = 0; f < faces; ++f) {
        m_faceHalfedge[f] = 3 * f;
        m_faceNormal[f] = geometry::faceNormal(mesh, f);
        for (int k = 0; k < 3; ++k) {
            const std::int32_t h = 3 * f + k;
            m_heNext[h] = 3 * f + (k + 1) % 3;
            m_heTwin[h] = topology.twin(h);
            m_heVertex[h] = mesh.triangles[f][k];
            m_heFace[h] = f;
        }
    }
}

HalfedgeWalkBaseline::Walk HalfedgeWalkBaseline::walk(std::int32_t f, double u, double v, Vec3 dir,
                                                      double length) const {
    Walk out;
    std::array<double, 3> b{1.0 - u - v, u, v};
    int onEdge = -1; // the corner opposite the edge the walk entered by
    double remaining = length;
    for (;;) {
        ++out.faces;
        // The face's half-edges by next pointers, corners by the half-edges' vertices.
        const std::array<std::int32_t, 3> he{m_faceHalfedge[f], m_heNext[m_faceHalfedge[f]],
                                             m_heNext[m_heNext[m_faceHalfedge[f]]]};
        const std::array<Vec3, 3> p{m_position[m_heVertex[he[0]]], m_position[m_heVertex[he[1]]],
                                    m_position[m_heVertex[he[2]]]};
        const std::array<Vec3, 3> edges{p[2] - p[1], p[0] - p[2], p[1] - p[0]};
        const Vec3& n = m_faceNormal[f];
        const Vec3 w = dir.cross(n);
        const double twiceArea = n.dot(edges[2].cross(-edges[1]));
        int exit = -1;
        double bestT = 0.0;
        for (int k = 0; k < 3; ++k) {
            const double rate = edges[k].dot(w) / twiceArea;
            if (k == onEdge || !(rate < 0.0))
                continue;
            const double t = b[k] / -rate;
            if (exit < 0 || t < bestT) {
                exit = k;
                bestT = t;
            }
        }
        if (exit < 0 || remaining <= bestT) {
            const double t = exit < 0 ? 0.0 : remaining;
            for (int k = 0; k < 3; ++k)
                b[k] += t * edges[k].dot(w) / twiceArea;
            out.end = b[0] * p[0] + b[1] * p[1] + b[2] * p[2];
            return out;
        }
        remaining -= bestT;
        const int i = (exit + 1) % 3, j = (exit + 2) % 3;
        const double bi = b[i] + bestT * edges[i].dot(w) / twiceArea;
        const double bj = b[j] + bestT * edges[j].dot(w) / twiceArea;
        const double s = bj / (bi + bj);
        out.end = p[i] + s * (p[j] - p[i]);
        const std::int32_t h = he[i]; // from corner i to corner j
        const std::int32_t twin = m_heTwin[h];
        if (s <= 1e-9 || s >= 1.0 - 1e-9 || twin < 0)
            return out;
        const std::int32_t g = m_heFace[twin];
        const Vec3& ng = m_faceNormal[g];
        if (n.dot(ng) < m_cosFoldLimit)
            return out;
        const Vec3& e = edges[exit];
        const Vec3 unfolded = dir.dot(e) * e + dir.dot(n.cross(e)) * ng.cross(e);
        dir = unfolded.normalized();
        // The twin's place in g, found by walking g's half-edges.
        int jg = 0;
        for (std::int32_t x = m_faceHalfedge[g]; x != twin; x = m_heNext[x])
            ++jg;
        b[jg] = s;
        b[(jg + 1) % 3] = 1.0 - s;
        b[(jg + 2) % 3] = 0.0;
        onEdge = (jg + 2) % 3;
        f = g;
    }
}

} // namespace geocover::bench
