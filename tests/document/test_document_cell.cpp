// The robot cell in the Document and the .cppproj (format 1.2): one undo step per change, a
// round trip that keeps every field (and unknown ones), older files open without a cell, a
// damaged cell is one message naming the field with the document left as it was; and the robot
// jobs: reachability of the saved viewpoints against poses made by forward kinematics (so the
// answers are known), the result dropped when what it was computed on changes, Cancel, every
// failure one message, and a base placement that finds a base reaching every viewpoint.
#include "../support/library_robots.h"
#include "document/cell_reachability.h"
#include "document/document.h"
#include "geometry/error.h"
#include "robot/robot_library.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <cmath>

using namespace geocover;
using namespace geocover::document;

namespace {

constexpr double kDeg = M_PI / 180.0;

using TestRobots = testing::LibraryRobots;

RobotCell kr16Cell() {
    RobotCell cell;
    cell.robotId = QStringLiteral("kuka-kr16-2");
    return cell;
}

// A coarse placement search (400 mm squares) over yaws 80–100° in 10° steps: quick, and a base
// turned 90° is inside it.
RobotCell narrowYawCell() {
    RobotCell cell = kr16Cell();
    cell.placementStepMm = 400.0;
    cell.placementYawMinDeg = 80.0;
    cell.placementYawMaxDeg = 100.0;
    cell.placementYawStepDeg = 10.0;
    return cell;
}

RobotCell richCell() {
    RobotCell cell = kr16Cell();
    cell.solverId = QStringLiteral("kdl");
    cell.base = {-1100.5, 20.25, -300.0, 90.0, 0.5, -1.5};
    cell.mount = {0.0, 10.0, 150.0, 0.0, 0.0, 180.0};
    cell.allowRoll180 = false;
    cell.limitMarginDeg = 2.5;
    cell.wristSingularDeg = 7.0;
    cell.minManipulability = 0.05;
    cell.rollToleranceDeg = 4.0;
    cell.tiltToleranceDeg = 6.5;
    cell.standoffToleranceMm = 40.0;
    cell.placementStepMm = 150.0;
    cell.placementYawMinDeg = -45.0;
    cell.placementYawMaxDeg = 45.0;
    cell.placementYawStepDeg = 15.0;
    cell.placementZMinMm = -200.0;
    cell.placementZMaxMm = 900.0;
    cell.placementZStepMm = 300.0;
    CellSimulationSettings& sim = cell.simulation;
    sim.marginMm = 25.0;
    sim.withFloor = false;
    sim.floorZMm = -450.0;
    sim.cameraBoxMm = {80.0, 90.0, 120.0};
    sim.homeDeg = std::array<double, 6>{0.0, -80.0, 85.0, 0.0, 40.0, 10.0};
    sim.speedFactor = 0.5;
    sim.accelDegS2 = std::array<double, 6>{100.0, 90.0, 80.0, 200.0, 200.0, 300.0};
    sim.triggerS = 0.25;
    sim.watchMm = 150.0;
    sim.flipPenaltyS = 60.0;
    sim.measureEveryViewpoint = false;
    return cell;
}

robot::RobotModel kr16() {
    return robot::loadRobotModel(
        robot::findRobot("kuka-kr16-2", std::vector<std::string>{GEOCOVER_ROBOTS_DIR}));
}

/// A node whose viewpoint is the camera frame (the tool frame with a zero mount) `pose`.
planning::Node nodeAt(const planning::RigidTransform& pose, int i) {
    planning::Node n;
    n.index = {i, 0};
    n.position = pose.translation + 300.0 * pose.rotation.col(2);
    n.viewpoint.position = pose.translation;
    n.viewpoint.axis = pose.rotation.col(2);
    n.viewpoint.right = pose.rotation.col(0);
    n.viewpoint.up = -pose.rotation.col(1);
    n.active = false;
    n.leaf = true;
    return n;
}

/// Poses tool0 takes at mid-range joint vectors, with the base at `base` (world).
std::vector<planning::RigidTransform> reachablePoses(int count,
                                                     const planning::RigidTransform& base) {
    const robot::RobotModel model = kr16();
    std::vector<planning::RigidTransform> poses;
    for (int k = 0; k < count; ++k) {
        const double t = k / std::max(1.0, count - 1.0);
        const robot::JointVector q{(-30.0 + 60.0 * t) * kDeg, -80.0 * kDeg, 80.0 * kDeg,
                                   (10.0 - 20.0 * t) * kDeg,  45.0 * kDeg,  (30.0 * t) * kDeg};
        poses.push_back(base * robot::forwardKinematics(model, q));
    }
    return poses;
}

SavedSet setOf(const std::vector<planning::RigidTransform>& poses, const QString& name) {
    auto nodes = std::make_shared<SetNodes>();
    for (std::size_t k = 0; k < poses.size(); ++k)
        nodes->nodes.push_back(nodeAt(poses[k], static_cast<int>(k)));
    SavedSet set;
    set.name = name;
    set.origin.criterionId = QStringLiteral("direct");
    set.nodes = std::move(nodes);
    set.stats.nodes = poses.size();
    return set;
}

/// Far beyond the KR 16's reach (1.6 m) from a base at the origin.
std::vector<planning::RigidTransform> farPoses(int count) {
    std::vector<planning::RigidTransform> poses(static_cast<std::size_t>(count));
    for (int k = 0; k < count; ++k)
        poses[static_cast<std::size_t>(k)].translation = geometry::Vec3(5000.0 + 100.0 * k, 0, 0);
    return poses;
}

QJsonObject readJson(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? QJsonDocument::fromJson(file.readAll()).object()
                                          : QJsonObject{};
}

void writeJson(const QString& path, const QJsonObject& json) {
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
    file.write(QJsonDocument(json).toJson());
}

QByteArray canonical(const Document& d) {
    return QJsonDocument(d.toJson({false})).toJson(QJsonDocument::Compact);
}

} // namespace

class TestDocumentCell : public QObject {
    Q_OBJECT

private slots:
    void cellRoundTripsInFormat12();
    void userUrdfFileRoundTrips();
    void unknownCellFieldsAreKept();
    void setCellIsOneUndoStep();
    void badCellIsRefusedBeforeAnyChange_data();
    void badCellIsRefusedBeforeAnyChange();
    void olderFileOpensWithoutCell();
    void cellWithoutTheNewerFieldsHasTheirDefaults();
    void damagedCellIsOneMessage_data();
    void damagedCellIsOneMessage();

    void reachabilityMatchesForwardKinematics();
    void reachabilityIsDroppedWhenItsInputsChange();
    void robotJobCancels();
    void robotJobFailuresAreMessages();
    void placementFindsABaseReachingEveryViewpoint();
    void placementStaysInTheCellsYawRange();
    void placementSearchesTheCellsHeights();
    void toleranceReachesANearerViewpointWithinTheDepthBand();
};

void TestDocumentCell::cellRoundTripsInFormat12() {
    QTemporaryDir dir;
    const QString path = dir.filePath("cell.cppproj");
    Document d;
    d.setCell(richCell());
    d.save(path);
    const QJsonObject json = readJson(path);
    QCOMPARE(json["version"]["minor"].toInt(), 2);
    QCOMPARE(json["cell"]["robot"].toString(), QStringLiteral("kuka-kr16-2"));
    QCOMPARE(json["cell"]["base"]["x"].toDouble(), -1100.5);
    QCOMPARE(json["cell"]["mount"]["c"].toDouble(), 180.0);
    QVERIFY(!json["cell"].toObject().contains("robot_file"));
    QCOMPARE(json["cell"]["tolerance"]["tilt_deg"].toDouble(), 6.5);
    QCOMPARE(json["cell"]["tolerance"]["standoff_mm"].toDouble(), 40.0);
    QCOMPARE(json["cell"]["placement_search"]["yaw_min_deg"].toDouble(), -45.0);
    QCOMPARE(json["cell"]["placement_search"]["step_mm"].toDouble(), 150.0);
    QCOMPARE(json["cell"]["simulation"]["speed_factor"].toDouble(), 0.5);
    QCOMPARE(json["cell"]["simulation"]["home_deg"][2].toDouble(), 85.0);
    QCOMPARE(json["cell"]["simulation"]["floor"].toBool(), false);

    Document loaded;
    loaded.load(path);
    QVERIFY(loaded.cell().has_value());
    QVERIFY(*loaded.cell() == richCell());
    QCOMPARE(canonical(loaded), canonical(d));
    // No cell, no "cell": a project without a robot looks as before.
    d.setCell(std::nullopt);
    d.save(path);
    QVERIFY(!readJson(path).contains("cell"));
}

void TestDocumentCell::userUrdfFileRoundTrips() {
    QTemporaryDir dir;
    const QString path = dir.filePath("file.cppproj");
    RobotCell cell = kr16Cell();
    cell.robotId.clear();
    cell.robotFile = QStringLiteral("/home/me/robots/my arm.urdf");
    Document d;
    d.setCell(cell);
    d.save(path);
    const QJsonObject json = readJson(path);
    QCOMPARE(json["cell"]["robot_file"].toString(), cell.robotFile);
    QVERIFY(!json["cell"].toObject().contains("robot"));
    Document loaded;
    loaded.load(path);
    QVERIFY(*loaded.cell() == cell);
    QCOMPARE(loaded.cell()->robotName(), QStringLiteral("my arm.urdf"));
}

void TestDocumentCell::unknownCellFieldsAreKept() {
    QTemporaryDir dir;
    const QString path = dir.filePath("newer.cppproj");
    Document d;
    d.setCell(kr16Cell());
    d.save(path);
    QJsonObject json = readJson(path);
    QJsonObject cell = json["cell"].toObject();
    cell["pedestal_mm"] = 450;
    QJsonObject thresholds = cell["thresholds"].toObject();
    thresholds["clearance_mm"] = 20;
    cell["thresholds"] = thresholds;
    QJsonObject tolerance = cell["tolerance"].toObject();
    tolerance["yaw_deg"] = 3;
    cell["tolerance"] = tolerance;
    json["cell"] = cell;
    json["version"] = QJsonObject{{"major", 1}, {"minor", 9}};
    writeJson(path, json);
    Document loaded;
    loaded.load(path);
    const QString out = dir.filePath("out.cppproj");
    loaded.save(out);
    const QJsonObject written = readJson(out);
    QCOMPARE(written["cell"]["pedestal_mm"].toInt(), 450);
    QCOMPARE(written["cell"]["thresholds"]["clearance_mm"].toInt(), 20);
    QCOMPARE(written["cell"]["tolerance"]["yaw_deg"].toInt(), 3);
    QCOMPARE(written["cell"]["tolerance"]["roll_deg"].toDouble(), 0.0);
    QCOMPARE(written["cell"]["robot"].toString(), QStringLiteral("kuka-kr16-2"));
}

void TestDocumentCell::setCellIsOneUndoStep() {
    Document d;
    const QByteArray before = canonical(d);
    QSignalSpy changed(&d, &Document::cellChanged);
    d.setCell(richCell());
    QCOMPARE(d.undoStack()->count(), 1);
    QCOMPARE(changed.count(), 1);
    d.setCell(richCell()); // the cell already: nothing
    QCOMPARE(d.undoStack()->count(), 1);
    const QByteArray with = canonical(d);

    RobotCell moved = richCell();
    moved.base[0] += 250.0;
    d.setCell(moved);
    QCOMPARE(d.undoStack()->count(), 2);
    d.undoStack()->undo();
    QCOMPARE(canonical(d), with);
    d.undoStack()->undo();
    QCOMPARE(canonical(d), before);
    QVERIFY(!d.cell().has_value());
    QCOMPARE(changed.count(), 4);
    d.undoStack()->redo();
    d.undoStack()->redo();
    QVERIFY(*d.cell() == moved);
}

void TestDocumentCell::badCellIsRefusedBeforeAnyChange_data() {
    QTest::addColumn<int>("field");
    QTest::addColumn<QString>("expected");
    QTest::newRow("no robot") << 0 << QString("robot: give either");
    QTest::newRow("id and file") << 1 << QString("robot: give either");
    QTest::newRow("base not finite") << 2 << QString("base: not a finite number");
    QTest::newRow("mount not finite") << 3 << QString("mount: not a finite number");
    QTest::newRow("limit margin") << 4 << QString("limit margin");
    QTest::newRow("manipulability") << 5 << QString("minimum manipulability");
    QTest::newRow("tilt tolerance") << 6 << QString("tilt tolerance");
    QTest::newRow("placement step") << 7 << QString("placement step");
    QTest::newRow("yaw range") << 8 << QString("placement yaw range");
    QTest::newRow("height range") << 9 << QString("placement height range");
}

void TestDocumentCell::badCellIsRefusedBeforeAnyChange() {
    QFETCH(int, field);
    QFETCH(QString, expected);
    RobotCell cell = kr16Cell();
    switch (field) {
    case 0:
        cell.robotId.clear();
        break;
    case 1:
        cell.robotFile = QStringLiteral("/x.urdf");
        break;
    case 2:
        cell.base[1] = NAN;
        break;
    case 3:
        cell.mount[5] = INFINITY;
        break;
    case 4:
        cell.limitMarginDeg = 120.0;
        break;
    case 6:
        cell.tiltToleranceDeg = 60.0;
        break;
    case 7:
        cell.placementStepMm = 5.0;
        break;
    case 8:
        cell.placementYawMinDeg = 90.0;
        cell.placementYawMaxDeg = 10.0;
        break;
    case 9:
        cell.placementZMinMm = 500.0;
        cell.placementZMaxMm = 100.0;
        cell.placementZStepMm = 100.0;
        break;
    default:
        cell.minManipulability = -0.1;
        break;
    }
    Document d;
    try {
        d.setCell(cell);
        QFAIL("accepted a bad cell");
    } catch (const InputError& e) {
        QVERIFY2(QString::fromUtf8(e.what()).contains(expected), e.what());
    }
    QCOMPARE(d.undoStack()->count(), 0);
    QVERIFY(!d.cell().has_value());
}

void TestDocumentCell::olderFileOpensWithoutCell() {
    QTemporaryDir dir;
    const QString path = dir.filePath("old.cppproj");
    Document d;
    d.save(path);
    QJsonObject json = readJson(path);
    json["version"] = QJsonObject{{"major", 1}, {"minor", 1}};
    writeJson(path, json);
    Document loaded;
    loaded.setCell(kr16Cell());
    loaded.load(path);
    QVERIFY(!loaded.cell().has_value());
}

// A cell as format 1.2 first wrote it, before the tolerances and the placement search's fields.
void TestDocumentCell::cellWithoutTheNewerFieldsHasTheirDefaults() {
    QTemporaryDir dir;
    const QString path = dir.filePath("first12.cppproj");
    Document d;
    d.setCell(richCell());
    d.save(path);
    QJsonObject json = readJson(path);
    QJsonObject cell = json["cell"].toObject();
    cell.remove("tolerance");
    cell.remove("placement_search");
    cell.remove("simulation");
    json["cell"] = cell;
    writeJson(path, json);
    Document loaded;
    loaded.load(path);
    RobotCell expected = richCell();
    const RobotCell defaults;
    expected.rollToleranceDeg = expected.tiltToleranceDeg = expected.standoffToleranceMm = 0.0;
    expected.placementStepMm = defaults.placementStepMm;
    expected.placementYawMinDeg = defaults.placementYawMinDeg;
    expected.placementYawMaxDeg = defaults.placementYawMaxDeg;
    expected.placementYawStepDeg = defaults.placementYawStepDeg;
    expected.placementZMinMm = defaults.placementZMinMm;
    expected.placementZMaxMm = defaults.placementZMaxMm;
    expected.placementZStepMm = defaults.placementZStepMm;
    expected.simulation = {};
    QVERIFY(!expected.searchesHeight());
    QVERIFY(*loaded.cell() == expected);
    QCOMPARE(loaded.cell()->reachOptions().tolerance, robot::ViewpointTolerance{});
}

void TestDocumentCell::damagedCellIsOneMessage_data() {
    QTest::addColumn<QString>("key");
    QTest::addColumn<QJsonValue>("value");
    QTest::addColumn<QString>("expected");
    QTest::newRow("cell not an object")
        << QString() << QJsonValue(3) << QString("cell: expected an object");
    QTest::newRow("no robot") << QString("robot") << QJsonValue()
                              << QString("cell: expected one of");
    QTest::newRow("empty robot") << QString("robot") << QJsonValue("")
                                 << QString("cell.robot: empty robot id");
    QTest::newRow("base x") << QString("base") << QJsonValue(QJsonObject{{"x", 1}})
                            << QString("cell.base.y: missing");
    QTest::newRow("base text") << QString("base") << QJsonValue("0,0,0")
                               << QString("cell.base: expected an object");
    QTest::newRow("roll") << QString("roll_180") << QJsonValue(1) << QString("cell.roll_180");
    QTest::newRow("thresholds") << QString("thresholds")
                                << QJsonValue(QJsonObject{{"limit_margin_deg", 1},
                                                          {"wrist_singular_deg", 5},
                                                          {"min_manipulability", 2}})
                                << "cell.thresholds.min_manipulability";
    QTest::newRow("solver") << QString("solver") << QJsonValue(7) << QString("cell.solver");
    QTest::newRow("tolerance") << QString("tolerance") << QJsonValue(QJsonObject{{"tilt_deg", 60}})
                               << QString("cell.tolerance.tilt_deg");
    QTest::newRow("yaw range") << QString("placement_search")
                               << QJsonValue(QJsonObject{{"yaw_min_deg", 90}, {"yaw_max_deg", 0}})
                               << QString("cell.placement_search: expected yaw_min_deg");
    QTest::newRow("height range") << QString("placement_search")
                                  << QJsonValue(QJsonObject{
                                         {"z_min_mm", 900}, {"z_max_mm", 0}, {"z_step_mm", 100}})
                                  << QString("cell.placement_search: expected z_min_mm");
    QTest::newRow("speed") << QString("simulation") << QJsonValue(QJsonObject{{"speed_factor", 0}})
                           << QString("cell.simulation.speed_factor");
    QTest::newRow("camera box") << QString("simulation")
                                << QJsonValue(QJsonObject{{"camera_box_mm", QJsonArray{1, 2}}})
                                << QString("cell.simulation.camera_box_mm: expected 3 numbers");
    QTest::newRow("home") << QString("simulation")
                          << QJsonValue(QJsonObject{{"home_deg", QJsonArray{0, 0, 0, 0, 0, "x"}}})
                          << QString("cell.simulation.home_deg[5]");
    QTest::newRow("margin") << QString("simulation") << QJsonValue(QJsonObject{{"margin_mm", -1}})
                            << QString("cell.simulation.margin_mm");
    QTest::newRow("height step") << QString("placement_search")
                                 << QJsonValue(QJsonObject{{"z_step_mm", -5}})
                                 << QString("cell.placement_search.z_step_mm");
}

void TestDocumentCell::damagedCellIsOneMessage() {
    QFETCH(QString, key);
    QFETCH(QJsonValue, value);
    QFETCH(QString, expected);
    QTemporaryDir dir;
    const QString path = dir.filePath("damaged.cppproj");
    Document d;
    d.setCell(kr16Cell());
    d.save(path);
    QJsonObject json = readJson(path);
    if (key.isEmpty()) {
        json["cell"] = value;
    } else {
        QJsonObject cell = json["cell"].toObject();
        if (value.isNull())
            cell.remove(key);
        else
            cell[key] = value;
        json["cell"] = cell;
    }
    writeJson(path, json);

    Document loaded;
    loaded.setCell(richCell());
    loaded.undoStack()->clear();
    const QByteArray before = canonical(loaded);
    try {
        loaded.load(path);
        QFAIL("loaded a damaged cell");
    } catch (const InputError& e) {
        const QString message = QString::fromUtf8(e.what());
        QVERIFY2(message.contains(expected), e.what());
        QVERIFY2(message.startsWith(path), e.what());
        QVERIFY(!message.contains('\n'));
    }
    QCOMPARE(canonical(loaded), before); // nothing half-read
}

void TestDocumentCell::reachabilityMatchesForwardKinematics() {
    TestRobots robots;
    Document d;
    d.setRobotProvider(&robots);
    const auto poses = reachablePoses(10, {});
    const SetId near = d.addSet(setOf(poses, "near"));
    const SetId far = d.addSet(setOf(farPoses(4), "far"));
    d.setCell(kr16Cell());
    QSignalSpy finished(&d, &Document::robotJobFinished);
    QSignalSpy changed(&d, &Document::reachabilityChanged);
    d.requestReachability();
    QVERIFY(d.isRobotJobRunning());
    QVERIFY(d.waitForRobotJob(60000));
    QCOMPARE(finished.count(), 1);
    QCOMPARE(finished.at(0).at(0).toBool(), true);
    QCOMPARE(finished.at(0).at(1).toString(), QStringLiteral("10 of 14 viewpoints reachable"));
    QCOMPARE(changed.count(), 1);

    const auto reach = d.reachability();
    QVERIFY(reach);
    QCOMPARE(reach->total(), 14);
    QCOMPARE(reach->reachable(), 10);
    QCOMPARE(reach->counts[static_cast<int>(robot::ReachStatus::OutOfReach)], 4);
    for (std::size_t k = 0; k < poses.size(); ++k) {
        const robot::ViewpointReach* r = reach->find(near, k);
        QVERIFY(r && r->reachable());
        // The camera frame reached is the pose asked for (roll 0 or 180° about its axis).
        QVERIFY((r->tool.translation - poses[k].translation).norm() < 1e-6);
        QVERIFY((r->tool.rotation.col(2) - poses[k].rotation.col(2)).norm() < 1e-9);
        QVERIFY(std::abs(std::abs(r->tool.rotation.col(0).dot(poses[k].rotation.col(0))) - 1.0) <
                1e-9);
    }
    QCOMPARE(reach->find(far, 0)->status, robot::ReachStatus::OutOfReach);
    QVERIFY(reach->find(far, 4) == nullptr);
    QVERIFY(reach->find(SetId{999}, 0) == nullptr);
}

void TestDocumentCell::reachabilityIsDroppedWhenItsInputsChange() {
    TestRobots robots;
    Document d;
    d.setRobotProvider(&robots);
    const SetId near = d.addSet(setOf(reachablePoses(4, {}), "near"));
    const SetId other = d.addSet(setOf(reachablePoses(2, {}), "other"));
    d.setCell(kr16Cell());
    const auto check = [&] {
        d.requestReachability();
        QVERIFY(d.waitForRobotJob(60000));
        QVERIFY(d.reachability());
    };
    check();
    // Renaming, recolouring or hiding keeps the nodes: the answers stand.
    d.renameSet(near, QStringLiteral("renamed"));
    d.setSetVisible(near, false);
    QVERIFY(d.reachability());

    QSignalSpy changed(&d, &Document::reachabilityChanged);
    RobotCell moved = kr16Cell();
    moved.base[0] = 100.0;
    d.setCell(moved);
    QVERIFY(!d.reachability());
    QCOMPARE(changed.count(), 1);
    check();
    // How the program is simulated is not what the robot reaches: the answers stand.
    RobotCell slower = moved;
    slower.simulation.speedFactor = 0.5;
    slower.simulation.marginMm = 30.0;
    d.setCell(slower);
    QVERIFY(d.reachability());
    QCOMPARE(changed.count(), 2);
    d.deleteSet(other);
    QVERIFY(!d.reachability());
    check();
    d.addSet(setOf(reachablePoses(1, {}), "new"));
    QVERIFY(!d.reachability());
    check();
    d.undoStack()->undo(); // the added set goes again: still other viewpoints than checked
    QVERIFY(!d.reachability());
    check();
    // The camera's d0 is the tilt tolerance's pivot and bounds the stand-off: answers of
    // another camera are not these.
    planning::CameraModel camera = d.camera();
    camera.standoffMm += 50.0;
    d.setCamera(camera);
    QVERIFY(!d.reachability());
}

void TestDocumentCell::robotJobCancels() {
    TestRobots robots;
    Document d;
    d.setRobotProvider(&robots);
    d.addSet(setOf(reachablePoses(20, {}), "near"));
    d.setCell(kr16Cell());
    QSignalSpy finished(&d, &Document::robotJobFinished);
    const int steps = d.undoStack()->count();
    d.requestRobotPlacement(20.0, 5.0); // thousands of candidates: still running when cancelled
    d.cancelRobotJob();
    QVERIFY(!d.isRobotJobRunning());
    QCOMPARE(finished.count(), 1);
    QCOMPARE(finished.at(0).at(0).toBool(), false);
    QCOMPARE(finished.at(0).at(1).toString(), QStringLiteral("cancelled"));
    QVERIFY(!d.reachability());
    QVERIFY(!d.baseMap());
    QTest::qWait(50);
    QCOMPARE(d.undoStack()->count(), steps); // the placement never landed

    // A change to the cell stops a running check with the reason.
    d.requestReachability();
    RobotCell moved = kr16Cell();
    moved.base[1] = 10.0;
    d.setCell(moved);
    QVERIFY(!d.isRobotJobRunning());
    QCOMPARE(finished.last().at(1).toString(), QStringLiteral("the robot cell changed"));
    QTest::qWait(50); // a late delivery of the stopped job changes nothing
    QVERIFY(!d.reachability());

    // So does a change to the mount for a running placement: its base never lands.
    d.requestRobotPlacement(20.0, 5.0);
    RobotCell mounted = moved;
    mounted.mount[2] = 120.0;
    d.setCell(mounted);
    QVERIFY(!d.isRobotJobRunning());
    QCOMPARE(finished.last().at(1).toString(), QStringLiteral("the robot cell changed"));
    QVERIFY(d.waitForRobotJob(60000));
    QTest::qWait(50);
    QVERIFY(*d.cell() == mounted);
    QVERIFY(!d.reachability());
    QVERIFY(!d.baseMap());
}

void TestDocumentCell::robotJobFailuresAreMessages() {
    TestRobots robots;
    Document d;
    const auto expectError = [&](const auto& call, const char* expected) {
        try {
            call();
            QFAIL("no error");
        } catch (const InputError& e) {
            QVERIFY2(QString::fromUtf8(e.what()).contains(QLatin1String(expected)), e.what());
        }
        QVERIFY(!d.isRobotJobRunning());
    };
    expectError([&] { d.requestReachability(); }, "reachability: choose a robot first");
    d.setCell(kr16Cell());
    expectError([&] { d.requestReachability(); }, "no robots are available");
    d.setRobotProvider(&robots);
    expectError([&] { d.requestReachability(); }, "there are no saved viewpoints");
    d.addSet(setOf(reachablePoses(2, {}), "near"));
    RobotCell unknown = kr16Cell();
    unknown.robotId = QStringLiteral("no-such-robot");
    d.setCell(unknown);
    expectError([&] { d.requestReachability(); }, "no-such-robot");
    RobotCell broken = kr16Cell();
    broken.robotId.clear();
    broken.robotFile = QStringLiteral("/nonexistent/arm.urdf");
    d.setCell(broken);
    expectError([&] { d.requestRobotPlacement(); }, "/nonexistent/arm.urdf");
    d.setCell(kr16Cell());
    expectError([&] { d.requestRobotPlacement(5.0, 30.0); }, "at least 10 mm");
}

void TestDocumentCell::placementFindsABaseReachingEveryViewpoint() {
    TestRobots robots;
    Document d;
    d.setRobotProvider(&robots);
    // Poses the robot takes with its base at (3000, 0, 0), turned 90°: from the origin, where
    // the cell's base stands, all are far out of reach.
    const planning::RigidTransform trueBase =
        frameFromXyzAbc(XyzAbc{3000.0, 0.0, 0.0, 90.0, 0.0, 0.0});
    d.addSet(setOf(reachablePoses(12, trueBase), "far"));
    d.setCell(kr16Cell());
    d.requestReachability();
    QVERIFY(d.waitForRobotJob(60000));
    QCOMPARE(d.reachability()->reachable(), 0);

    QSignalSpy progress(&d, &Document::robotJobProgress);
    QSignalSpy finished(&d, &Document::robotJobFinished);
    const int steps = d.undoStack()->count();
    d.requestRobotPlacement();
    QVERIFY(finished.wait(120000)); // through the event loop, so progress arrives on the way
    QCOMPARE(finished.count(), 1);
    QVERIFY2(finished.at(0).at(0).toBool(), qPrintable(finished.at(0).at(1).toString()));
    QVERIFY(progress.count() > 0);
    QCOMPARE(d.undoStack()->count(), steps + 1);
    QCOMPARE(d.undoStack()->text(steps), QStringLiteral("Place robot automatically"));
    const RobotCell placed = *d.cell();
    QVERIFY(std::hypot(placed.base[0] - 3000.0, placed.base[1]) < 1700.0);
    QCOMPARE(placed.base[2], 0.0);
    QVERIFY(d.reachability());
    QCOMPARE(d.reachability()->reachable(), 12);
    QVERIFY(d.reachability()->cell == placed);

    const auto map = d.baseMap();
    QVERIFY(map);
    QCOMPARE(map->viewpoints, 12);
    QVERIFY(map->cells.size() > 100);
    double best = 0.0;
    for (const BaseMap::Cell& c : map->cells) {
        QVERIFY(c.fraction >= 0.0 && c.fraction <= 1.0);
        best = std::max(best, c.fraction);
    }
    QVERIFY(best > 0.5);
    // Another simulation setting keeps the answers and the map; a later base move still keeps
    // the map.
    RobotCell triggered = placed;
    triggered.simulation.triggerS = 0.5;
    d.setCell(triggered);
    QVERIFY(d.reachability() && d.baseMap() == map);
    triggered.base[0] += 50.0;
    d.setCell(triggered);
    QVERIFY(!d.reachability());
    QVERIFY(d.baseMap() == map);
    d.undoStack()->undo();
    d.undoStack()->undo();
    QVERIFY(*d.cell() == placed);
    // Undo puts the base back; the map (independent of the base) stays, the answers go.
    d.undoStack()->undo();
    QCOMPARE(d.cell()->base[0], 0.0);
    QVERIFY(!d.reachability());
    QVERIFY(d.baseMap());
    // Another mount makes it the map of another cell.
    RobotCell mounted = *d.cell();
    mounted.mount[2] = 100.0;
    d.setCell(mounted);
    QVERIFY(!d.baseMap());
}

void TestDocumentCell::placementStaysInTheCellsYawRange() {
    TestRobots robots;
    Document d;
    d.setRobotProvider(&robots);
    const planning::RigidTransform trueBase =
        frameFromXyzAbc(XyzAbc{3000.0, 0.0, 0.0, 90.0, 0.0, 0.0});
    d.addSet(setOf(reachablePoses(12, trueBase), "far"));
    RobotCell cell = narrowYawCell();
    d.setCell(cell);
    d.requestRobotPlacement(); // the cell's step and yaws
    QVERIFY(d.waitForRobotJob(120000));
    const RobotCell placed = *d.cell();
    QVERIFY2(placed.base[3] >= 80.0 - 1e-9 && placed.base[3] <= 100.0 + 1e-9,
             qPrintable(QString::number(placed.base[3])));
    QCOMPARE(d.reachability()->reachable(), 12);
    QCOMPARE(d.baseMap()->step, 400.0);
}

// Poses the robot takes from a 2400 mm pedestal: the cell's height range (0 to 2400 mm in
// 400 mm steps) finds a base that reaches them all, its z within the range, and the map's cells
// carry their best height.
void TestDocumentCell::placementSearchesTheCellsHeights() {
    TestRobots robots;
    Document d;
    d.setRobotProvider(&robots);
    const planning::RigidTransform trueBase =
        frameFromXyzAbc(XyzAbc{3000.0, 0.0, 2400.0, 90.0, 0.0, 0.0});
    d.addSet(setOf(reachablePoses(12, trueBase), "high"));
    RobotCell cell = narrowYawCell();
    d.setCell(cell);
    d.requestRobotPlacement();
    QVERIFY(d.waitForRobotJob(120000));
    QCOMPARE(d.reachability()->reachable(), 0); // at the floor: none
    cell.placementZMinMm = 0.0;
    cell.placementZMaxMm = 2400.0;
    cell.placementZStepMm = 400.0;
    d.setCell(cell);
    d.requestRobotPlacement();
    QVERIFY(d.waitForRobotJob(120000));
    const RobotCell placed = *d.cell();
    QVERIFY2(placed.base[2] > 0.0 && placed.base[2] <= 2400.0,
             qPrintable(QString::number(placed.base[2])));
    QCOMPARE(d.reachability()->reachable(), 12);
    bool raised = false;
    for (const BaseMap::Cell& c : d.baseMap()->cells) {
        QVERIFY(c.z >= 0.0 && c.z <= 2400.0);
        raised = raised || (c.fraction == 1.0 && c.z > 0.0);
    }
    QVERIFY(raised);
}

// The camera's d0 (300 mm) gives the depth band (± 75 mm): with A2 and A3 held within 1° of a
// pose, a viewpoint 50 mm nearer the surface than the arm holds the camera there is out of the
// limits as planned, reachable with a 50 mm stand-off tolerance (which the answer reports), and
// not with 100 mm on a camera whose depth band is only ± 25 mm (d0 100 mm).
void TestDocumentCell::toleranceReachesANearerViewpointWithinTheDepthBand() {
    const robot::JointVector q{10 * kDeg, -80 * kDeg, 100 * kDeg, 20 * kDeg, 50 * kDeg, 30 * kDeg};
    QTemporaryDir dir;
    const QString urdf = dir.filePath("tight.urdf");
    {
        QFile in(QStringLiteral(GEOCOVER_ROBOTS_DIR "/kuka-kr16-2.urdf"));
        QVERIFY(in.open(QIODevice::ReadOnly));
        QString text = QString::fromUtf8(in.readAll());
        const auto tighten = [&](const QString& lower, const QString& upper, double at) {
            const QString old = QStringLiteral("lower=\"%1\" upper=\"%2\"").arg(lower, upper);
            QVERIFY(text.contains(old));
            text.replace(old, QStringLiteral("lower=\"%1\" upper=\"%2\"")
                                  .arg(at - kDeg, 0, 'g', 17)
                                  .arg(at + kDeg, 0, 'g', 17));
        };
        tighten("-2.705260340591211", "0.6108652381980153", q[1]);
        tighten("-2.2689280275926285", "2.6878070480712677", q[2]);
        QFile out(urdf);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(text.toUtf8());
    }
    const robot::RobotModel model = robot::loadRobotModel(urdf.toStdString());
    QVERIFY(std::abs(model.joints[1].limits.upper - (q[1] + kDeg)) < 1e-12);
    planning::RigidTransform planned = robot::forwardKinematics(model, q);
    planned.translation += 50.0 * planned.rotation.col(2);

    TestRobots robots;
    Document d;
    d.setRobotProvider(&robots);
    const SetId set = d.addSet(setOf({planned}, "near"));
    RobotCell cell;
    cell.robotFile = urdf;
    cell.limitMarginDeg = 0.0;
    d.setCell(cell);
    d.requestReachability();
    QVERIFY(d.waitForRobotJob(60000));
    QCOMPARE(d.reachability()->find(set, 0)->status, robot::ReachStatus::JointLimits);

    cell.standoffToleranceMm = 50.0;
    d.setCell(cell);
    d.requestReachability();
    QVERIFY(d.waitForRobotJob(60000));
    const robot::ViewpointReach* r = d.reachability()->find(set, 0);
    QVERIFY(r && r->reachable());
    QCOMPARE(r->offset.standoffMm, 50.0);

    planning::CameraModel camera = d.camera();
    camera.standoffMm = 100.0;
    d.setCamera(camera);
    cell.standoffToleranceMm = 100.0;
    d.setCell(cell);
    d.requestReachability();
    QVERIFY(d.waitForRobotJob(60000));
    QCOMPARE(d.reachability()->find(set, 0)->status, robot::ReachStatus::JointLimits);
}

QTEST_GUILESS_MAIN(TestDocumentCell)
#include "test_document_cell.moc"
