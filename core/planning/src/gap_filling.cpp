#include "planning/gap_filling.h"

#include "geometry/panel_mesh.h"
#include "geometry/ray_caster.h"
#include "geometry/surface_point.h"
#include "planning/coverage_model.h"
#include "planning/set_cover.h"

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>

namespace geocover::planning {
namespace {

// The samples that still need a view: uncovered and coverable (and, with a zone, seen by an
// admissible candidate).
std::vector<std::uint8_t> neededSamples(const CoverageModel& model,
                                        const std::vector<std::uint32_t>& views,
                                        const AdmissibleZone* zone) {
    std::vector<std::uint8_t> need(views.size(), 0);
    tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, static_cast<std::uint32_t>(views.size()),
                                                        1024),
                      [&](const auto& r) {
                          for (std::uint32_t i = r.begin(); i != r.end(); ++i)
                              need[i] = views[i] == 0 && (!zone || zone->seen[i]) &&
                                        model.probeCoverable(i);
                      });
    return need;
}

// The area of the zone's samples some view sees.
double zoneCovered(const CoverageModel& model, const std::vector<std::uint32_t>& views,
                   const AdmissibleZone& zone) {
    double area = 0.0;
    for (std::uint32_t i = 0; i < views.size(); ++i)
        if (views[i] > 0 && zone.seen[i])
            area += model.sampleWeight(i);
    return area;
}

// The image right of the nearest existing node (the grid's orientation), or global X.
Vec3 referenceRight(const std::vector<Node>& nodes, const Vec3& p) {
    double best = std::numeric_limits<double>::infinity();
    Vec3 right = Vec3::UnitX();
    for (const Node& n : nodes) {
        const double d = (n.position - p).squaredNorm();
        if (d < best) {
            best = d;
            right = n.viewpoint.right;
        }
    }
    return right;
}

ViewpointPose rolled(const ViewpointPose& pose, double rollDeg) {
    if (rollDeg == 0.0)
        return pose;
    const Eigen::AngleAxisd turn(rollDeg * std::numbers::pi / 180.0, pose.axis);
    ViewpointPose p = pose;
    p.right = turn * pose.right;
    p.up = turn * pose.up;
    return p;
}

struct Candidate {
    ViewpointPose pose;
    std::int32_t face = -1; ///< where the camera looks: a face and the point on it
    Vec3 point = Vec3::Zero();
};

// The candidate at `pose` rolled by each roll of the options that the filter admits (the pose
// itself passed it already).
void addRolled(const ViewpointPose& pose, std::int32_t face, const Vec3& point,
               const GapFillOptions& options, std::vector<Candidate>& out) {
    for (const double roll : options.rollsDeg) {
        const ViewpointPose p = rolled(pose, roll);
        if (roll == 0.0 || !options.admissible || options.admissible(p))
            out.push_back({p, face, point});
    }
}

// Candidates at the seeds: the first free probe direction, each roll.
std::vector<Candidate> makeCandidates(const CoverageModel& model,
                                      const std::vector<std::uint32_t>& seeds,
                                      const std::vector<Node>& orientation,
                                      const GapFillOptions& options) {
    std::vector<std::vector<Candidate>> perSeed(seeds.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, seeds.size(), 16), [&](const auto& r) {
        for (std::size_t k = r.begin(); k != r.end(); ++k) {
            const std::uint32_t i = seeds[k];
            const auto pose = model.probePose(i, referenceRight(orientation, model.samplePoint(i)),
                                              options.admissible);
            if (pose)
                addRolled(*pose, model.sampleFace(i), model.samplePoint(i), options, perSeed[k]);
        }
    });
    std::vector<Candidate> all;
    for (auto& c : perSeed)
        all.insert(all.end(), c.begin(), c.end());
    return all;
}

// Candidates looking at the centre of each small uncovered region: a hole of about one
// footprint is best closed by one viewpoint centred on it, aligned with its neighbours.
std::vector<Candidate> regionCandidates(const CoverageModel& model, const CoverageResult& coverage,
                                        const std::vector<Node>& orientation,
                                        const GapFillOptions& options) {
    const CameraModel& camera = model.camera();
    const double footprint = camera.footprintWidthMm() * camera.footprintHeightMm();
    const std::vector<std::uint8_t>& zone = model.options().faceMask;
    const double side = model.options().flipOuterSide ? -1.0 : 1.0;
    std::vector<Candidate> out;
    for (const UncoveredRegion& region : coverage.uncovered) {
        if (region.areaMm2 > 4.0 * footprint)
            continue;
        const geometry::ClosestPoint at = model.mesh().rayCaster().closestPoint(region.centroid);
        if (at.face < 0 || (!zone.empty() && !zone[static_cast<std::size_t>(at.face)]))
            continue;
        const auto pose = model.poseAt(at.point, side * model.mesh().faceNormal(at.face),
                                       referenceRight(orientation, at.point), options.admissible);
        if (pose)
            addRolled(*pose, at.face, at.point, options, out);
    }
    return out;
}

double elapsedSince(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

} // namespace

Node viewpointNode(const geometry::PanelMesh& mesh, std::int32_t face, const Vec3& p,
                   const ViewpointPose& pose) {
    Node node;
    // Barycentric weights of corners 1 and 2 from the point (it lies on the face).
    const auto& t = mesh.triangle(face);
    const Vec3 a = mesh.position(t[0]);
    const Vec3 e1 = mesh.position(t[1]) - a, e2 = mesh.position(t[2]) - a;
    const double d11 = e1.dot(e1), d12 = e1.dot(e2), d22 = e2.dot(e2);
    const double q1 = (p - a).dot(e1), q2 = (p - a).dot(e2);
    const double det = d11 * d22 - d12 * d12;
    const double u = det > 0.0 ? (d22 * q1 - d12 * q2) / det : 1.0 / 3.0;
    const double v = det > 0.0 ? (d11 * q2 - d12 * q1) / det : 1.0 / 3.0;
    node.surfacePoint = geometry::classifySurfacePoint(mesh, face, u, v);
    node.position = p;
    node.normal = -pose.axis;
    node.tangent = pose.right;
    node.binormal = pose.up;
    node.active = false;
    node.leaf = true;
    node.viewpoint = pose;
    return node;
}

std::vector<std::uint8_t> prunePoses(const CoverageModel& model,
                                     const std::vector<ViewpointPose>& poses,
                                     double targetCoverage) {
    const std::vector<std::uint32_t> views = model.viewCounts(poses);
    const CoverageResult coverage = model.summarize(views);
    SetCoverProblem problem;
    problem.weight.resize(model.sampleCount(), 0.0);
    for (std::uint32_t i = 0; i < views.size(); ++i)
        if (views[i] > 0)
            problem.weight[i] = model.sampleWeight(i);
    problem.sets.resize(poses.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, poses.size(), 4), [&](const auto& r) {
        for (std::size_t p = r.begin(); p != r.end(); ++p)
            model.visibleSamples(poses[p], problem.sets[p]);
    });
    problem.target = std::min(targetCoverage * coverage.coverableAreaMm2, coverage.coveredAreaMm2);
    SetCoverSolution all;
    for (std::uint32_t p = 0; p < poses.size(); ++p)
        all.chosen.push_back(p);
    std::vector<std::uint8_t> keep(poses.size(), 0);
    for (const std::uint32_t p : pruneCover(problem, all).chosen)
        keep[p] = 1;
    return keep;
}

std::vector<std::size_t> nearestNeighbourOrder(const std::vector<Vec3>& points, const Vec3* from) {
    std::vector<std::size_t> order;
    std::vector<std::uint8_t> used(points.size(), 0);
    Vec3 at = from ? *from : (points.empty() ? Vec3::Zero() : points.front());
    for (std::size_t step = 0; step < points.size(); ++step) {
        std::size_t best = 0;
        double bestD = std::numeric_limits<double>::infinity();
        for (std::size_t k = 0; k < points.size(); ++k)
            if (!used[k] && (points[k] - at).squaredNorm() < bestD) {
                bestD = (points[k] - at).squaredNorm();
                best = k;
            }
        used[best] = 1;
        order.push_back(best);
        at = points[best];
    }
    return order;
}

GapFillResult fillGaps(const CoverageModel& model, const std::vector<Node>& existing,
                       const GapFillOptions& options,
                       const std::function<bool(std::size_t, double)>& progress) {
    const auto began = std::chrono::steady_clock::now();
    std::vector<ViewpointPose> poses;
    for (const Node& n : existing)
        poses.push_back(n.viewpoint);
    std::vector<std::uint32_t> views = model.viewCounts(poses);
    CoverageResult coverage = model.summarize(views);
    std::vector<Node> orientation = existing;
    std::vector<Candidate> picked;
    const double spacing =
        options.seedSpacingFraction *
        std::min(model.camera().footprintWidthMm(), model.camera().footprintHeightMm());
    GapFillResult result;
    for (int round = 0;; ++round) {
        if (progress && !progress(picked.size(), coverage.coverableCoverage))
            throw Cancelled();
        // With a zone the target counts what is covered of the zone only (the area the plan
        // sees beyond it is a bonus, not progress towards 99.5 % of what the robot can see).
        const double covered =
            options.zone ? zoneCovered(model, views, *options.zone) : coverage.coveredAreaMm2;
        if (options.zone ? covered >= options.targetCoverage * coverage.coverableAreaMm2
                         : coverage.coverableCoverage >= options.targetCoverage) {
            result.stopReason = "target coverage reached";
            break;
        }
        if (picked.size() >= options.maxViewpoints) {
            result.stopReason = "maximum number of viewpoints reached";
            break;
        }
        if (round >= options.maxRounds) {
            result.stopReason = "no more progress within the rounds allowed";
            break;
        }
        const std::vector<std::uint8_t> need = neededSamples(model, views, options.zone);
        // Coarse seeds first; later rounds seed every sample still uncovered more densely.
        const double roundSpacing = spacing / std::pow(2.0, round / 2);
        std::vector<Candidate> candidates =
            regionCandidates(model, coverage, orientation, options);
        const std::vector<Candidate> seeded =
            makeCandidates(model, model.thinnedSamples(need, roundSpacing), orientation, options);
        candidates.insert(candidates.end(), seeded.begin(), seeded.end());
        if (options.zone) // what the zone counts as reachable, each pose that saw it
            for (const AdmissibleZone::Candidate& z : options.zone->candidates)
                candidates.push_back(
                    {z.pose, model.sampleFace(z.sample), model.samplePoint(z.sample)});
        SetCoverProblem problem;
        double needed = 0.0;
        problem.weight = model.maskedWeights(need, needed);
        problem.sets.resize(candidates.size());
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, candidates.size(), 4),
                          [&](const auto& r) {
                              for (std::size_t c = r.begin(); c != r.end(); ++c)
                                  model.visibleSamples(candidates[c].pose, problem.sets[c], &need);
                          });
        // What the target still asks of this round, in area.
        const double stillMissing = options.targetCoverage * coverage.coverableAreaMm2 - covered;
        problem.target = std::min(needed, std::max(0.0, stillMissing));
        SetCoverSolution solution = lazyGreedyCover(problem);
        solution.chosen.resize(std::min(solution.chosen.size(),
                                        options.maxViewpoints - picked.size()));
        if (solution.chosen.empty()) {
            result.stopReason = "nothing more can be seen by any admissible viewpoint";
            break;
        }
        for (const std::uint32_t c : solution.chosen) {
            picked.push_back(candidates[c]);
            poses.push_back(candidates[c].pose);
            for (const std::uint32_t i : problem.sets[c])
                ++views[i];
        }
        coverage = model.summarize(views);
    }
    // Nodes in a visiting order that continues from the existing plan.
    std::vector<Vec3> centres;
    for (const Candidate& c : picked)
        centres.push_back(c.point);
    const Vec3* from = existing.empty() ? nullptr : &existing.back().position;
    int i = 0;
    for (const std::size_t k : nearestNeighbourOrder(centres, from)) {
        const Candidate& c = picked[k];
        Node node = viewpointNode(model.mesh(), c.face, c.point, c.pose);
        node.index = {i++, 0};
        result.nodes.push_back(std::move(node));
    }
    // The rounds counted only the samples still needed; the overlap figures want every view.
    result.coverage = picked.empty() ? std::move(coverage) : model.summarize(model.viewCounts(poses));
    result.coverage.viewpoints = poses.size();
    result.elapsedMs = elapsedSince(began);
    return result;
}

} // namespace geocover::planning
