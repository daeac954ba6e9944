// The post-processor plugins (KUKA KRL, ABB RAPID, G-code), loaded as the programs load them:
// every program is parsed back by a reader of the tests' own and every pose compared with the
// travel path to 0.01 mm and 0.01°; small plans are compared with golden files.

#include "geometry/error.h"
#include "post_test_support.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <algorithm>

using namespace geocover;
using namespace geocover::testing;

namespace {

const QStringList kWobj{"wobj_x=1500", "wobj_y=-200", "wobj_z=300", "wobj_a=30", "wobj_c=5"};
const QStringList kTool{"tool_z=180", "tool_b=-90", "tool_x=12.5"};

template <class F> QString inputError(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

QString withoutSuffix(const QString& name) {
    return name.section(QLatin1Char('.'), 0, 0);
}

/// All modules of a KRL program, the main one first.
std::vector<Program> readKrlFiles(const std::vector<pluginapi::PostFile>& files) {
    std::vector<Program> programs;
    for (const pluginapi::PostFile& src : files) {
        if (!src.name.endsWith(QStringLiteral(".src")))
            continue;
        const QString dat = withoutSuffix(src.name) + QStringLiteral(".dat");
        const pluginapi::PostFile* d = fileNamed(files, dat);
        if (!d)
            throw ReadError(("no " + dat + " beside " + src.name).toStdString());
        programs.push_back(readKrl(src.content, d->content, src.name, dat));
    }
    return programs;
}

std::vector<Step> krlSteps(const std::vector<Program>& p) {
    return flatten(p.front(), {p.begin() + 1, p.end()}, [](const QString& t) { return t; });
}

std::vector<Step> rapidSteps(const std::vector<pluginapi::PostFile>& files,
                             std::vector<Program>* read = nullptr) {
    std::vector<Program> p;
    for (const pluginapi::PostFile& f : files)
        p.push_back(readRapid(f.content, f.name));
    if (read)
        *read = p;
    return flatten(p.front(), {p.begin() + 1, p.end()},
                   [](const QString& t) { return t.startsWith("run_") ? t.mid(4) : t; });
}

std::vector<Step> gcodeSteps(const std::vector<pluginapi::PostFile>& files, const Machine& m) {
    std::vector<Program> p;
    for (const pluginapi::PostFile& f : files)
        p.push_back(readGcode(f.content, f.name, m));
    return flatten(p.front(), {p.begin() + 1, p.end()}, [](const QString& t) { return t; });
}

std::vector<Step> movesOf(const std::vector<Step>& steps) {
    std::vector<Step> moves;
    for (const Step& s : steps)
        if (s.kind == Step::Kind::Move)
            moves.push_back(s);
    return moves;
}

Machine machineFor(const QString& layout, double pivot) {
    Machine m;
    m.layout = layout;
    m.pivotMm = pivot;
    m.wobjOrigin = Vec(1500, -200, 300);
    m.wobjRotation = zyxRotation(30, 0, 5);
    return m;
}

} // namespace

class TestPostProcessors : public QObject {
    Q_OBJECT

    host::PluginManager m_plugins{QStringList{kPluginDir}};
    const planning::TravelPath m_large = largePath();
    const QStringList m_sets{"upper skin", "flange (rear)"};

    std::vector<pluginapi::PostFile> run(const char* id, const planning::TravelPath& path,
                                         QStringList params, const QString& file) {
        return generate(m_plugins, id, path, params, file, m_sets);
    }

    /// A joint target for every waypoint with distinct S, T and confdata, as a robot cell's
    /// sequencing would hand them over.
    static std::vector<pluginapi::PostJointTarget> jointTargets(const planning::TravelPath& path) {
        std::vector<pluginapi::PostJointTarget> out(path.waypoints.size());
        for (std::size_t k = 0; k < out.size(); ++k) {
            const int n = static_cast<int>(k);
            out[k].valid = true;
            out[k].jointsDeg = {1.0 * n, -90, 90, 0.5 * n, 45, -n * 2.0};
            out[k].kukaStatus = n % 8;
            out[k].kukaTurn = (7 * n) % 64;
            out[k].abbConfdata = {n % 4 - 2, n % 3, -(n % 2), n % 8};
        }
        return out;
    }

    std::vector<pluginapi::PostFile>
    runWithJoints(const char* id, const planning::TravelPath& path, const QStringList& params,
                  const QString& file, const std::vector<pluginapi::PostJointTarget>& joints) {
        pluginapi::PostPlugin* post = postPlugin(m_plugins, id);
        const auto values = pluginapi::parseParameterAssignments(post->parameters(), params,
                                                                 QString::fromLatin1(id));
        pluginapi::PostRequest request{path, m_sets, file};
        request.joints = &joints;
        return post->generate(request, values);
    }

    /// A robot cell's moves over `path` as host::programFromSimulation hands them over: home,
    /// then per viewpoint the LIN retract from the one before, the PTP to the approach start
    /// (through a via point 200 mm up before the third), the LIN approach; the retract and
    /// home. Poses are the path's waypoints (the via point lifted from the approach start),
    /// joints distinct per move.
    static std::vector<pluginapi::PostMove> cellMoves(const planning::TravelPath& path) {
        using pluginapi::PostMove;
        std::vector<PostMove> out;
        const auto add = [&](PostMove::Motion motion, PostMove::Point point, int stop,
                             const planning::Waypoint* w, const Vec& lift = Vec::Zero()) {
            PostMove m;
            m.motion = motion;
            m.point = point;
            m.stop = stop;
            if (w) {
                m.pose.translation = w->pose.position + lift;
                m.pose.rotation = expectedToolFrame(w->pose.axis, w->pose.right);
            }
            const double n = static_cast<double>(out.size());
            m.joints.valid = true;
            // Never within 0.01° of a KUKA (0°) or ABB (k · 90°) configuration boundary.
            m.joints.jointsDeg = {
                10.37 + 0.5 * n, -60.17 - 0.1 * n, 80.23 - 0.1 * n, 5.13 + 0.25 * n, 45,
                10.41 + 0.3 * n};
            m.joints.kukaStatus = static_cast<int>(out.size()) % 8;
            m.joints.kukaTurn = (5 * static_cast<int>(out.size())) % 64;
            m.joints.abbConfdata = {static_cast<int>(out.size()) % 3 - 1, 0, 1, 2};
            m.timeS = 0.4 + 0.0137 * n; // the first move home: from anywhere, untimed
            if (out.empty())
                m.timeS = 0.0;
            if (lift.norm() > 0)
                m.viaLiftMm = lift.norm();
            out.push_back(m);
        };
        add(PostMove::Motion::Ptp, PostMove::Point::Home, -1, nullptr);
        const planning::Waypoint* last = nullptr;
        for (std::size_t k = 0; k < path.waypoints.size(); ++k) {
            const planning::Waypoint& w = path.waypoints[k];
            if (w.kind == planning::WaypointKind::Retract) {
                last = &w;
            } else if (w.kind == planning::WaypointKind::Approach) {
                if (last)
                    add(PostMove::Motion::Lin, PostMove::Point::Retract, last->stop, last);
                if (w.stop == 2)
                    add(PostMove::Motion::Ptp, PostMove::Point::Via, w.stop, &w, Vec(0, 0, 200.0));
                add(PostMove::Motion::Ptp, PostMove::Point::ApproachStart, w.stop, &w);
            } else if (w.kind == planning::WaypointKind::Viewpoint) {
                add(PostMove::Motion::Lin, PostMove::Point::Viewpoint, w.stop, &w);
            }
        }
        add(PostMove::Motion::Lin, PostMove::Point::Retract,
            static_cast<int>(path.order.size()) - 1, last);
        add(PostMove::Motion::Ptp, PostMove::Point::Home, -1, nullptr);
        out.back().joints.jointsDeg = out.front().joints.jointsDeg;
        return out;
    }

    /// As export --robot runs the post: the values parsed, then what the cell sets
    /// (host::cellFrameValues: here the simulated PTP speed, `ptpPercent`).
    std::vector<pluginapi::PostFile> runWithMoves(const char* id, const QStringList& params,
                                                  const QString& file,
                                                  const std::vector<pluginapi::PostMove>& moves,
                                                  double ptpPercent = 100.0) {
        const auto joints = jointTargets(m_large);
        pluginapi::PostPlugin* post = postPlugin(m_plugins, id);
        auto values = pluginapi::parseParameterAssignments(post->parameters(), params,
                                                           QString::fromLatin1(id));
        values.insert(QStringLiteral("ptp_velocity"), ptpPercent);
        pluginapi::PostRequest request{m_large, m_sets, file};
        request.joints = &joints;
        request.moves = &moves;
        return post->generate(request, values);
    }

private slots:
    // Issue 16: a robot cell's program (the simulated moves: E6AXIS / MoveAbsJ home, E6POS with
    // S and T or E6AXIS throughout, robtargets with ConfJ \On) read back by the tests' readers:
    // every move's motion, pose or axes and every viewpoint's trigger and dwell; split into
    // sub-programs too.
    void robotProgramsReadBack() {
        const std::vector<pluginapi::PostMove> moves = cellMoves(m_large);
        const double dwell = m_large.settings.dwellS;
        using Point = pluginapi::PostMove::Point;
        const JointTargetRule home = [](const pluginapi::PostMove& m) {
            return m.point == Point::Home;
        };
        const JointTargetRule all = [](const pluginapi::PostMove&) { return true; };
        try {
            for (const QStringList& split : {QStringList{}, QStringList{"max_points=7"}}) {
                const auto krl = runWithMoves("kuka-krl", kWobj + kTool + split, "cell.src", moves);
                QCOMPARE(krl.size() > 2, !split.isEmpty()); // sub-programs
                checkAgainstMoves(krlSteps(readKrlFiles(krl)), moves, home, "PTP", "LIN", {}, dwell,
                                  true);
                const auto axis = runWithMoves(
                    "kuka-krl", kWobj + kTool + split + QStringList{"axis_targets=true"},
                    "cell.src", moves);
                checkAgainstMoves(krlSteps(readKrlFiles(axis)), moves, all, "PTP", "LIN", {}, dwell,
                                  true);
                const auto rapid =
                    runWithMoves("abb-rapid", kWobj + kTool + split, "cell.mod", moves);
                QVERIFY(QString::fromLatin1(rapid[0].content).contains("ConfJ \\On;"));
                checkAgainstMoves(rapidSteps(rapid), moves, home, "MoveJ", "MoveL", "MoveAbsJ",
                                  dwell, true, true);
            }
        } catch (const ReadError& e) {
            QFAIL(e.what());
        }
    }

    // Issue 16: the program commands the speed the simulation timed: KRL BAS #VEL_PTP at the
    // simulated percentage and #ACC_PTP at its square (the same profile, slower), RAPID each
    // PTP in its simulated time (\T; the program's header cycle time is then the file's).
    void robotProgramsCommandTheSimulatedSpeed() {
        const std::vector<pluginapi::PostMove> moves = cellMoves(m_large);
        try {
            const auto krl = runWithMoves("kuka-krl", kWobj + kTool, "cell.src", moves, 37.5);
            const std::vector<Program> read = readKrlFiles(krl);
            QCOMPARE(read.front().ptpVelocityPercent, 37.5);
            QCOMPARE(read.front().ptpAccelerationPercent, 14.06); // 37.5² / 100, to 0.01
            // Without a cell the post's own ptp_velocity, and no acceleration of ours.
            const std::vector<Program> plain =
                readKrlFiles(run("kuka-krl", m_large, {"ptp_velocity=35"}, "cell.src"));
            QCOMPARE(plain.front().ptpVelocityPercent, 35.0);
            QCOMPARE(plain.front().ptpAccelerationPercent, 0.0);
            const auto rapid = runWithMoves("abb-rapid", kWobj + kTool, "cell.mod", moves);
            checkAgainstMoves(
                rapidSteps(rapid), moves,
                [](const pluginapi::PostMove& m) {
                    return m.point == pluginapi::PostMove::Point::Home;
                },
                "MoveJ", "MoveL", "MoveAbsJ", m_large.settings.dwellS, true, true);
        } catch (const ReadError& e) {
            QFAIL(e.what());
        }
    }

    // Issue 16: a PTP target with a joint within 0.01° of a configuration boundary (KUKA: any
    // axis at 0°, its T bit; ABB: axis 1, 4 or 6 at a multiple of 90°, A5 at 0°) is written as
    // joints, E6AXIS / MoveAbsJ, so the rounded Cartesian target cannot read back on the
    // other branch; one 0.02° off, and a LIN at the boundary, keep their Cartesian targets.
    void boundaryTargetsAreWrittenAsJoints() {
        std::vector<pluginapi::PostMove> moves = cellMoves(m_large);
        using pluginapi::PostMove;
        std::vector<std::size_t> atBoundary, offBoundary, linAtBoundary;
        for (std::size_t k = 1; k + 1 < moves.size(); ++k) {
            PostMove& m = moves[k];
            const bool lin = m.motion == PostMove::Motion::Lin;
            if (!lin && atBoundary.size() < 3) { // A4 straight down, A1 at 90° + rounding
                m.joints.jointsDeg[3] = atBoundary.empty() ? 0.004 : -0.003;
                if (atBoundary.size() == 2)
                    m.joints.jointsDeg = {90.006, -80, 85, 12, 40, 30};
                atBoundary.push_back(k);
            } else if (!lin && offBoundary.empty()) {
                m.joints.jointsDeg = {20, -80, 85, 0.02, 40, 30};
                offBoundary.push_back(k);
            } else if (lin && linAtBoundary.empty()) {
                m.joints.jointsDeg[3] = 0.0;
                linAtBoundary.push_back(k);
            }
        }
        const auto inList = [](const std::vector<std::size_t>& list, std::size_t k) {
            return std::find(list.begin(), list.end(), k) != list.end();
        };
        // The tests' own reading of the two conventions' boundaries.
        const auto index = [&moves](const PostMove& m) {
            return static_cast<std::size_t>(&m - moves.data());
        };
        // The first two at A4 ≈ 0 are boundaries of both, the third (A1 ≈ 90°) ABB's only.
        const JointTargetRule kuka = [&](const PostMove& m) {
            return m.point == PostMove::Point::Home ||
                   (inList(atBoundary, index(m)) && index(m) != atBoundary.back());
        };
        const JointTargetRule abb = [&](const PostMove& m) {
            return m.point == PostMove::Point::Home || inList(atBoundary, index(m));
        };
        try {
            const auto krl = runWithMoves("kuka-krl", kWobj + kTool, "cell.src", moves);
            checkAgainstMoves(krlSteps(readKrlFiles(krl)), moves, kuka, "PTP", "LIN", {},
                              m_large.settings.dwellS, true);
            const auto rapid = runWithMoves("abb-rapid", kWobj + kTool, "cell.mod", moves);
            checkAgainstMoves(rapidSteps(rapid), moves, abb, "MoveJ", "MoveL", "MoveAbsJ",
                              m_large.settings.dwellS, true, true);
        } catch (const ReadError& e) {
            QFAIL(e.what());
        }
        QCOMPARE(offBoundary.size(), std::size_t(1));
        QCOMPARE(linAtBoundary.size(), std::size_t(1));
    }

    // Issue 16: with the cell's joints the KRL E6POS carry S and T (or become E6AXIS), the RAPID
    // robtargets carry confdata, the poses still match the path, and G-code is unchanged.
    void programsCarryTheChosenConfiguration() {
        const auto joints = jointTargets(m_large);
        const auto krl = runWithJoints("kuka-krl", m_large, kWobj + kTool, "inspect.src", joints);
        const QString dat = QString::fromLatin1(fileNamed(krl, "inspect.dat")->content);
        for (std::size_t k = 0; k < joints.size(); ++k)
            QVERIFY2(dat.contains(QRegularExpression(
                         QStringLiteral("DECL E6POS XP%1=\\{X [^}]*,S %2,T %3\\}")
                             .arg(k + 1)
                             .arg(joints[k].kukaStatus)
                             .arg(joints[k].kukaTurn))),
                     qPrintable(QString("XP%1 lacks its S and T").arg(k + 1)));
        try {
            checkAgainstPath(krlSteps(readKrlFiles(krl)), m_large, true, 1.5, true);
        } catch (const ReadError& e) {
            QFAIL(e.what());
        }
        const auto axis =
            runWithJoints("kuka-krl", m_large, kWobj + kTool + QStringList{"axis_targets=true"},
                          "inspect.src", joints);
        const QString axisDat = QString::fromLatin1(fileNamed(axis, "inspect.dat")->content);
        QVERIFY(axisDat.contains("DECL E6AXIS XP3={A1 2.0000,A2 -90.0000,A3 90.0000,A4 1.0000,"
                                 "A5 45.0000,A6 -4.0000}"));
        QVERIFY(!axisDat.contains("E6POS XP"));
        // E6AXIS without joints is refused; a re-cleared path drops the joints (other points).
        QVERIFY_THROWS_EXCEPTION(
            InputError, run("kuka-krl", m_large, QStringList{"axis_targets=true"}, "inspect.src"));
        const auto recleared = runWithJoints("kuka-krl", m_large, QStringList{"clearance_mm=80"},
                                             "inspect.src", joints);
        QVERIFY(!fileNamed(recleared, "inspect.dat")->content.contains(",S "));

        const auto rapid =
            runWithJoints("abb-rapid", m_large, kWobj + kTool, "inspect.mod", joints);
        const QString mod = QString::fromLatin1(rapid[0].content);
        for (std::size_t k = 0; k < joints.size(); ++k) {
            const auto& c = joints[k].abbConfdata;
            QVERIFY2(mod.contains(QStringLiteral("robtarget p%1 := [").arg(k + 1)) &&
                         mod.contains(QRegularExpression(
                             QStringLiteral("robtarget p%1 := \\[\\[[^]]*\\],\\[[^]]*\\],"
                                            "\\[%2,%3,%4,%5\\],")
                                 .arg(k + 1)
                                 .arg(c[0])
                                 .arg(c[1])
                                 .arg(c[2])
                                 .arg(c[3]))),
                     qPrintable(QString("p%1 lacks its confdata").arg(k + 1)));
        }
        try {
            checkAgainstPath(rapidSteps(rapid), m_large, true, 1.5, true);
        } catch (const ReadError& e) {
            QFAIL(e.what());
        }
        const QStringList gcode{"rotary=ac-head"};
        QCOMPARE(runWithJoints("gcode", m_large, gcode, "inspect.nc", joints)[0].content,
                 run("gcode", m_large, gcode, "inspect.nc")[0].content);
    }

    void initTestCase() {
        m_plugins.discover();
        for (const char* id : {"kuka-krl", "abb-rapid", "gcode"}) {
            QVERIFY2(postPlugin(m_plugins, id), id);
            QCOMPARE(m_plugins.find(QString::fromLatin1(id))->meta.kind, QStringLiteral("post"));
            QStringList keys;
            for (const auto& spec : postPlugin(m_plugins, id)->parameters())
                keys << spec.key;
            for (const char* key :
                 {"wobj_x", "wobj_c", "tool_x", "tool_c", "speed_mm_s", "approach_speed_mm_s",
                  "dwell_s", "clearance_mm", "trigger_output", "program_name", "max_points"})
                QVERIFY2(keys.contains(QString::fromLatin1(key)), key);
        }
    }

    void krlHeaderKeepsTheCycleUnit() {
        // Issue 14: a long summary was cut at the comment width ("cycle 563.3" without "s").
        planning::TravelPath path = m_large;
        path.lengthMm = 1234567.8;
        path.cycleTimeS = 56321.3;
        path.moves = 123456;
        const auto files = run("kuka-krl", path, kWobj + kTool, "inspect.src");
        QStringList header; // the summary's comment lines, up to the first statement
        bool inHeader = false;
        for (QString line : QString::fromUtf8(files[0].content).split('\n')) {
            line = line.trimmed(); // CR LF
            QVERIFY2(line.size() <= 74, qPrintable(line));
            inHeader =
                line.startsWith("; GeoCover inspection") || (inHeader && line.startsWith("; "));
            if (inHeader)
                header << line.mid(2);
        }
        QVERIFY(header.size() >= 2); // it did not fit on one line
        QVERIFY2(header.join(' ').contains("cycle 56321.3 s"), qPrintable(header.join('|')));
        for (const QString& line : header) // broken between fields, never inside one
            QVERIFY2(line.endsWith(',') || line.endsWith(" s") || line.endsWith(" mm") ||
                         line.endsWith("moves") || line.endsWith("viewpoints"),
                     qPrintable(line));
    }

    void krlPosesMatchThePath() {
        const auto files = run("kuka-krl", m_large, kWobj + kTool, "inspect.src");
        QCOMPARE(files.size(), std::size_t{2});
        QCOMPARE(files[0].name, QStringLiteral("inspect.src"));
        QCOMPARE(files[1].name, QStringLiteral("inspect.dat"));
        try {
            const std::vector<Program> p = readKrlFiles(files);
            QVERIFY((p[0].baseOrigin - Vec(1500, -200, 300)).norm() < 1e-9);
            QVERIFY(angleBetween(p[0].baseRotation, zyxRotation(30, 0, 5)) < 1e-6);
            QVERIFY((p[0].toolOrigin - Vec(12.5, 0, 180)).norm() < 1e-9);
            QVERIFY(angleBetween(p[0].toolRotation, zyxRotation(0, -90, 0)) < 1e-6);
            const std::vector<Step> steps = krlSteps(p);
            checkAgainstPath(steps, m_large, true, 1.5, true);
            const auto moves = movesOf(steps);
            QCOMPARE(moves.front().motion, QStringLiteral("PTP"));
            for (std::size_t k = 1; k < moves.size(); ++k)
                QCOMPARE(moves[k].motion, QStringLiteral("LIN"));
            // Approach and retract at their own speed, links at theirs ($VEL.CP in m/s).
            QCOMPARE(moves[1].speedMmS, m_large.settings.approachSpeedMmS);
            QCOMPARE(moves[3].speedMmS, m_large.settings.travelSpeedMmS);
            QVERIFY(p[0].longestName <= 24);
            int named = 0;
            for (const QString& c : p[0].comments)
                named += c.startsWith("viewpoint ") &&
                         (c.contains("upper skin") || c.contains("flange"));
            QCOMPARE(named, int(m_large.order.size()));
        } catch (const ReadError& e) {
            QFAIL(e.what());
        }
    }

    void krlSplitsLongPrograms() {
        const QString stem = "abcdefghijklmnopqrstuvwx"; // 24 characters: the sub names shrink it
        const auto files =
            run("kuka-krl", m_large, kWobj + QStringList{"max_points=7"}, stem + ".src");
        QCOMPARE(files.size(), std::size_t{2 * (1 + 6)}); // 39 viewpoints, 7 a module
        try {
            const std::vector<Program> p = readKrlFiles(files);
            for (const Program& m : p)
                QVERIFY2(m.name.size() <= 24, qPrintable(m.name));
            QCOMPARE(p[1].name, QStringLiteral("abcdefghijklmnopqrstu_01"));
            const std::vector<Step> steps = krlSteps(p);
            checkAgainstPath(steps, m_large, true, 1.5, true);
            int ptp = 0;
            for (const Step& s : movesOf(steps))
                ptp += s.motion == "PTP";
            QCOMPARE(ptp, 1); // only the very first motion
        } catch (const ReadError& e) {
            QFAIL(e.what());
        }
    }

    void krlRefusesNamesTheControllerWouldNot() {
        auto refuse = [&](const QString& file, QStringList params = {}) {
            return inputError([&] { run("kuka-krl", m_large, params, file); });
        };
        QVERIFY(refuse("my program.src").contains("not a KRL name"));
        QVERIFY(refuse("abcdefghijklmnopqrstuvwxy.src").contains("25 characters"));
        QVERIFY(refuse("9lives.src").contains("not a KRL name"));
        QVERIFY(refuse("end.src").contains("keyword"));
        QVERIFY(refuse("inspect.txt").contains(".src"));
        QVERIFY(refuse("inspect.src", {"program_name=other"}).contains("program_name"));
        QVERIFY(refuse("inspect.src", {"program_name=INSPECT"}).isEmpty()); // KRL ignores case
        QVERIFY(refuse("inspect", {}).isEmpty());
    }

    void rapidPosesMatchThePath() {
        const auto files = run("abb-rapid", m_large, kWobj + kTool, "inspect.mod");
        QCOMPARE(files.size(), std::size_t{1});
        try {
            std::vector<Program> p;
            const std::vector<Step> steps = rapidSteps(files, &p);
            QCOMPARE(p[0].name, QStringLiteral("inspect"));
            QVERIFY((p[0].baseOrigin - Vec(1500, -200, 300)).norm() < 1e-9);
            QVERIFY(angleBetween(p[0].baseRotation, zyxRotation(30, 0, 5)) < 1e-5);
            QVERIFY(angleBetween(p[0].toolRotation, zyxRotation(0, -90, 0)) < 1e-5);
            checkAgainstPath(steps, m_large, true, 1.5, true);
            const auto moves = movesOf(steps);
            QCOMPARE(moves.front().motion, QStringLiteral("MoveJ"));
            for (std::size_t k = 0; k < moves.size(); ++k) {
                const auto kind = m_large.waypoints[k].kind;
                if (kind == planning::WaypointKind::Viewpoint)
                    QCOMPARE(moves[k].target, QStringLiteral("fine"));
                if (k > 0)
                    QCOMPARE(moves[k].motion, QStringLiteral("MoveL"));
            }
            for (const Step& s : steps)
                if (s.kind == Step::Kind::TriggerOn)
                    QCOMPARE(s.target, QStringLiteral("doTrigger1"));
        } catch (const ReadError& e) {
            QFAIL(e.what());
        }
    }

    void rapidPulsesTheTriggerWhenAsked() {
        const auto files =
            run("abb-rapid", m_large,
                {"trigger_mode=pulse", "pulse_s=0.05", "trigger_signal=doCam"}, "inspect.mod");
        try {
            const std::vector<Step> steps = rapidSteps(files);
            checkAgainstPath(steps, m_large, true, 1.5, true, true);
            for (const Step& s : steps)
                if (s.kind == Step::Kind::Pulse)
                    QVERIFY(s.target == "doCam" && std::abs(s.seconds - 0.05) < 1e-12);
        } catch (const ReadError& e) {
            QFAIL(e.what());
        }
    }

    void rapidSplitsLongPrograms() {
        const auto files = run("abb-rapid", m_large, {"max_points=10"}, "inspect.mod");
        QCOMPARE(files.size(), std::size_t{5}); // 39 viewpoints, 10 a module
        QCOMPARE(files[1].name, QStringLiteral("inspect_01.mod"));
        try {
            checkAgainstPath(rapidSteps(files), m_large, true, 1.5, true);
        } catch (const ReadError& e) {
            QFAIL(e.what());
        }
        QVERIFY(inputError([&] {
                    run("abb-rapid", m_large, {"program_name=1abc"}, "x.mod");
                }).contains("program_name"));
        QVERIFY(inputError([&] {
                    run("abb-rapid", m_large, {"trigger_signal=do x"}, "x.mod");
                }).contains("trigger_signal"));
        // A file name that is no RAPID name still gives a valid module name.
        const auto odd = run("abb-rapid", m_large, {}, "2024 panel-A.mod");
        QVERIFY(odd[0].content.startsWith("MODULE m2024_panel_A\n"));
    }

    void gcodeRoundTripsOnEveryLayout() {
        for (const char* layout : {"ac-head", "bc-head", "ac-table", "bc-table"}) {
            for (double pivot : {0.0, 150.0}) {
                const QStringList params = kWobj + QStringList{QString("rotary=%1").arg(layout),
                                                               QString("pivot_mm=%1").arg(pivot)};
                const auto files = run("gcode", m_large, params, "inspect.nc");
                QCOMPARE(files.size(), std::size_t{1});
                try {
                    checkAgainstPath(gcodeSteps(files, machineFor(layout, pivot)), m_large, false,
                                     1.5, true);
                    if (QTest::currentTestFailed())
                        QFAIL(layout);
                } catch (const ReadError& e) {
                    QFAIL(e.what());
                }
            }
        }
    }

    void gcodeFeedsDwellsAndComments() {
        const auto files = run("gcode", m_large, {"speed_mm_s=100", "dwell_s=2.5"}, "inspect.nc");
        const QString text = QString::fromLatin1(files[0].content);
        QVERIFY(text.startsWith("%\nO1000 (inspect)\n"));
        QVERIFY(text.contains("\nG21 G90 G94 G17\n"));
        QVERIFY(text.contains(
            QString(" F%1").arg(60.0 * m_large.settings.approachSpeedMmS, 0, 'f', 1)));
        QVERIFY(text.contains(" F6000.0"));
        QCOMPARE(text.count("\nG4 P2.500\n"), int(m_large.order.size()));
        QCOMPARE(text.count("\nM64 P1\n"), int(m_large.order.size()));
        // Comments name each viewpoint, with the nested parenthesis of a set name removed.
        QCOMPARE(
            text.count(QRegularExpression(
                "\\(viewpoint [0-9]+ of 39: (upper skin|flange _rear_) I-?[0-9]+ J-?[0-9]+\\)")),
            39);
        const auto ms = run("gcode", m_large, {"dwell_format=p-milliseconds"}, "a.nc");
        QVERIFY(ms[0].content.contains("\nG4 P1500\n"));
        const auto x =
            run("gcode", m_large, {"dwell_format=x-seconds", "trigger_output=0"}, "a.nc");
        QVERIFY(x[0].content.contains("\nG4 X1.500\n"));
        QVERIFY(!x[0].content.contains("M64"));
    }

    void gcodeUnwindsC() {
        const planning::TravelPath cone = conePath();
        for (double limit : {0.0, 270.0}) {
            const auto files = run("gcode", cone, {QString("c_limit_deg=%1").arg(limit)}, "c.nc");
            try {
                Machine m;
                const std::vector<Step> steps = gcodeSteps(files, m);
                checkAgainstPath(steps, cone, false, cone.settings.dwellS, true);
                const auto moves = movesOf(steps);
                double lo = 1e9, hi = -1e9;
                for (std::size_t k = 1; k < moves.size(); ++k) {
                    QVERIFY2(std::abs(moves[k].rotary[1] - moves[k - 1].rotary[1]) <= 180.0 ||
                                 limit > 0.0,
                             "C jumped");
                    lo = std::min(lo, moves[k].rotary[1]);
                    hi = std::max(hi, moves[k].rotary[1]);
                }
                if (limit == 0.0)
                    QVERIFY2(hi - lo > 720.0, "C did not keep counting round the turns");
                else
                    QVERIFY(lo >= -270.0 && hi <= 270.0);
            } catch (const ReadError& e) {
                QFAIL(e.what());
            }
        }
    }

    void gcodeRefusesUnreachableTilts() {
        const QString message = inputError([&] {
            run("gcode", m_large, {"tilt_min_deg=-30", "tilt_max_deg=30"}, "a.nc");
        });
        QVERIFY2(message.contains("tilt") && message.contains("upper skin"), qPrintable(message));
        QVERIFY(inputError([&] {
                    run("gcode", m_large, {"c_limit_deg=90"}, "a.nc");
                }).contains("c_limit_deg"));
    }

    void gcodeSplitsLongPrograms() {
        const auto files = run("gcode", m_large, {"max_points=8"}, "inspect.nc");
        QCOMPARE(files.size(), std::size_t{6}); // 39 viewpoints, 8 a sub-program
        QCOMPARE(files[1].name, QStringLiteral("inspect_01.nc"));
        QVERIFY(files[0].content.contains("\nM98 P1001\n") &&
                files[0].content.contains("\nM98 P1005\n"));
        try {
            checkAgainstPath(gcodeSteps(files, Machine{}), m_large, false, 1.5, true);
        } catch (const ReadError& e) {
            QFAIL(e.what());
        }
    }

    void overridesReplaceThePathSettings() {
        const auto files = run(
            "kuka-krl", m_large,
            {"speed_mm_s=100", "dwell_s=4", "clearance_mm=0", "trigger_output=3"}, "inspect.src");
        const planning::TravelPath bare = planning::withClearance(m_large, 0.0);
        try {
            const std::vector<Step> steps = krlSteps(readKrlFiles(files));
            checkAgainstPath(steps, bare, true, 4.0, true);
            for (const Step& s : steps)
                if (s.kind == Step::Kind::TriggerOn)
                    QCOMPARE(s.output, 3);
            QCOMPARE(movesOf(steps)[1].speedMmS, 100.0);
        } catch (const ReadError& e) {
            QFAIL(e.what());
        }
    }

    void goldenFiles() {
        const planning::TravelPath path = smallPath();
        const QStringList params{"wobj_x=1000", "wobj_z=500", "wobj_a=90", "tool_z=120"};
        const bool update = qEnvironmentVariableIsSet("GEOCOVER_UPDATE_GOLDEN");
        for (const auto& [id, file] :
             {std::pair{"kuka-krl", "inspect.src"}, std::pair{"abb-rapid", "inspect.mod"},
              std::pair{"gcode", "inspect.nc"}}) {
            const QString dir = QString(GEOCOVER_TEST_DATA_DIR "/post/%1").arg(id);
            for (const pluginapi::PostFile& f : run(id, path, params, file)) {
                QFile golden(dir + "/" + f.name);
                if (update) {
                    QDir().mkpath(dir);
                    QVERIFY(golden.open(QIODevice::WriteOnly));
                    golden.write(f.content);
                    continue;
                }
                QVERIFY2(golden.open(QIODevice::ReadOnly), qPrintable(golden.fileName()));
                const QList<QByteArray> want = golden.readAll().split('\n');
                const QList<QByteArray> got = f.content.split('\n');
                for (qsizetype k = 0; k < std::min(want.size(), got.size()); ++k)
                    QVERIFY2(want[k] == got[k],
                             qPrintable(QString("%1:%2: expected '%3', got '%4' (set "
                                                "GEOCOVER_UPDATE_GOLDEN=1 to refresh)")
                                            .arg(golden.fileName())
                                            .arg(k + 1)
                                            .arg(QString(want[k]), QString(got[k]))));
                QCOMPARE(got.size(), want.size());
            }
        }
    }

    /// G-code for the independent reader (test_post_gcode_npm): every layout and a split
    /// program, with what it must find in each file.
    void writeGcodeForTheIndependentReader() {
        const QString out = QStringLiteral(GEOCOVER_POST_OUT_DIR "/gcode");
        QDir(out).removeRecursively();
        QVERIFY(QDir().mkpath(out));
        int written = 0;
        auto emitFiles = [&](const std::vector<pluginapi::PostFile>& files, const Machine& m) {
            for (const pluginapi::PostFile& f : files) {
                const Program p = readGcode(f.content, f.name, m);
                int motions = 0, dwells = 0;
                const Step* last = nullptr;
                for (const Step& s : p.steps) {
                    motions += s.kind == Step::Kind::Move;
                    dwells += s.kind == Step::Kind::Wait;
                    if (s.kind == Step::Kind::Move)
                        last = &s;
                }
                QFile nc(out + "/" + f.name);
                QVERIFY(nc.open(QIODevice::WriteOnly));
                nc.write(f.content);
                QJsonObject expect{{"motions", motions}, {"dwells", dwells}};
                if (last)
                    expect.insert("last_c", last->rotary[1]);
                QFile json(out + "/" + f.name + ".expect.json");
                QVERIFY(json.open(QIODevice::WriteOnly));
                json.write(QJsonDocument(expect).toJson());
                ++written;
            }
        };
        for (const char* layout : {"ac-head", "bc-head", "ac-table", "bc-table"})
            emitFiles(run("gcode", m_large, kWobj + QStringList{QString("rotary=%1").arg(layout)},
                          QString("%1.nc").arg(layout)),
                      machineFor(layout, 0.0));
        emitFiles(run("gcode", m_large, {"max_points=12"}, "split.nc"), Machine{});
        emitFiles(run("gcode", conePath(), {}, "cone.nc"), Machine{});
        QVERIFY(written >= 9);
    }
};

QTEST_GUILESS_MAIN(TestPostProcessors)
#include "test_post_processors.moc"
