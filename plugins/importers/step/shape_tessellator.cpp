#include "shape_tessellator.h"

#include "planning/cancel.h"

#include <BRepBndLib.hxx>
#include <BRepGProp.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GProp_GProps.hxx>
#include <IMeshTools_Parameters.hxx>
#include <Message_ProgressScope.hxx>
#include <Poly_PolygonOnTriangulation.hxx>
#include <Poly_Triangulation.hxx>
#include <TopAbs_Orientation.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Vertex.hxx>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>
#include <utility>
#include <vector>

namespace geocover::plugins::step {

namespace {

using geometry::Triangle;
using geometry::Vec3;

Vec3 toVec3(const gp_Pnt& p) {
    return Vec3(p.X(), p.Y(), p.Z());
}

// Stitches the per-face triangulations back together through the shape's topology rather than
// by comparing coordinates: BRepMesh discretises every edge once and lists, per face, which
// triangulation nodes lie on it (Poly_PolygonOnTriangulation). Nodes of the same edge, or of the
// same topological vertex, become one mesh vertex, so a seam closes, a sphere's pole (a
// degenerated edge) collapses to one point and a solid comes out watertight, all without a
// tolerance. Whatever the topology does not cover stays apart; cleanupMesh welds by distance.
class TopologyWelder {
public:
    TopologyWelder(geometry::TriangleMesh& mesh, double matchTolerance)
        : m_mesh(mesh)
        , m_tolerance(matchTolerance) {}

    // Appends one face's triangles; false when the face has no triangulation.
    bool appendFace(const TopoDS_Face& face);

private:
    using NodeMap = std::vector<std::int32_t>; // triangulation node (1-based) -> mesh vertex

    std::int32_t addVertex(const Vec3& p) {
        m_mesh.positions.push_back(p);
        return static_cast<std::int32_t>(m_mesh.positions.size() - 1);
    }
    std::int32_t vertexFor(const TopoDS_Vertex& vertex, const Vec3& p);
    void mapEdge(const TopoDS_Edge& edge, const Poly_PolygonOnTriangulation& polygon,
                 const std::vector<Vec3>& nodes, NodeMap& map);
    bool sameSequence(const std::vector<std::int32_t>& ids,
                      const Poly_PolygonOnTriangulation& polygon, const std::vector<Vec3>& nodes,
                      bool reversed) const;

    geometry::TriangleMesh& m_mesh;
    double m_tolerance;
    TopTools_IndexedMapOfShape m_vertices; // IsSame identity: TShape and location
    std::vector<std::int32_t> m_vertexIds;
    TopTools_IndexedMapOfShape m_edges;
    std::vector<std::vector<std::int32_t>> m_edgeIds; // mesh vertices along each edge
};

std::int32_t TopologyWelder::vertexFor(const TopoDS_Vertex& vertex, const Vec3& p) {
    if (vertex.IsNull())
        return addVertex(p);
    const int index = m_vertices.Add(vertex); // 1-based; returns the existing index if present
    if (static_cast<std::size_t>(index) > m_vertexIds.size())
        m_vertexIds.push_back(addVertex(p));
    return m_vertexIds[static_cast<std::size_t>(index - 1)];
}

// The same edge seen from another face lists its nodes in the same order along the edge; the
// positions are compared anyway, so a mismatch costs a crack (welded later), never a fold.
bool TopologyWelder::sameSequence(const std::vector<std::int32_t>& ids,
                                  const Poly_PolygonOnTriangulation& polygon,
                                  const std::vector<Vec3>& nodes, bool reversed) const {
    const int n = polygon.NbNodes();
    for (int k = 1; k <= n; ++k) {
        const std::int32_t id = ids[static_cast<std::size_t>(reversed ? n - k : k - 1)];
        if ((m_mesh.positions[static_cast<std::size_t>(id)] -
             nodes[static_cast<std::size_t>(polygon.Node(k))])
                .norm() > m_tolerance)
            return false;
    }
    return true;
}

void TopologyWelder::mapEdge(const TopoDS_Edge& edge, const Poly_PolygonOnTriangulation& polygon,
                             const std::vector<Vec3>& nodes, NodeMap& map) {
    const int n = polygon.NbNodes();
    const auto node = [&](int k) { return static_cast<std::size_t>(polygon.Node(k)); };
    if (BRep_Tool::Degenerated(edge)) {
        const std::int32_t id = vertexFor(TopExp::FirstVertex(edge), nodes[node(1)]);
        for (int k = 1; k <= n; ++k)
            map[node(k)] = id;
        return;
    }
    const int index = m_edges.Add(edge);
    if (static_cast<std::size_t>(index) > m_edgeIds.size()) {
        std::vector<std::int32_t> ids(static_cast<std::size_t>(n));
        for (int k = 1; k <= n; ++k) {
            std::int32_t& id = map[node(k)];
            if (id < 0)
                id = k == 1   ? vertexFor(TopExp::FirstVertex(edge), nodes[node(k)])
                     : k == n ? vertexFor(TopExp::LastVertex(edge), nodes[node(k)])
                              : addVertex(nodes[node(k)]);
            ids[static_cast<std::size_t>(k - 1)] = id;
        }
        m_edgeIds.push_back(std::move(ids));
        return;
    }
    const std::vector<std::int32_t>& ids = m_edgeIds[static_cast<std::size_t>(index - 1)];
    if (ids.size() != static_cast<std::size_t>(n))
        return;
    const bool forward = sameSequence(ids, polygon, nodes, false);
    if (!forward && !sameSequence(ids, polygon, nodes, true))
        return;
    for (int k = 1; k <= n; ++k)
        map[node(k)] = ids[static_cast<std::size_t>(forward ? k - 1 : n - k)];
}

bool TopologyWelder::appendFace(const TopoDS_Face& face) {
    TopLoc_Location location;
    const Handle(Poly_Triangulation) triangulation = BRep_Tool::Triangulation(face, location);
    if (triangulation.IsNull() || triangulation->NbTriangles() == 0)
        return false;
    const gp_Trsf transform = location.Transformation();
    const int nodeCount = triangulation->NbNodes();
    std::vector<Vec3> nodes(static_cast<std::size_t>(nodeCount) + 1);
    for (int i = 1; i <= nodeCount; ++i)
        nodes[static_cast<std::size_t>(i)] = toVec3(triangulation->Node(i).Transformed(transform));

    NodeMap map(static_cast<std::size_t>(nodeCount) + 1, -1);
    // Oriented edges: a seam is visited twice, once per side, each with its own polygon.
    for (TopExp_Explorer it(face, TopAbs_EDGE); it.More(); it.Next()) {
        const TopoDS_Edge& edge = TopoDS::Edge(it.Current());
        const Handle(Poly_PolygonOnTriangulation)& polygon =
            BRep_Tool::PolygonOnTriangulation(edge, triangulation, location);
        if (!polygon.IsNull())
            mapEdge(edge, *polygon, nodes, map);
    }
    for (int i = 1; i <= nodeCount; ++i)
        if (map[static_cast<std::size_t>(i)] < 0)
            map[static_cast<std::size_t>(i)] = addVertex(nodes[static_cast<std::size_t>(i)]);

    // The triangulation follows the surface's parametric orientation; a reversed face, or a
    // mirroring placement, turns the outside over.
    const bool flip = (face.Orientation() == TopAbs_REVERSED) != transform.IsNegative();
    for (int t = 1; t <= triangulation->NbTriangles(); ++t) {
        int a = 0, b = 0, c = 0;
        triangulation->Triangle(t).Get(a, b, c);
        if (flip)
            std::swap(b, c);
        const Triangle tri{map[static_cast<std::size_t>(a)], map[static_cast<std::size_t>(b)],
                           map[static_cast<std::size_t>(c)]};
        // Triangles touching a collapsed pole twice have no area left.
        if (tri[0] != tri[1] && tri[1] != tri[2] && tri[2] != tri[0])
            m_mesh.triangles.push_back(tri);
    }
    return true;
}

} // namespace

double shapeDiagonal(const TopoDS_Shape& shape) {
    Bnd_Box box;
    BRepBndLib::Add(shape, box);
    if (box.IsVoid())
        return 0.0;
    return std::sqrt(box.SquareExtent());
}

namespace {

// Area of the face's triangulation (its placement is rigid: the area needs no transform).
double triangulationArea(const TopoDS_Face& face) {
    TopLoc_Location location;
    const Handle(Poly_Triangulation) triangulation = BRep_Tool::Triangulation(face, location);
    if (triangulation.IsNull())
        return 0.0;
    double area = 0.0;
    for (int t = 1; t <= triangulation->NbTriangles(); ++t) {
        int a = 0, b = 0, c = 0;
        triangulation->Triangle(t).Get(a, b, c);
        const gp_Vec ab(triangulation->Node(a), triangulation->Node(b));
        const gp_Vec ac(triangulation->Node(a), triangulation->Node(c));
        area += 0.5 * ab.Crossed(ac).Magnitude();
    }
    return area;
}

struct FaceAreas {
    std::vector<TopoDS_Face> faces;
    std::vector<double> exact; ///< BRepGProp, computed once: the surfaces do not change
};

FaceAreas exactFaceAreas(const TopoDS_Shape& shape) {
    FaceAreas areas;
    for (TopExp_Explorer it(shape, TopAbs_FACE); it.More(); it.Next()) {
        const TopoDS_Face& face = TopoDS::Face(it.Current());
        GProp_GProps props;
        BRepGProp::SurfaceProperties(face, props);
        areas.faces.push_back(face);
        areas.exact.push_back(props.Mass());
    }
    return areas;
}

// Summed per face, so a face meshed too coarsely cannot hide behind another's rounding. An
// inscribed triangle is never larger than the surface piece above it, so the deficit is what
// a chord costs and only shrinks as the mesh is refined.
double areaError(const FaceAreas& areas, TessellationResult& result) {
    double exact = 0.0, mesh = 0.0, error = 0.0;
    for (std::size_t f = 0; f < areas.faces.size(); ++f) {
        const double meshed = triangulationArea(areas.faces[f]);
        if (meshed <= 0.0)
            continue; // unmeshed: counted in facesNotMeshed, not an area error
        exact += areas.exact[f];
        mesh += meshed;
        error += std::abs(meshed - areas.exact[f]);
    }
    result.exactArea = exact;
    result.meshArea = mesh;
    return exact > 0.0 ? error / exact : 0.0;
}

IMeshTools_Parameters meshParameters(const TessellationOptions& options, int pass) {
    IMeshTools_Parameters parameters;
    // A chord's area deficit grows with the linear deflection and with the square of the
    // angle it spans: a quarter of the one and half the other cut it about fourfold.
    parameters.Deflection = options.linearDeflection / std::pow(4.0, pass);
    parameters.Angle = options.angularDeflection / std::pow(2.0, pass);
    parameters.InParallel = options.parallel;
    return parameters;
}

int countFaces(const TopoDS_Shape& shape) {
    int count = 0;
    for (TopExp_Explorer it(shape, TopAbs_FACE); it.More(); it.Next())
        ++count;
    return count;
}

// An OCCT algorithm broken off by the indicator returns a partial result: do not use it.
void throwIfBroken(const Message_ProgressScope& scope) {
    if (scope.UserBreak())
        throw planning::Cancelled();
}

} // namespace

TessellationResult tessellateShape(const TopoDS_Shape& shape, const TessellationOptions& options,
                                   const Message_ProgressRange& range) {
    // Meshing takes nearly all the time, the weld little. The first pass is usually the only
    // one; the refinement passes share what it leaves.
    Message_ProgressScope scope(range, "Tessellation", 100);
    TessellationResult result;
    const bool checkArea = options.areaTolerance > 0.0;
    const FaceAreas areas = checkArea ? exactFaceAreas(shape) : FaceAreas{};
    const int refinements = checkArea ? std::max(0, options.maxRefinements) : 0;
    Message_ProgressScope meshing(scope.Next(90), "Meshing", 100);
    for (int pass = 0; pass <= refinements; ++pass) {
        if (pass > 0) {
            // From scratch: BRepMesh keeps a triangulation it deems fine enough.
            BRepTools::Clean(shape);
            result.refinements = pass;
        }
        const double share = refinements == 0 ? 100.0 : pass == 0 ? 80.0 : 20.0 / refinements;
        BRepMesh_IncrementalMesh mesher(shape, meshParameters(options, pass), meshing.Next(share));
        throwIfBroken(scope);
        if (!checkArea || areaError(areas, result) <= options.areaTolerance)
            break;
    }
    meshing.Close();
    // Matching nodes of one edge seen from two faces: they are the same edge samples, so any
    // distance beyond rounding means the lists do not correspond.
    TopologyWelder welder(result.mesh, 1e-6 * std::max(1.0, shapeDiagonal(shape)));
    Message_ProgressScope welding(scope.Next(10), "Welding", std::max(1, countFaces(shape)));
    for (TopExp_Explorer it(shape, TopAbs_FACE); it.More() && welding.More(); it.Next()) {
        ++result.faces;
        if (!welder.appendFace(TopoDS::Face(it.Current())))
            ++result.facesNotMeshed;
        welding.Next();
    }
    throwIfBroken(scope);
    return result;
}

} // namespace geocover::plugins::step
