#pragma once

#include "geometry/mesh.h"

#include <Message_ProgressRange.hxx>
#include <TopoDS_Shape.hxx>

namespace geocover::plugins::step {

struct TessellationOptions {
    double linearDeflection = 1.0;    ///< mm: largest distance between mesh and surface
    double angularDeflection = 0.087; ///< radians between neighbouring facet normals
    /// Largest relative difference between the mesh's area and the exact B-rep area
    /// (BRepGProp); the mesh is refined until it holds. 0: no check.
    double areaTolerance = 5e-4;
    /// Refinement passes at most, each with a quarter of the linear and half the angular
    /// deflection (the area deficit falls about fourfold a pass).
    int maxRefinements = 3;
    bool parallel = true; ///< BRepMesh on all cores (faces and edges in parallel)
};

struct TessellationResult {
    geometry::TriangleMesh mesh; ///< every face's triangles, welded along shared edges
    int faces = 0;               ///< faces in the shape
    int facesNotMeshed = 0;      ///< faces OpenCASCADE produced no triangulation for
    int refinements = 0;         ///< passes beyond the first that the area check asked for
    double exactArea = 0.0;      ///< mm², BRepGProp over the meshed faces (0 without the check)
    double meshArea = 0.0;       ///< mm², the triangles of those faces
};

/// Length of the shape's bounding-box diagonal (mm); 0 for an empty shape.
double shapeDiagonal(const TopoDS_Shape& shape);

/// Meshes every face with BRepMesh and gathers the triangles, oriented as the faces are (a
/// reversed face's triangles are turned over), welded along the edges and vertices the faces
/// share (a closed solid comes out watertight). `range` follows the meshing and the welding;
/// throws planning::Cancelled when its indicator asked to stop.
/// Throws Standard_Failure from OpenCASCADE; the caller turns it into an InputError.
TessellationResult tessellateShape(const TopoDS_Shape& shape, const TessellationOptions& options,
                                   const Message_ProgressRange& range = Message_ProgressRange());

} // namespace geocover::plugins::step
