#include "planning/cancel.h"
#include "planning/robot_frames.h"
#include "planning/travel_path.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <nanoflann.hpp>
#include <numbers>
#include <random>

namespace geocover::planning {
namespace {

constexpr double kEps = 1e-9;
constexpr std::size_t kCandidates = 10;
constexpr std::size_t kFullCandidatesBelow = 64;
constexpr int kMaxSegment = 3; // Or-opt moves segments of 1..3 stops

/// The stops as the solver sees them: transit points, orientations, sets; index −1 is the
/// free end of the open path (a dummy city at zero cost from everything).
struct Problem {
    std::vector<Vec3> points;
    std::vector<Eigen::Quaterniond> turns;
    std::vector<int> sets;
    TspOptions options;

    int size() const { return static_cast<int>(points.size()); }

    double cost(int a, int b) const {
        if (a < 0 || b < 0)
            return 0.0;
        const double d = (points[a] - points[b]).norm();
        const double dot = std::min(1.0, std::abs(turns[a].dot(turns[b])));
        const double angle = 2.0 * std::acos(dot) * (180.0 / std::numbers::pi);
        return d + options.orientationWeightMmPerDeg * angle +
               (sets[a] != sets[b] ? options.setChangeCostMm : 0.0);
    }
};

struct Cloud {
    const std::vector<Vec3>* points;
    std::size_t kdtree_get_point_count() const { return points->size(); }
    double kdtree_get_pt(std::size_t i, std::size_t dim) const { return (*points)[i][dim]; }
    template <class Box> bool kdtree_get_bbox(Box&) const { return false; }
};
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>,
                                                   Cloud, 3, std::size_t>;

/// For each stop, the others most worth linking to, cheapest first: all of them for small
/// problems, else the cheapest among the 3K nearest transit points.
std::vector<std::vector<int>> candidateLists(const Problem& pr) {
    const int n = pr.size();
    std::vector<std::vector<int>> lists(static_cast<std::size_t>(n));
    auto sortByCost = [&pr](int a, std::vector<int>& list, std::size_t keep) {
        std::stable_sort(list.begin(), list.end(),
                         [&](int x, int y) { return pr.cost(a, x) < pr.cost(a, y); });
        if (list.size() > keep)
            list.resize(keep);
    };
    if (static_cast<std::size_t>(n) <= kFullCandidatesBelow) {
        for (int a = 0; a < n; ++a) {
            for (int b = 0; b < n; ++b)
                if (b != a)
                    lists[a].push_back(b);
            sortByCost(a, lists[a], lists[a].size());
        }
        return lists;
    }
    const Cloud cloud{&pr.points};
    KdTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    tree.buildIndex();
    const std::size_t query = std::min<std::size_t>(3 * kCandidates + 1, n);
    std::vector<std::size_t> found(query);
    std::vector<double> distances(query);
    for (int a = 0; a < n; ++a) {
        const std::size_t count =
            tree.knnSearch(pr.points[a].data(), query, found.data(), distances.data());
        for (std::size_t k = 0; k < count; ++k)
            if (static_cast<int>(found[k]) != a)
                lists[a].push_back(static_cast<int>(found[k]));
        std::sort(lists[a].begin(), lists[a].end()); // knn order among equal distances varies
        sortByCost(a, lists[a], kCandidates);
    }
    return lists;
}

/// Nearest neighbour from `start`: the cheapest unvisited candidate, else a scan of the rest.
std::vector<int> nearestNeighbourTour(const Problem& pr, const std::vector<std::vector<int>>& cand,
                                      int start) {
    const int n = pr.size();
    std::vector<char> visited(static_cast<std::size_t>(n), 0);
    std::vector<int> tour{start};
    visited[start] = 1;
    for (int cur = start; static_cast<int>(tour.size()) < n;) {
        int next = -1;
        for (int c : cand[cur])
            if (!visited[c]) {
                next = c; // lists are sorted by cost
                break;
            }
        if (next < 0) {
            double best = std::numeric_limits<double>::infinity();
            for (int c = 0; c < n; ++c)
                if (!visited[c] && pr.cost(cur, c) < best) {
                    best = pr.cost(cur, c);
                    next = c;
                }
        }
        visited[next] = 1;
        tour.push_back(next);
        cur = next;
    }
    return tour;
}

/// 2-opt and Or-opt on an open path, driven by candidate lists and a queue of "dirty" stops
/// (don't-look bits): only stops next to a change are looked at again.
class LocalSearch {
public:
    LocalSearch(const Problem& pr, const std::vector<std::vector<int>>& cand, std::vector<int> tour)
        : m_pr(pr)
        , m_cand(cand)
        , m_tour(std::move(tour))
        , m_pos(m_tour.size())
        , m_queued(m_tour.size(), 0) {
        for (int p = 0; p < size(); ++p)
            m_pos[m_tour[p]] = p;
    }

    void run(int maxPasses, const std::function<bool()>& cancelled) {
        for (int pass = 0; pass < maxPasses; ++pass) {
            if (cancelled && cancelled())
                throw Cancelled();
            const bool twoOpt = phase(&LocalSearch::twoOptFrom);
            const bool orOpt = phase(&LocalSearch::orOptFrom);
            if (!twoOpt && !orOpt)
                break;
        }
    }

    const std::vector<int>& tour() const { return m_tour; }

    double total() const {
        double sum = 0.0;
        for (int p = 0; p + 1 < size(); ++p)
            sum += m_pr.cost(m_tour[p], m_tour[p + 1]);
        return sum;
    }

private:
    int size() const { return static_cast<int>(m_tour.size()); }
    int at(int p) const { return (p < 0 || p >= size()) ? -1 : m_tour[p]; }
    double cost(int a, int b) const { return m_pr.cost(a, b); }

    void touch(int city) {
        if (city >= 0 && !m_queued[city]) {
            m_queued[city] = 1;
            m_queue.push_back(city);
        }
    }

    bool phase(bool (LocalSearch::*improve)(int)) {
        for (int city : m_tour)
            touch(city);
        bool any = false;
        while (!m_queue.empty()) {
            const int city = m_queue.front();
            m_queue.pop_front();
            m_queued[city] = 0;
            while ((this->*improve)(city))
                any = true;
        }
        return any;
    }

    double reverseDelta(int l, int r) const {
        return cost(at(l - 1), at(r)) + cost(at(l), at(r + 1)) - cost(at(l - 1), at(l)) -
               cost(at(r), at(r + 1));
    }

    bool tryReverse(int l, int r) {
        if (l < 0 || r >= size() || l >= r || reverseDelta(l, r) >= -kEps)
            return false;
        for (int c : {at(l - 1), at(l), at(r), at(r + 1)})
            touch(c);
        std::reverse(m_tour.begin() + l, m_tour.begin() + r + 1);
        for (int p = l; p <= r; ++p)
            m_pos[m_tour[p]] = p;
        return true;
    }

    /// Every 2-opt move that gives `a` a cheaper neighbour from its candidates, or makes it an
    /// end of the path; applies the first that improves.
    bool twoOptFrom(int a) {
        for (bool succ : {true, false}) {
            const int i = m_pos[a];
            const double current = cost(a, at(succ ? i + 1 : i - 1));
            for (int c : m_cand[a]) {
                if (current - cost(a, c) <= kEps)
                    break;
                const int j = m_pos[c];
                const bool applied = succ ? (j > i ? tryReverse(i + 1, j) : tryReverse(j + 1, i))
                                          : (j < i ? tryReverse(j, i - 1) : tryReverse(i, j - 1));
                if (applied)
                    return true;
            }
        }
        const int i = m_pos[a];
        return tryReverse(0, i) || tryReverse(i, size() - 1);
    }

    /// Moves the segment [i, i+len) between the stops at positions k and k+1 (k = −1: before
    /// the first), reversed or not.
    void moveSegment(int i, int len, int k, bool reversed) {
        for (int c : {at(i - 1), at(i), at(i + len - 1), at(i + len), at(k), at(k + 1)})
            touch(c);
        int lo = 0;
        int hi = 0;
        if (k >= i + len) {
            std::rotate(m_tour.begin() + i, m_tour.begin() + i + len, m_tour.begin() + k + 1);
            if (reversed)
                std::reverse(m_tour.begin() + k + 1 - len, m_tour.begin() + k + 1);
            lo = i;
            hi = k + 1;
        } else {
            std::rotate(m_tour.begin() + k + 1, m_tour.begin() + i, m_tour.begin() + i + len);
            if (reversed)
                std::reverse(m_tour.begin() + k + 1, m_tour.begin() + k + 1 + len);
            lo = k + 1;
            hi = i + len;
        }
        for (int p = lo; p < hi; ++p)
            m_pos[m_tour[p]] = p;
    }

    bool tryInsert(int i, int len, double removeGain, int k) {
        if (k >= i - 1 && k < i + len) // the edge touches the segment
            return false;
        const int s0 = at(i);
        const int sl = at(i + len - 1);
        const int x = at(k);
        const int y = at(k + 1);
        const double base = cost(x, y);
        const double forward = cost(x, s0) + cost(sl, y) - base;
        const double backward = cost(x, sl) + cost(s0, y) - base;
        const bool reversed = len > 1 && backward < forward;
        if (removeGain - (reversed ? backward : forward) <= kEps)
            return false;
        moveSegment(i, len, k, reversed);
        return true;
    }

    /// Or-opt: the segment of 1..3 stops starting at `a`, moved next to a candidate of either
    /// of its ends or to an end of the path.
    bool orOptFrom(int a) {
        const int i = m_pos[a];
        for (int len = 1; len <= kMaxSegment && i + len <= size(); ++len) {
            const int s0 = at(i);
            const int sl = at(i + len - 1);
            const int p = at(i - 1);
            const int q = at(i + len);
            const double removeGain = cost(p, s0) + cost(sl, q) - cost(p, q);
            if (removeGain <= kEps)
                continue;
            for (int end : {s0, sl}) {
                for (int c : m_cand[end]) {
                    const int j = m_pos[c];
                    if (tryInsert(i, len, removeGain, j) || tryInsert(i, len, removeGain, j - 1))
                        return true;
                }
            }
            if (tryInsert(i, len, removeGain, -1) || tryInsert(i, len, removeGain, size() - 1))
                return true;
        }
        return false;
    }

    const Problem& m_pr;
    const std::vector<std::vector<int>>& m_cand;
    std::vector<int> m_tour;
    std::vector<int> m_pos;
    std::vector<char> m_queued;
    std::deque<int> m_queue;
};

Problem makeProblem(const std::vector<TravelStop>& stops, const TspOptions& options) {
    Problem pr;
    pr.options = options;
    for (const TravelStop& s : stops) {
        pr.points.push_back(transitPoint(s.pose, options.clearanceMm));
        pr.turns.emplace_back(toolRotation(s.pose));
        pr.sets.push_back(s.set);
    }
    return pr;
}

} // namespace

double tspLinkCost(const TravelStop& a, const TravelStop& b, const TspOptions& options) {
    return makeProblem({a, b}, options).cost(0, 1);
}

double tspOrderCost(const std::vector<TravelStop>& order, const TspOptions& options) {
    const Problem pr = makeProblem(order, options);
    double sum = 0.0;
    for (int k = 0; k + 1 < pr.size(); ++k)
        sum += pr.cost(k, k + 1);
    return sum;
}

std::vector<TravelStop> tspOrder(const std::vector<TravelStop>& allStops,
                                 const TspOptions& options, const std::function<bool()>& cancelled) {
    const std::vector<TravelStop> stops = withoutRepeatedPoses(allStops);
    if (stops.size() < 3)
        return stops;
    const Problem pr = makeProblem(stops, options);
    const std::vector<std::vector<int>> cand = candidateLists(pr);
    std::mt19937_64 rng(options.seed); // its output sequence is fixed by the standard
    std::vector<int> best;
    double bestCost = std::numeric_limits<double>::infinity();
    const int restarts = std::max(1, options.restarts);
    for (int r = 0; r < restarts; ++r) {
        const int start = r == 0 ? 0 : static_cast<int>(rng() % stops.size());
        LocalSearch search(pr, cand, nearestNeighbourTour(pr, cand, start));
        search.run(std::max(1, options.maxPasses), cancelled);
        const double total = search.total();
        if (total < bestCost - kEps) {
            bestCost = total;
            best = search.tour();
        }
    }
    std::vector<TravelStop> order;
    order.reserve(stops.size());
    for (int k : best)
        order.push_back(stops[static_cast<std::size_t>(k)]);
    return order;
}

} // namespace geocover::planning
