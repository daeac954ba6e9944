#pragma once

// CAD fixtures for the STEP/IGES importer test, made with OpenCASCADE at test time so each
// test knows the exact surface it wrote (and its area, from BRepGProp).

#include <QString>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>

namespace fixtures {

/// Face on a sphere of radius r about the origin: longitude [0, 90°], latitude [0, 60°].
TopoDS_Face sphericalPatch(double radius);
/// Face on a B-spline through a 21x21 grid of z = (x² − y²) / 400 over [−100, 100]².
TopoDS_Face saddleBSpline();
/// A cambered wing skin of two B-spline faces sewn along their common spanwise edge, as a CAD
/// system exports a skin: a leading-edge face wrapping round the nose (radius of curvature down
/// to 54 mm) and the main face behind it, about 2.5 m chordwise by 3 m spanwise, with taper,
/// sweep, dihedral and twist; interpolated B-splines, some 160 KB of STEP. A shell with one
/// shared edge.
TopoDS_Shape wingSkin();
/// Area of the shape's faces from the CAD geometry (BRepGProp::SurfaceProperties).
double cadArea(const TopoDS_Shape& shape);
/// The shape's normal at the middle of the face's parameter range, oriented as the face is.
void faceNormalAtCentre(const TopoDS_Face& face, double& x, double& y, double& z);

/// Writes STEP in the given unit ("MM", "M", "IN"); false when OCCT refuses.
bool writeStep(const TopoDS_Shape& shape, const QString& path, const char* unit = "MM");
/// Writes IGES (trimmed surfaces) in the given unit; false when OCCT refuses.
bool writeIges(const TopoDS_Shape& shape, const QString& path, const char* unit = "MM");

} // namespace fixtures
