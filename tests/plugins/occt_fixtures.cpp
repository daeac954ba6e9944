#include "occt_fixtures.h"

#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepGProp.hxx>
#include <BRepGProp_Face.hxx>
#include <BRepTools.hxx>
#include <GProp_GProps.hxx>
#include <GeomAPI_PointsToBSplineSurface.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_SphericalSurface.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Writer.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <Precision.hxx>
#include <QFile>
#include <STEPControl_Controller.hxx>
#include <STEPControl_Writer.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <cmath>
#include <functional>
#include <gp_Ax3.hxx>
#include <numbers>

namespace fixtures {

namespace {

void quietOcct() {
    static bool done = false;
    if (done)
        return;
    done = true;
    Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
    STEPControl_Controller::Init();
    IGESControl_Controller::Init();
}

} // namespace

TopoDS_Face sphericalPatch(double radius) {
    Handle(Geom_SphericalSurface) sphere =
        new Geom_SphericalSurface(gp_Ax3(gp::Origin(), gp::DZ(), gp::DX()), radius);
    return BRepBuilderAPI_MakeFace(sphere, 0.0, std::numbers::pi / 2, 0.0, std::numbers::pi / 3,
                                   Precision::Confusion())
        .Face();
}

TopoDS_Face saddleBSpline() {
    TColgp_Array2OfPnt grid(1, 21, 1, 21);
    for (int i = 1; i <= 21; ++i) {
        for (int j = 1; j <= 21; ++j) {
            const double x = -100.0 + 10.0 * (i - 1);
            const double y = -100.0 + 10.0 * (j - 1);
            grid.SetValue(i, j, gp_Pnt(x, y, (x * x - y * y) / 400.0));
        }
    }
    const Handle(Geom_BSplineSurface) surface = GeomAPI_PointsToBSplineSurface(grid).Surface();
    return BRepBuilderAPI_MakeFace(surface, Precision::Confusion()).Face();
}

namespace {

// The skin's section at chord parameter s in [0, 1] (0: the leading-edge end, 1: the trailing
// end), then placed at span y: thickness taper, sweep, dihedral and washout twist.
gp_Pnt wingPoint(double x, double z, double y) {
    const double eta = y / 3000.0;
    const double deg = std::numbers::pi / 180.0;
    z *= 1.0 - 0.3 * eta;                          // thinner outboard
    z -= (x - 1000.0) * std::tan(2.0 * deg * eta); // 2° washout at the tip
    return gp_Pnt(x + y * std::tan(8.0 * deg), y, z + y * std::tan(4.0 * deg));
}

// Sampled as densely as a CAD export's fitted skin surfaces come (many knot spans, which is what
// makes BRepMesh slow): the file ends up at some 160 KB, like the CATIA skin of issue 13.
TopoDS_Face skinFace(int chordPoints,
                     const std::function<void(double, double&, double&)>& section) {
    constexpr int kSpanPoints = 26;
    TColgp_Array2OfPnt grid(1, chordPoints, 1, kSpanPoints);
    for (int i = 1; i <= chordPoints; ++i) {
        double x = 0, z = 0;
        section(double(i - 1) / (chordPoints - 1), x, z);
        for (int j = 1; j <= kSpanPoints; ++j)
            grid.SetValue(i, j, wingPoint(x, z, 3000.0 * (j - 1) / (kSpanPoints - 1)));
    }
    // Interpolated, not approximated: a pole and a knot span for every sample, as exporters
    // write fitted skins (an approximation would find the few poles this smooth shape needs).
    GeomAPI_PointsToBSplineSurface fit;
    fit.Interpolate(grid);
    return BRepBuilderAPI_MakeFace(fit.Surface(), Precision::Confusion()).Face();
}

} // namespace

TopoDS_Shape wingSkin() {
    // Leading edge: an ellipse arc (semi-axes 600 chordwise, 180 up) from 20° below the nose
    // (radius of curvature 54 mm there) to its top, where the main face continues with the
    // same tangent and falls 120 mm to the rear spar.
    const TopoDS_Face nose = skinFace(25, [](double s, double& x, double& z) {
        const double phi = (-20.0 + 110.0 * s) * std::numbers::pi / 180.0;
        x = 600.0 * (1.0 - std::cos(phi));
        z = 180.0 * std::sin(phi);
    });
    const TopoDS_Face main = skinFace(35, [](double s, double& x, double& z) {
        x = 600.0 + 1900.0 * s;
        z = 180.0 - 120.0 * s * s;
    });
    BRepBuilderAPI_Sewing sewing(0.01);
    sewing.Add(nose);
    sewing.Add(main);
    sewing.Perform();
    return sewing.SewedShape();
}

double cadArea(const TopoDS_Shape& shape) {
    GProp_GProps props;
    BRepGProp::SurfaceProperties(shape, props);
    return props.Mass();
}

void faceNormalAtCentre(const TopoDS_Face& face, double& x, double& y, double& z) {
    double u0 = 0, u1 = 0, v0 = 0, v1 = 0;
    BRepTools::UVBounds(face, u0, u1, v0, v1);
    BRepGProp_Face props(face);
    gp_Pnt p;
    gp_Vec n;
    props.Normal(0.5 * (u0 + u1), 0.5 * (v0 + v1), p, n);
    n.Normalize();
    x = n.X();
    y = n.Y();
    z = n.Z();
}

bool writeStep(const TopoDS_Shape& shape, const QString& path, const char* unit) {
    quietOcct();
    Interface_Static::SetCVal("write.step.unit", unit);
    STEPControl_Writer writer;
    const bool ok = writer.Transfer(shape, STEPControl_AsIs) == IFSelect_RetDone &&
                    writer.Write(QFile::encodeName(path).constData()) == IFSelect_RetDone;
    Interface_Static::SetCVal("write.step.unit", "MM");
    return ok;
}

bool writeIges(const TopoDS_Shape& shape, const QString& path, const char* unit) {
    quietOcct();
    IGESControl_Writer writer(unit, 0);
    return writer.AddShape(shape) && writer.Write(QFile::encodeName(path).constData());
}

} // namespace fixtures
