// The reference panels against their analytic shapes: every later geodesic and planning test
// builds on these meshes, so each must be clean, on its surface, and facing the right way.

#include "geometry/error.h"
#include "geometry/mesh.h"
#include "geometry/mesh_cleanup.h"
#include "geometry/mesh_topology.h"
#include "samples/samples.h"

#include <Eigen/Geometry>
#include <QTest>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <string>

using namespace geocover;
using namespace geocover::geometry;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kThickness = 5.0;

// docs/design.md, "Reference panels", restated here so the tests do not borrow the generator's
// constants.
constexpr double kR = 1000.0;
constexpr double kArc = 100.0 * kPi / 180.0;
constexpr double kLength = 1360.0;
constexpr double kCapZ = 869.0;
constexpr double kNoseR = 400.0;
constexpr double kNoseL = 1000.0;
const double kRho = (kNoseR * kNoseR + kNoseL * kNoseL) / (2 * kNoseR);
const double kCrown = kR * (1 - std::cos(kArc / 2)); // height of the cylinder's crown

/// What a sample should be, from its analytic description.
struct Shape {
    int boundaryLoops;
    double area; // inspected (upper) area in mm²
    Vec3 boxMin, boxMax;
    double boxTolerance; // mm: polygons of rings may fall short of the extreme points
    /// Distance in mm from p to the analytic surface offset by `offset` to the non-inspected side.
    std::function<double(const Vec3& p, double offset)> residual;
    /// Unit normal toward the inspected side at (or nearest to) p.
    std::function<Vec3(const Vec3& p)> normal;
};

// Simpson's rule on [a, b] with n (even) intervals.
double simpson(const std::function<double(double)>& f, double a, double b, int n) {
    const double h = (b - a) / n;
    double sum = f(a) + f(b);
    for (int i = 1; i < n; ++i)
        sum += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
    return sum * h / 3;
}

double noseArea() {
    // Profile y(x) = sqrt(rho² − (L − x)²) + R − rho, x from the tip; surface 2π y sqrt(1 + y'²).
    return simpson(
        [](double x) {
            const double u = kNoseL - x;
            const double root = std::sqrt(kRho * kRho - u * u);
            const double y = root + kNoseR - kRho;
            const double dy = u / root;
            return 2 * kPi * y * std::sqrt(1 + dy * dy);
        },
        0.0, kNoseL, 20000);
}

double saddleHeight(double x, double y) {
    return (x * x - y * y) / 2000.0 + 180.0;
}
Vec3 saddleNormal(double x, double y) {
    return Vec3(-x / 1000, y / 1000, 1).normalized();
}

double saddleArea() {
    return simpson(
        [](double x) {
            return simpson([x](double y) { return std::sqrt(1 + (x * x + y * y) / 1e6); }, -600,
                           600, 400);
        },
        -600, 600, 400);
}

/// Distance from p to the saddle offset by `offset` along −n: solves p = q − offset · n(q).
double saddleResidual(const Vec3& p, double offset) {
    double u = p.x();
    double w = p.y();
    for (int i = 0; i < 50; ++i) {
        const Vec3 n = saddleNormal(u, w);
        u = p.x() + offset * n.x();
        w = p.y() + offset * n.y();
    }
    return std::abs(saddleHeight(u, w) - offset * saddleNormal(u, w).z() - p.z());
}

Shape cylinderShape(bool concave) {
    // Convex: axis at z = −R cos(θ/2), surface radius R, material inward. Concave: turned over,
    // axis at z = R, material outward.
    const double axisZ = concave ? kR : kCrown - kR;
    const double sign = concave ? -1.0 : 1.0;
    const double area = kR * kArc * kLength - 300 * 250 - kPi * 125 * 125;
    const double half = kR * std::sin(kArc / 2);
    return {3,
            area,
            Vec3(-half, -kLength / 2, 0),
            Vec3(half, kLength / 2, kCrown),
            1e-6,
            [=](const Vec3& p, double off) {
                return std::abs(std::hypot(p.x(), p.z() - axisZ) - (kR - sign * off));
            },
            [=](const Vec3& p) { return Vec3(sign * Vec3(p.x(), 0, p.z() - axisZ).normalized()); }};
}

Shape sphereShape(bool concave) {
    const Vec3 centre = concave ? Vec3(0, 0, kCapZ) : Vec3::Zero();
    const double sign = concave ? -1.0 : 1.0;
    return {1,
            kPi / 2 * kR * kCapZ, // a quarter of the zone 0 ≤ z ≤ 869: 2πR·869 / 4
            concave ? Vec3(-kR, 0, 0) : Vec3::Zero(),
            concave ? Vec3(0, kR, kCapZ) : Vec3(kR, kR, kCapZ),
            1e-6,
            [=](const Vec3& p, double off) {
                return std::abs((p - centre).norm() - (kR - sign * off));
            },
            [=](const Vec3& p) { return Vec3(sign * (p - centre).normalized()); }};
}

const Shape& shapeOf(const std::string& name) {
    static const std::map<std::string, Shape> shapes = [] {
        std::map<std::string, Shape> m;
        m.emplace("cylinder-cutouts", cylinderShape(false));
        m.emplace("cylinder-cutouts-concave", cylinderShape(true));
        m.emplace("octant", sphereShape(false));
        m.emplace("octant-concave", sphereShape(true));
        m.emplace("hemisphere",
                  Shape{1, 2 * kPi * kR * kR, Vec3(-kR, -kR, 0), Vec3(kR, kR, kR), 0.5,
                        [](const Vec3& p, double off) { return std::abs(p.norm() - (kR - off)); },
                        [](const Vec3& p) { return Vec3(p.normalized()); }});
        // The ogive's arc is centred at r = R − rho on the floor; offsetting it keeps the centre.
        m.emplace("nose-cone",
                  Shape{1, noseArea(), Vec3(-kNoseR, -kNoseR, 0), Vec3(kNoseR, kNoseR, kNoseL), 0.5,
                        [](const Vec3& p, double off) {
                            const double rho = kRho - off;
                            const double r = std::hypot(p.x(), p.y());
                            const double z2 = std::min(p.z() * p.z(), rho * rho);
                            return std::abs(r - (std::sqrt(rho * rho - z2) + kNoseR - kRho));
                        },
                        [](const Vec3& p) {
                            const double r = std::hypot(p.x(), p.y());
                            const double radial = r - (kNoseR - kRho);
                            return Vec3(
                                Vec3(radial * p.x() / r, radial * p.y() / r, p.z()).normalized());
                        }});
        m.emplace("saddle",
                  Shape{1, saddleArea(), Vec3(-600, -600, 0), Vec3(600, 600, 360), 1e-6,
                        saddleResidual, [](const Vec3& p) { return saddleNormal(p.x(), p.y()); }});
        m.emplace("flat-plate",
                  Shape{1, 1000.0 * 600.0, Vec3(-500, -300, 0), Vec3(500, 300, 0), 1e-9,
                        [](const Vec3& p, double off) { return std::abs(p.z() + off); },
                        [](const Vec3&) { return Vec3(0, 0, 1); }});
        return m;
    }();
    return shapes.at(name);
}

double signedVolume(const TriangleMesh& mesh) {
    double v = 0;
    for (const Triangle& t : mesh.triangles)
        v += mesh.positions[t[0]].dot(mesh.positions[t[1]].cross(mesh.positions[t[2]])) / 6.0;
    return v;
}

Vec3 centroid(const TriangleMesh& mesh, std::size_t f) {
    const Triangle& t = mesh.triangles[f];
    return (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0;
}

double minAngleDegrees(const TriangleMesh& mesh) {
    double best = 180;
    for (const Triangle& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) {
            const Vec3& p = mesh.positions[t[k]];
            const Vec3 e1 = mesh.positions[t[(k + 1) % 3]] - p;
            const Vec3 e2 = mesh.positions[t[(k + 2) % 3]] - p;
            best = std::min(best, std::atan2(e1.cross(e2).norm(), e1.dot(e2)) * 180 / kPi);
        }
    return best;
}

TriangleMesh build(const QString& name, bool solid, double density = 1.0) {
    return samples::makeSample(name.toStdString(), {solid ? kThickness : 0.0, density});
}

void checkDensity100(const std::string& name) {
    const TriangleMesh mesh = samples::makeSample(name, {0.0, 100.0});
    const TriangleMesh base = samples::makeSample(name);
    const double ratio =
        static_cast<double>(mesh.triangleCount()) / static_cast<double>(base.triangleCount());
    QVERIFY2(ratio > 95 && ratio < 105, qPrintable(QString::number(ratio)));
    const MeshTopology topology(mesh.triangles, mesh.vertexCount());
    QCOMPARE(topology.nonManifoldEdgeCount(), std::size_t(0));
    QCOMPARE(topology.componentCount(), std::size_t(1));
    QCOMPARE(topology.boundaryLoopCount(), std::size_t(shapeOf(name).boundaryLoops));
}

// One row a sample, or two (sheet and solid) when withSolids.
void addSampleRows(bool withSolids) {
    QTest::addColumn<QString>("name");
    QTest::addColumn<bool>("solid");
    for (const auto& info : samples::sampleCatalog()) {
        const QString name = QString::fromStdString(info.name);
        if (!withSolids) {
            QTest::newRow(qPrintable(name)) << name << false;
            continue;
        }
        QTest::newRow(qPrintable(name + "/sheet")) << name << false;
        QTest::newRow(qPrintable(name + "/solid")) << name << true;
    }
}

} // namespace

class TestSamples : public QObject {
    Q_OBJECT

private slots:
    void catalogListsTheSpecSamplesInOrder() {
        const std::vector<std::string> expected = {"cylinder-cutouts", "cylinder-cutouts-concave",
                                                   "octant",           "octant-concave",
                                                   "hemisphere",       "nose-cone",
                                                   "saddle",           "flat-plate"};
        const auto& catalog = samples::sampleCatalog();
        QCOMPARE(catalog.size(), expected.size());
        for (std::size_t i = 0; i < expected.size(); ++i) {
            QCOMPARE(catalog[i].name, expected[i]);
            QVERIFY(!catalog[i].description.empty());
            QVERIFY(samples::isSampleName(expected[i]));
        }
        QVERIFY(!samples::isSampleName(""));
        QVERIFY(!samples::isSampleName("Octant"));
        QVERIFY(!samples::isSampleName("cylinder"));
    }

    void meshIsClean_data() { addSampleRows(true); }
    void meshIsClean() {
        QFETCH(QString, name);
        QFETCH(bool, solid);
        const TriangleMesh mesh = build(name, solid);
        QVERIFY(!mesh.empty());
        for (const Vec3& p : mesh.positions)
            QVERIFY(p.allFinite());
        std::set<std::array<std::int32_t, 3>> seen;
        for (std::size_t f = 0; f < mesh.triangleCount(); ++f) {
            const Triangle& t = mesh.triangles[f];
            double longest = 0;
            for (int k = 0; k < 3; ++k)
                longest = std::max(longest,
                                   (mesh.positions[t[k]] - mesh.positions[t[(k + 1) % 3]]).norm());
            // Not merely non-zero: no sliver anywhere near what clean-up would call degenerate.
            QVERIFY2(faceArea(mesh, f) > 1e-3 * longest * longest, qPrintable(QString::number(f)));
            std::array<std::int32_t, 3> key = t;
            std::sort(key.begin(), key.end());
            QVERIFY2(seen.insert(key).second, "duplicate triangle");
        }
        TriangleMesh copy = mesh;
        const CleanupReport report = cleanupMesh(copy);
        QCOMPARE(report.weldedVertices, std::size_t(0));
        QCOMPARE(report.unreferencedVertices, std::size_t(0));
        QCOMPARE(report.removedTriangles(), std::size_t(0));
        QCOMPARE(report.flippedTriangles, std::size_t(0));
        QCOMPARE(report.nonOrientableComponents, std::size_t(0));
        QCOMPARE(copy.triangleCount(), mesh.triangleCount());
        QCOMPARE(copy.vertexCount(), mesh.vertexCount());
    }

    void sheetTopology_data() { addSampleRows(false); }
    void sheetTopology() {
        QFETCH(QString, name);
        const TriangleMesh mesh = build(name, false);
        const MeshTopology topology(mesh.triangles, mesh.vertexCount());
        QCOMPARE(topology.componentCount(), std::size_t(1));
        QCOMPARE(topology.nonManifoldEdgeCount(), std::size_t(0));
        QCOMPARE(topology.boundaryLoopCount(),
                 std::size_t(shapeOf(name.toStdString()).boundaryLoops));
        QVERIFY(topology.boundaryEdgeCount() > 0);
    }

    void solidIsClosedAndOutward_data() { addSampleRows(false); }
    void solidIsClosedAndOutward() {
        QFETCH(QString, name);
        const TriangleMesh sheet = build(name, false);
        const TriangleMesh solid = build(name, true);
        const MeshTopology topology(solid.triangles, solid.vertexCount());
        QCOMPARE(topology.boundaryEdgeCount(), std::size_t(0));
        QCOMPARE(topology.nonManifoldEdgeCount(), std::size_t(0));
        QCOMPARE(topology.componentCount(), std::size_t(1));
        // Closed, consistently oriented (no non-manifold edges) and positive volume: outward.
        const double volume = signedVolume(solid);
        const double expected = totalArea(sheet) * kThickness;
        QVERIFY2(std::abs(volume / expected - 1) < 0.03,
                 qPrintable(QString("volume %1, area × thickness %2").arg(volume).arg(expected)));
        // Layout: the sheet first, unchanged, then its offset skin vertex for vertex.
        QCOMPARE(solid.vertexCount(), 2 * sheet.vertexCount());
        for (std::size_t v = 0; v < sheet.vertexCount(); ++v)
            QVERIFY(solid.positions[v] == sheet.positions[v]);
        for (std::size_t f = 0; f < sheet.triangleCount(); ++f)
            QVERIFY(solid.triangles[f] == sheet.triangles[f]);
    }

    void areaMatchesAnalytic_data() { addSampleRows(false); }
    void areaMatchesAnalytic() {
        QFETCH(QString, name);
        const double area = totalArea(build(name, false));
        const double expected = shapeOf(name.toStdString()).area;
        QVERIFY2(std::abs(area / expected - 1) < 0.02,
                 qPrintable(QString("area %1 mm², analytic %2 mm²").arg(area).arg(expected)));
    }

    void paperFigures() {
        // §5.1: 10,194 triangles and 22,529 cm²; §5.3: 3,046 triangles and 13,644 cm².
        const TriangleMesh cylinder = samples::makeSample("cylinder-cutouts");
        const TriangleMesh octant = samples::makeSample("octant");
        QVERIFY(std::abs(cylinder.triangleCount() / 10194.0 - 1) < 0.05);
        QVERIFY(std::abs(octant.triangleCount() / 3046.0 - 1) < 0.05);
        QVERIFY(std::abs(totalArea(cylinder) / 22529e2 - 1) < 0.01);
        QVERIFY(std::abs(totalArea(octant) / 13644e2 - 1) < 0.01);
    }

    void boundingBoxes_data() { addSampleRows(true); }
    void boundingBoxes() {
        QFETCH(QString, name);
        QFETCH(bool, solid);
        const Shape& shape = shapeOf(name.toStdString());
        const Aabb sheetBox = geometry::boundingBox(build(name, false));
        QVERIFY(std::abs(sheetBox.min.z()) < 1e-9);
        for (int a = 0; a < 3; ++a) {
            QVERIFY2(std::abs(sheetBox.min[a] - shape.boxMin[a]) <= shape.boxTolerance,
                     qPrintable(QString("min[%1] = %2").arg(a).arg(sheetBox.min[a])));
            QVERIFY2(std::abs(sheetBox.max[a] - shape.boxMax[a]) <= shape.boxTolerance,
                     qPrintable(QString("max[%1] = %2").arg(a).arg(sheetBox.max[a])));
        }
        if (solid) {
            // The upper skin is the sheet; the offset skin reaches at most a thickness beyond.
            const Aabb box = geometry::boundingBox(build(name, true));
            for (int a = 0; a < 3; ++a) {
                QVERIFY(box.min[a] <= sheetBox.min[a] &&
                        box.min[a] >= sheetBox.min[a] - kThickness);
                QVERIFY(box.max[a] >= sheetBox.max[a] &&
                        box.max[a] <= sheetBox.max[a] + kThickness);
            }
        }
    }

    void verticesOnSurface_data() { addSampleRows(true); }
    void verticesOnSurface() {
        QFETCH(QString, name);
        QFETCH(bool, solid);
        const Shape& shape = shapeOf(name.toStdString());
        const TriangleMesh mesh = build(name, solid);
        const std::size_t skin = solid ? mesh.vertexCount() / 2 : mesh.vertexCount();
        for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
            const double offset = v < skin ? 0.0 : kThickness;
            const double residual = shape.residual(mesh.positions[v], offset);
            QVERIFY2(residual < 1e-9 * 1000,
                     qPrintable(QString("vertex %1 is %2 mm off").arg(v).arg(residual)));
        }
    }

    void normalsFaceInspectedSide_data() { addSampleRows(true); }
    void normalsFaceInspectedSide() {
        QFETCH(QString, name);
        QFETCH(bool, solid);
        const Shape& shape = shapeOf(name.toStdString());
        const TriangleMesh mesh = build(name, solid);
        const std::size_t skinFaces =
            solid ? build(name, false).triangleCount() : mesh.triangleCount();
        const std::size_t skins = solid ? 2 * skinFaces : skinFaces;
        for (std::size_t f = 0; f < skins; ++f) {
            // Upper skin faces the inspected side; the offset skin faces away from it.
            const double dot = faceNormal(mesh, f).dot(shape.normal(centroid(mesh, f)));
            QVERIFY2(f < skinFaces ? dot > 0.9 : dot < -0.9,
                     qPrintable(QString("face %1: %2").arg(f).arg(dot)));
        }
    }

    void sheetTrianglesWellShaped_data() { addSampleRows(false); }
    void sheetTrianglesWellShaped() {
        QFETCH(QString, name);
        const double angle = minAngleDegrees(build(name, false));
        QVERIFY2(angle > 20.0, qPrintable(QString("smallest angle %1°").arg(angle)));
    }

    void cutOutBordersAreExact() {
        const TriangleMesh mesh = samples::makeSample("cylinder-cutouts");
        const MeshTopology topology(mesh.triangles, mesh.vertexCount());
        const double axisZ = kCrown - kR;
        const double arc = kR * kArc;
        // Unrolled coordinates: s along the arc, y along the axis, both from the panel's corner.
        auto unroll = [&](const Vec3& p) {
            return Eigen::Vector2d(kR * (std::atan2(p.x(), p.z() - axisZ) + kArc / 2),
                                   p.y() + kLength / 2);
        };
        const Eigen::Vector2d rect(arc / 2, kLength / 3);
        const Eigen::Vector2d hole(arc / 2, 2 * kLength / 3);
        auto near = [](double a, double b) { return std::abs(a - b) < 1e-6; };
        double rectArea = 0, holeArea = 0, outerLength = 0;
        for (std::int32_t h = 0; h < static_cast<std::int32_t>(3 * mesh.triangleCount()); ++h) {
            if (topology.twin(h) != MeshTopology::kBoundary)
                continue;
            const Triangle& t = mesh.triangles[static_cast<std::size_t>(MeshTopology::face(h))];
            const Eigen::Vector2d a = unroll(mesh.positions[t[h % 3]]);
            const Eigen::Vector2d b = unroll(mesh.positions[t[(h + 1) % 3]]);
            auto onRect = [&](const Eigen::Vector2d& p) {
                const Eigen::Vector2d d = (p - rect).cwiseAbs();
                return (near(d.x(), 150) && d.y() <= 125 + 1e-6) ||
                       (near(d.y(), 125) && d.x() <= 150 + 1e-6);
            };
            auto onHole = [&](const Eigen::Vector2d& p) { return near((p - hole).norm(), 125); };
            auto onOuter = [&](const Eigen::Vector2d& p) {
                return near(p.x(), 0) || near(p.x(), arc) || near(p.y(), 0) || near(p.y(), kLength);
            };
            auto fan = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q,
                          const Eigen::Vector2d& c) {
                const Eigen::Vector2d u = p - c, v = q - c;
                return 0.5 * (u.x() * v.y() - u.y() * v.x());
            };
            if (onRect(a) && onRect(b))
                rectArea += fan(a, b, rect);
            else if (onHole(a) && onHole(b))
                holeArea += fan(a, b, hole);
            else if (onOuter(a) && onOuter(b))
                outerLength += (b - a).norm();
            else
                QFAIL(qPrintable(QString("boundary edge %1 lies on no border").arg(h)));
        }
        // Holes run clockwise around their centres (the sheet keeps them on its left).
        QVERIFY2(near(-rectArea, 300.0 * 250.0), qPrintable(QString::number(rectArea)));
        const double circle = kPi * 125 * 125;
        QVERIFY2(holeArea < 0 && std::abs(-holeArea / circle - 1) < 1e-3,
                 qPrintable(QString::number(holeArea)));
        QVERIFY2(std::abs(outerLength - 2 * (arc + kLength)) < 1e-6,
                 qPrintable(QString::number(outerLength)));
    }

    void noseConeTipIsOneVertex() {
        // The singular tip is a single vertex, for the sheet and (one below it) for the solid.
        for (bool solid : {false, true}) {
            const TriangleMesh mesh = build("nose-cone", solid);
            std::vector<std::int32_t> tips;
            for (std::size_t v = 0; v < mesh.vertexCount(); ++v)
                if (std::hypot(mesh.positions[v].x(), mesh.positions[v].y()) < 1e-9)
                    tips.push_back(static_cast<std::int32_t>(v));
            QCOMPARE(tips.size(), std::size_t(solid ? 2 : 1));
            QCOMPARE(mesh.positions[static_cast<std::size_t>(tips[0])].z(), kNoseL);
            const MeshTopology topology(mesh.triangles, mesh.vertexCount());
            QVERIFY(topology.vertexFaces(tips[0]).size() >= 3);
        }
    }

    void densityScalesTriangleCount_data() { addSampleRows(false); }
    void densityScalesTriangleCount() {
        QFETCH(QString, name);
        const double base = static_cast<double>(build(name, false).triangleCount());
        const double ten = static_cast<double>(build(name, false, 10.0).triangleCount());
        QVERIFY2(ten / base > 9.0 && ten / base < 11.0, qPrintable(QString::number(ten / base)));
        const TriangleMesh fine = build(name, true, 10.0);
        const MeshTopology topology(fine.triangles, fine.vertexCount());
        QCOMPARE(topology.boundaryEdgeCount(), std::size_t(0));
        QCOMPARE(topology.nonManifoldEdgeCount(), std::size_t(0));
    }

    void millionTriangles() {
        // The benchmarks' largest size, which must stay quick to build.
        checkDensity100("cylinder-cutouts");
    }

    void millionTrianglesEverySample() {
        if (!qEnvironmentVariableIsSet("GEOCOVER_SLOW_TESTS"))
            QSKIP("set GEOCOVER_SLOW_TESTS to check every sample at density 100");
        for (const auto& info : samples::sampleCatalog())
            checkDensity100(info.name);
    }

    void badOptionsAreInputErrors() {
        auto message = [](const char* name, samples::SampleOptions options) -> std::string {
            try {
                samples::makeSample(name, options);
            } catch (const InputError& e) {
                return e.what();
            }
            return {};
        };
        const std::string unknown = message("wing", {});
        QVERIFY(unknown.find("unknown sample 'wing'") != std::string::npos);
        QVERIFY(unknown.find("available: cylinder-cutouts") != std::string::npos);
        QVERIFY(unknown.find("flat-plate") != std::string::npos);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        for (double t : {-1.0, nan, 1e3, std::numeric_limits<double>::infinity()})
            QVERIFY(message("octant", {t, 1.0}).find("thickness") != std::string::npos);
        for (double d : {0.0, -1.0, nan, 1e6, 0.01})
            QVERIFY(message("octant", {0.0, d}).find("density") != std::string::npos);
        QVERIFY(message("octant", {0.0, 0.1}).empty());
    }

    void genericSolidifyClosesEverySheet_data() { addSampleRows(false); }
    void genericSolidifyClosesEverySheet() {
        QFETCH(QString, name);
        const TriangleMesh sheet = build(name, false);
        const TriangleMesh solid = samples::solidify(sheet, kThickness);
        const MeshTopology topology(solid.triangles, solid.vertexCount());
        QCOMPARE(topology.boundaryEdgeCount(), std::size_t(0));
        QCOMPARE(topology.nonManifoldEdgeCount(), std::size_t(0));
        QCOMPARE(topology.componentCount(), std::size_t(1));
        const double volume = signedVolume(solid);
        const double expected = totalArea(sheet) * kThickness;
        QVERIFY2(std::abs(volume / expected - 1) < 0.03, qPrintable(QString::number(volume)));
        TriangleMesh copy = solid;
        const CleanupReport report = cleanupMesh(copy);
        QCOMPARE(report.weldedVertices + report.removedTriangles() + report.flippedTriangles,
                 std::size_t(0));
    }

    void genericSolidifyRejectsBadInput() {
        const TriangleMesh sheet = samples::makeSample("cylinder-cutouts");
        for (double t : {0.0, -5.0, std::numeric_limits<double>::quiet_NaN()})
            QVERIFY_THROWS_EXCEPTION(InputError, samples::solidify(sheet, t));
        // Beyond the axis the offset skin turns inside out.
        QVERIFY_THROWS_EXCEPTION(InputError, samples::solidify(sheet, 1500.0));
        QVERIFY_THROWS_EXCEPTION(InputError, samples::solidify(TriangleMesh{}, 1.0));
        // Two triangles running the same way along a shared edge: not an oriented manifold.
        TriangleMesh twisted;
        twisted.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0)};
        twisted.triangles = {{0, 1, 2}, {1, 2, 3}};
        QVERIFY_THROWS_EXCEPTION(InputError, samples::solidify(twisted, 0.1));
    }
};

QTEST_APPLESS_MAIN(TestSamples)
#include "test_samples.moc"
