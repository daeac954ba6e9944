// The partial-cover LP by row generation. In the form
//
//     min Σ_s x_s  s.t.  Σ_{s∋e} x_s + u_e ≥ 1 (e ∈ S),  Σ_{e∈S} w_e·u_e ≤ W − 1,  0 ≤ x, u ≤ 1
//
// (u_e = 1 − y_e the part of e left uncovered, W the weight some set holds, target 1), leaving
// out the rows of the elements not in S counts them as covered for free: a relaxation, so its
// optimum LP_S ≤ LP, and LP_S only grows with S. Its duals λ (0 off S) are multipliers of the
// Lagrangian dual of the full LP, whose value at them is LP_S (an LP's partial Lagrangian dual
// is tight at the optimal multipliers) and is computed exactly by lagrangianValue: each round's
// bound is certified, whatever CLP's tolerances. When the relaxed optimum x, with
// y_e = min(1, Σ_{s∋e} x_s) on every element, reaches the target, it is feasible for the full LP
// at the same value: LP_S = LP, the exact LP. Otherwise the rows it leaves short join S.
//
// Warm start: a new row enters with its slack basic and its u_e at 0, a column whose reduced
// cost −π·w_e ≥ 0 (π ≤ 0, the budget row's dual): the old basis stays dual feasible, so dual
// simplex resumes from it with only the new rows to repair.
#include "planning/set_cover_row_generation.h"

#include "seconds_since.h"

#include <ClpSimplex.hpp>
#include <CoinMessageHandler.hpp>
#include <CoinPackedMatrix.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

namespace geocover::planning {
namespace {

// An element counts as short when the cover leaves more than CLP's own tolerance of it.
constexpr double kShort = 1e-7;

// The problem's elements that can count (weight, held by a set), with the sets holding each.
struct Rows {
    std::vector<double> w; ///< per element, in units of the target; 0 where it cannot count
    std::vector<std::uint64_t> offset;
    std::vector<int> containing; ///< sets per element, offset[e] to offset[e + 1]
    double total = 0.0;          ///< W: the weight the sets hold
    std::size_t holders(std::uint32_t e) const { return offset[e + 1] - offset[e]; }
};

Rows rowsOf(const SetCoverProblem& p) {
    const std::size_t n = p.weight.size();
    Rows r;
    r.offset.assign(n + 1, 0);
    for (const auto& set : p.sets)
        for (const std::uint32_t e : set)
            ++r.offset[e + 1];
    for (std::size_t e = 0; e < n; ++e)
        r.offset[e + 1] += r.offset[e];
    r.containing.resize(r.offset[n]);
    std::vector<std::uint64_t> at(r.offset.begin(), r.offset.end() - 1);
    for (std::size_t s = 0; s < p.sets.size(); ++s)
        for (const std::uint32_t e : p.sets[s])
            r.containing[at[e]++] = static_cast<int>(s);
    r.w.assign(n, 0.0);
    for (std::uint32_t e = 0; e < n; ++e)
        if (p.weight[e] > 0.0 && r.holders(e) > 0) {
            r.w[e] = p.weight[e] / p.target;
            r.total += r.w[e];
        }
    return r;
}

// The first rows: the heaviest multipliers when given, else the elements fewest sets see (rims,
// corners: the rows a cover cannot satisfy in passing) for half, the rest spread evenly over
// the elements (which come roughly in surface order).
std::vector<std::uint32_t> firstRows(const Rows& rows, const RowGenerationOptions& options) {
    std::vector<std::uint32_t> all;
    for (std::uint32_t e = 0; e < rows.w.size(); ++e)
        if (rows.w[e] > 0.0)
            all.push_back(e);
    const std::size_t want = std::min(options.initialRows, all.size());
    std::vector<std::uint32_t> picked;
    const std::vector<double>* lambda = options.startMultipliers;
    const auto byRank = [&](auto rankOf, std::size_t count) {
        std::vector<std::uint32_t> ranked = all;
        std::partial_sort(ranked.begin(), ranked.begin() + static_cast<std::ptrdiff_t>(count),
                          ranked.end(), [&](std::uint32_t a, std::uint32_t b) {
                              return rankOf(a) < rankOf(b) || (rankOf(a) == rankOf(b) && a < b);
                          });
        picked.assign(ranked.begin(), ranked.begin() + static_cast<std::ptrdiff_t>(count));
    };
    if (lambda && lambda->size() == rows.w.size())
        byRank([&](std::uint32_t e) { return -(*lambda)[e]; }, want);
    else
        byRank([&](std::uint32_t e) { return rows.holders(e); }, want / 2);
    std::vector<std::uint8_t> taken(rows.w.size(), 0);
    for (const std::uint32_t e : picked)
        taken[e] = 1;
    const std::size_t stride =
        std::max<std::size_t>(1, all.size() / std::max<std::size_t>(1, want));
    for (std::size_t k = 0; k < all.size() && picked.size() < want; k += stride)
        if (!taken[all[k]]) {
            taken[all[k]] = 1;
            picked.push_back(all[k]);
        }
    return picked;
}

// CLP's model of the LP on S: the sets' columns, the budget row (row 0), and per element of S
// a row and its u column, added as S grows.
class RestrictedLp {
public:
    RestrictedLp(int sets, double budget) {
        CoinPackedMatrix matrix(true, 0, 0);
        matrix.setDimensions(1, sets);
        const std::vector<double> lo(static_cast<std::size_t>(sets), 0.0),
            hi(static_cast<std::size_t>(sets), 1.0), obj(static_cast<std::size_t>(sets), 1.0);
        const double rowLo = -COIN_DBL_MAX, rowHi = budget;
        m_lp.loadProblem(matrix, lo.data(), hi.data(), obj.data(), &rowLo, &rowHi);
        m_lp.messageHandler()->setLogLevel(0);
    }

    void add(const Rows& rows, const std::vector<std::uint32_t>& elements) {
        const int first = m_lp.numberRows(), k = static_cast<int>(elements.size());
        std::vector<CoinBigIndex> starts{0};
        std::vector<int> index;
        for (const std::uint32_t e : elements) {
            index.insert(index.end(), rows.containing.begin() + rows.offset[e],
                         rows.containing.begin() + rows.offset[e + 1]);
            starts.push_back(static_cast<CoinBigIndex>(index.size()));
        }
        const std::vector<double> ones(index.size(), 1.0), lo(elements.size(), 1.0),
            hi(elements.size(), COIN_DBL_MAX);
        m_lp.addRows(k, lo.data(), hi.data(), starts.data(), index.data(), ones.data());
        // The u columns: 1 in their own row, w_e in the budget row.
        std::vector<CoinBigIndex> colStarts;
        std::vector<int> colRows;
        std::vector<double> values;
        for (int i = 0; i < k; ++i) {
            colStarts.push_back(static_cast<CoinBigIndex>(colRows.size()));
            colRows.insert(colRows.end(), {0, first + i});
            values.insert(values.end(), {rows.w[elements[static_cast<std::size_t>(i)]], 1.0});
        }
        colStarts.push_back(static_cast<CoinBigIndex>(colRows.size()));
        const std::vector<double> zero(elements.size(), 0.0), one(elements.size(), 1.0);
        const int firstColumn = m_lp.numberColumns();
        m_lp.addColumns(k, zero.data(), one.data(), zero.data(), colStarts.data(), colRows.data(),
                        values.data());
        if (m_lp.statusArray()) // after a solve: keep its basis, the new rows' slacks basic
            for (int i = 0; i < k; ++i) {
                m_lp.setRowStatus(first + i, ClpSimplex::basic);
                m_lp.setColumnStatus(firstColumn + i, ClpSimplex::atLowerBound);
            }
        m_element.insert(m_element.end(), elements.begin(), elements.end());
    }

    int solve(double seconds) {
        m_lp.setMaximumSeconds(std::max(seconds, 1e-3));
        m_lp.setMaximumWallSeconds(std::max(seconds, 1e-3));
        m_lp.dual();
        return m_lp.status();
    }

    // Drops the rows the optimum does not use — slack beyond the tolerance, the slack basic and
    // u_e nonbasic at 0 — with their u columns: the basis stays a basis of what is left, still
    // optimal (primal and dual feasible), so the LP keeps its value and stays near the number of
    // rows a vertex binds instead of growing with every round. Returns their elements.
    std::vector<std::uint32_t> dropSlackRows(int sets) {
        const double* activity = m_lp.primalRowSolution();
        const double* u = m_lp.primalColumnSolution() + sets;
        std::vector<int> rowsOut, columnsOut;
        std::vector<std::uint32_t> dropped, kept;
        for (std::size_t i = 0; i < m_element.size(); ++i) {
            const int row = static_cast<int>(i) + 1, column = sets + static_cast<int>(i);
            if (m_lp.getRowStatus(row) == ClpSimplex::basic &&
                m_lp.getColumnStatus(column) != ClpSimplex::basic && u[i] <= 0.0 &&
                activity[row] > 1.0 + 1e-6) {
                rowsOut.push_back(row);
                columnsOut.push_back(column);
                dropped.push_back(m_element[i]);
            } else {
                kept.push_back(m_element[i]);
            }
        }
        if (!rowsOut.empty())
            m_lp.deleteRowsAndColumns(static_cast<int>(rowsOut.size()), rowsOut.data(),
                                      static_cast<int>(columnsOut.size()), columnsOut.data());
        m_element = std::move(kept);
        return dropped;
    }

    double value() const { return m_lp.objectiveValue(); }
    int iterations() const { return m_lp.numberIterations(); }
    int rowCount() const { return static_cast<int>(m_element.size()); }
    const double* x() const { return m_lp.primalColumnSolution(); }

    // The duals of the element rows as multipliers, one per element of the problem: 0 off S
    // but on the elements no set holds, whose rows y_e ≤ 0 get a multiplier above every other
    // element's per weight (any λ is valid there; this one keeps the knapsack off them).
    std::vector<double> multipliers(const SetCoverProblem& p, const Rows& rows) const {
        std::vector<double> lambda(p.weight.size(), 0.0);
        const double* dual = m_lp.dualRowSolution();
        double dearest = 0.0; // the largest λ_e / w_e
        for (std::size_t i = 0; i < m_element.size(); ++i) {
            const std::uint32_t e = m_element[i];
            lambda[e] = std::abs(dual[i + 1]);
            dearest = std::max(dearest, lambda[e] / p.weight[e]);
        }
        for (std::size_t e = 0; e < lambda.size(); ++e)
            if (p.weight[e] > 0.0 && rows.holders(static_cast<std::uint32_t>(e)) == 0)
                lambda[e] = 2.0 * dearest * p.weight[e] + 1.0;
        return lambda;
    }

private:
    ClpSimplex m_lp;
    std::vector<std::uint32_t> m_element; ///< per row after the budget row: its element
};

// Each element's cover Σ_{s∋e} x_s by the LP's x.
std::vector<double> coverOf(const SetCoverProblem& p, const double* x) {
    std::vector<double> cover(p.weight.size(), 0.0);
    for (std::size_t s = 0; s < p.sets.size(); ++s)
        if (x[s] > 0.0)
            for (const std::uint32_t e : p.sets[s])
                cover[e] += x[s];
    return cover;
}

// The short rows off S, most weight × shortfall first, and whether x reaches the target with
// every element's y = min(1, cover) (then the LP on S is the full LP).
struct Separation {
    std::vector<std::pair<double, std::uint32_t>> shortRows; // (−w·shortfall, element)
    bool reaches = false;
};

Separation separate(const Rows& rows, const std::vector<double>& cover,
                    const std::vector<std::uint8_t>& inS) {
    Separation out;
    double covered = 0.0;
    for (std::uint32_t e = 0; e < rows.w.size(); ++e) {
        if (!(rows.w[e] > 0.0))
            continue;
        covered += rows.w[e] * std::min(1.0, cover[e]);
        if (!inS[e] && cover[e] < 1.0 - kShort)
            out.shortRows.emplace_back(-rows.w[e] * (1.0 - cover[e]), e);
    }
    out.reaches = out.shortRows.empty() || covered >= 1.0 - 1e-9;
    return out;
}

std::vector<std::uint32_t> mostShort(Separation& s, std::size_t count) {
    count = std::min(count, s.shortRows.size());
    std::partial_sort(s.shortRows.begin(), s.shortRows.begin() + static_cast<std::ptrdiff_t>(count),
                      s.shortRows.end());
    std::vector<std::uint32_t> out;
    for (std::size_t k = 0; k < count; ++k)
        out.push_back(s.shortRows[k].second);
    return out;
}

} // namespace

double rowGenerationLowerBound(const SetCoverProblem& problem, const RowGenerationOptions& options,
                               RowGenerationStats* stats) {
    const auto began = std::chrono::steady_clock::now();
    RowGenerationStats local;
    RowGenerationStats& report = stats ? *stats : local;
    report = {};
    if (!(problem.target > 0.0)) {
        report.stopReason = "exact";
        report.exact = true;
        return 0.0;
    }
    const Rows rows = rowsOf(problem);
    if (rows.total < 1.0 - 1e-12) {
        report.stopReason = "unreachable target";
        return -1.0;
    }
    RestrictedLp lp(static_cast<int>(problem.sets.size()), std::max(0.0, rows.total - 1.0));
    std::vector<std::uint8_t> inS(problem.weight.size(), 0);
    std::vector<std::uint32_t> adding = firstRows(rows, options);
    double best = -std::numeric_limits<double>::infinity();
    report.stopReason = "rounds";
    for (int round = 0; round < options.maxRounds; ++round) {
        const double left = options.timeLimitS - detail::secondsSince(began);
        if (round > 0 && left <= 0.0) {
            report.stopReason = "time";
            break;
        }
        for (const std::uint32_t e : adding)
            inS[e] = 1;
        lp.add(rows, adding);
        const int status = lp.solve(left);
        // Dual simplex keeps its duals feasible, so even a stopped solve's λ is a bound.
        std::vector<double> lambda = lp.multipliers(problem, rows);
        const double certified = lagrangianValue(problem, lambda);
        if (certified > best) {
            best = certified;
            if (options.multipliers)
                *options.multipliers = std::move(lambda);
        }
        Separation cut = separate(rows, coverOf(problem, lp.x()), inS);
        report.lp = lp.value();
        report.rounds.push_back({round, static_cast<std::size_t>(lp.rowCount()),
                                 cut.shortRows.size(), lp.value(), certified,
                                 detail::secondsSince(began), status, lp.iterations()});
        if (options.log)
            options.log(report.rounds.back());
        if (status != 0) {
            report.stopReason = status == 3 ? "time" : "solver";
            break;
        }
        if (cut.reaches) {
            report.exact = true;
            report.stopReason = "exact";
            break;
        }
        adding = mostShort(cut, options.rowsPerRound);
        if (options.dropSlackRows)
            for (const std::uint32_t e : lp.dropSlackRows(static_cast<int>(problem.sets.size())))
                inS[e] = 0;
    }
    report.seconds = detail::secondsSince(began);
    return best;
}

} // namespace geocover::planning
