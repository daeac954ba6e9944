// The exact side of the set cover: the LP relaxation (CLP) as a lower bound and branch and cut
// (CBC) for the optimum. Columns x_s (candidate s chosen) and y_e (element e counted); rows
// y_e − Σ_{s ∋ e} x_s ≤ 0 and Σ w_e·y_e ≥ target. Weights are scaled so the target is 1.
#include "planning/set_cover.h"
#include "seconds_since.h"

#include <CbcModel.hpp>
#include <ClpSimplex.hpp>
#include <CoinMessageHandler.hpp>
#include <CoinPackedMatrix.hpp>
#include <OsiClpSolverInterface.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

namespace geocover::planning {
namespace {

// The model of the problem in `solver`; x columns first, then y.
// `slackPrice` > 0: each counted element's y earns that much per unit of its (scaled) weight,
// less than half a set in all, so among the fewest sets the one covering most is preferred.
void loadModel(const SetCoverProblem& p, OsiClpSolverInterface& solver, double slackPrice = 0.0) {
    const int nx = static_cast<int>(p.sets.size());
    const int ny = static_cast<int>(p.weight.size());
    const double scale = p.target > 0.0 ? 1.0 / p.target : 1.0;
    CoinPackedMatrix matrix(false, 0, 0); // row-ordered
    matrix.setDimensions(0, nx + ny);
    std::vector<std::vector<int>> rowIdx(static_cast<std::size_t>(ny));
    for (int s = 0; s < nx; ++s)
        for (const std::uint32_t e : p.sets[static_cast<std::size_t>(s)])
            rowIdx[e].push_back(s);
    std::vector<double> rowLo, rowHi;
    for (int e = 0; e < ny; ++e) {
        std::vector<int> idx = rowIdx[static_cast<std::size_t>(e)];
        std::vector<double> val(idx.size(), -1.0);
        idx.push_back(nx + e);
        val.push_back(1.0);
        matrix.appendRow(static_cast<int>(idx.size()), idx.data(), val.data());
        rowLo.push_back(-COIN_DBL_MAX);
        rowHi.push_back(0.0);
    }
    std::vector<int> idx;
    std::vector<double> val;
    for (int e = 0; e < ny; ++e) {
        idx.push_back(nx + e);
        val.push_back(p.weight[static_cast<std::size_t>(e)] * scale);
    }
    matrix.appendRow(static_cast<int>(idx.size()), idx.data(), val.data());
    rowLo.push_back(p.target > 0.0 ? 1.0 - 1e-9 : 0.0);
    rowHi.push_back(COIN_DBL_MAX);
    std::vector<double> colLo(static_cast<std::size_t>(nx + ny), 0.0);
    std::vector<double> colHi(static_cast<std::size_t>(nx + ny), 1.0);
    std::vector<double> obj(static_cast<std::size_t>(nx + ny), 0.0);
    std::fill(obj.begin(), obj.begin() + nx, 1.0);
    for (int e = 0; e < ny; ++e)
        obj[static_cast<std::size_t>(nx + e)] =
            -slackPrice * p.weight[static_cast<std::size_t>(e)] * scale;
    solver.loadProblem(matrix, colLo.data(), colHi.data(), obj.data(), rowLo.data(), rowHi.data());
    solver.messageHandler()->setLogLevel(0);
    solver.getModelPtr()->messageHandler()->setLogLevel(0);
}

// CLP's own limit on a solve: its wall clock as well as its CPU clock (summed over the process's
// threads, so it runs out early while others work), and never zero or negative, which CLP
// reads as no limit at all.
void limitClp(OsiClpSolverInterface& solver, double seconds) {
    const double limit = std::max(seconds, 1e-3);
    solver.getModelPtr()->setMaximumSeconds(limit);
    solver.getModelPtr()->setMaximumWallSeconds(limit);
}

} // namespace

double setCoverLowerBound(const SetCoverProblem& problem, double timeLimitS) {
    if (problem.sets.empty())
        return problem.target > 0.0 ? -1.0 : 0.0;
    OsiClpSolverInterface solver;
    loadModel(problem, solver);
    limitClp(solver, timeLimitS);
    solver.setHintParam(OsiDoPresolveInInitial, true, OsiHintDo);
    solver.setHintParam(OsiDoDualInInitial, true, OsiHintDo);
    solver.initialSolve();
    if (!solver.isProvenOptimal())
        return -1.0;
    return solver.getObjValue();
}

// The packing bound. For a price μ ≥ 0 on the target row, the dual of the partial-cover LP
// restricted to that μ is the packing LP
//
//     P(μ) = max Σ_e z_e  s.t.  Σ_{e∈s} z_e ≤ 1 (every set s),  0 ≤ z_e ≤ μ·w_e,
//
// and LP = max_μ P(μ) − μ·(W − 1), W = Σ w_e over the elements some set holds (target 1). Its
// rows are the sets, not the elements: a basis of thousands, not of a hundred thousand, which
// is what made CLP take half an hour on the original form. The value P(μ) − μ(W − 1) is
// concave in μ, with slope (weight the penalised cover leaves out) − (W − 1), so μ is found by
// bisection on that slope's sign, each LP warm-started from the last basis. Whatever CLP
// returns, the bound reported is lagrangianValue at λ = z (a packing, so no reduced cost is
// negative and L(λ) is the knapsack alone, ≥ Σ z − μ(W − 1) by the knapsack's own duality):
// certified whatever the solver's tolerances, stopping point or accuracy.
double packingLowerBound(const SetCoverProblem& problem, const PackingBoundOptions& options,
                         PackingBoundStats* stats) {
    const auto began = std::chrono::steady_clock::now();
    PackingBoundStats local;
    PackingBoundStats& report = stats ? *stats : local;
    report = {};
    const std::size_t n = problem.weight.size(), m = problem.sets.size();
    if (!(problem.target > 0.0))
        return 0.0;
    // Columns: the elements with weight that some set holds.
    std::vector<int> column(n, -1);
    std::vector<std::uint32_t> element;
    std::vector<double> w;
    for (const auto& set : problem.sets)
        for (const std::uint32_t e : set)
            if (column[e] < 0 && problem.weight[e] > 0.0) {
                column[e] = 0;
            }
    double total = 0.0;
    for (std::uint32_t e = 0; e < n; ++e)
        if (column[e] == 0) {
            column[e] = static_cast<int>(element.size());
            element.push_back(e);
            w.push_back(problem.weight[e] / problem.target);
            total += w.back();
        }
    if (total < 1.0 - 1e-12)
        return -1.0; // the sets together miss the target
    const int cols = static_cast<int>(element.size());
    CoinPackedMatrix matrix(false, 0, 0); // row-ordered: one row per set
    matrix.setDimensions(0, cols);
    std::vector<int> idx;
    std::vector<double> ones;
    for (const auto& set : problem.sets) {
        idx.clear();
        for (const std::uint32_t e : set)
            if (problem.weight[e] > 0.0)
                idx.push_back(column[e]);
        ones.assign(idx.size(), 1.0);
        matrix.appendRow(static_cast<int>(idx.size()), idx.data(), ones.data());
    }
    std::vector<double> colLo(static_cast<std::size_t>(cols), 0.0), colHi(w.size(), 0.0),
        obj(w.size(), 1.0), rowLo(m, -COIN_DBL_MAX), rowHi(m, 1.0);
    ClpSimplex lp;
    lp.messageHandler()->setLogLevel(options.logLevel);
    lp.loadProblem(matrix, colLo.data(), colHi.data(), obj.data(), rowLo.data(), rowHi.data());
    lp.setOptimizationDirection(-1.0); // maximise
    // A first price: the area bound's, 1 / the heaviest set (a uniform z = μ·w packs then).
    double heaviest = 0.0;
    for (const auto& set : problem.sets) {
        double sw = 0.0;
        for (const std::uint32_t e : set)
            sw += problem.weight[e] > 0.0 ? problem.weight[e] / problem.target : 0.0;
        heaviest = std::max(heaviest, sw);
    }
    double mu = options.startPrice > 0.0 ? options.startPrice : 2.0 / heaviest;
    double lo = 0.0, hi = std::numeric_limits<double>::infinity();
    double best = -std::numeric_limits<double>::infinity();
    std::vector<double> lambda(n, 0.0);
    // Elements in no set: any λ is valid; a large one keeps the knapsack off them.
    for (std::size_t e = 0; e < n; ++e)
        if (column[e] < 0)
            lambda[e] = static_cast<double>(m) + 1.0;
    report.stopReason = "solves";
    for (int solve = 0; solve < options.maxSolves; ++solve) {
        const double left = options.timeLimitS - detail::secondsSince(began);
        if (solve > 0 && left <= 0.0) {
            report.stopReason = "time";
            break;
        }
        for (int c = 0; c < cols; ++c)
            lp.setColumnUpper(c, mu * w[static_cast<std::size_t>(c)]);
        lp.setMaximumSeconds(std::max(1.0, left));
        if (options.algorithm == PackingBoundOptions::Algorithm::Barrier)
            lp.barrier(false);
        else if (solve == 0 && options.algorithm == PackingBoundOptions::Algorithm::Primal)
            lp.primal();
        else
            lp.dual(); // new bounds keep the last basis dual feasible: a warm start
        ++report.solves;
        const double* z = lp.primalColumnSolution();
        const double* x = lp.dualRowSolution();
        for (int c = 0; c < cols; ++c)
            lambda[element[static_cast<std::size_t>(c)]] = std::max(0.0, z[c]);
        const double value = lagrangianValue(problem, lambda);
        if (value > best) {
            best = value;
            report.price = mu;
            if (options.multipliers)
                *options.multipliers = lambda;
        }
        report.lp = std::max(report.lp, lp.objectiveValue() - mu * (total - 1.0));
        // The slope: the weight the penalised cover x (the rows' duals) leaves out, less W − 1.
        // The same x, clipped to [0, 1], is a fractional cover: where it reaches the target,
        // Σ x is an upper bound on the LP (checked here, not taken from CLP).
        std::vector<double> coverOf(static_cast<std::size_t>(cols), 0.0);
        double size = 0.0;
        for (std::size_t s = 0; s < m; ++s) {
            const double xs = std::min(1.0, std::abs(x[s]));
            size += xs;
            if (xs > 0.0)
                for (const std::uint32_t e : problem.sets[s])
                    if (column[e] >= 0)
                        coverOf[static_cast<std::size_t>(column[e])] += xs;
        }
        double leftOut = 0.0;
        for (int c = 0; c < cols; ++c)
            leftOut += w[static_cast<std::size_t>(c)] *
                       std::max(0.0, 1.0 - coverOf[static_cast<std::size_t>(c)]);
        if (total - leftOut >= 1.0 - 1e-12)
            report.upper = std::min(report.upper, size);
        const double slope = leftOut - (total - 1.0);
        if (options.log)
            options.log(solve, mu, lp.objectiveValue() - mu * (total - 1.0), value, slope,
                        detail::secondsSince(began), lp.status());
        if (slope > 0.0)
            lo = mu;
        else
            hi = mu;
        if (std::isinf(hi))
            mu *= 2.0;
        else if (lo == 0.0)
            mu *= 0.5;
        else if (hi / lo < 1.0 + options.priceTolerance) {
            report.stopReason = "converged";
            break;
        } else
            mu = std::sqrt(lo * hi);
    }
    report.seconds = detail::secondsSince(began);
    return best;
}

SetCoverSolution exactCover(const SetCoverProblem& problem, const SetCoverSolution& incumbent,
                            double timeLimitS, bool mostCovered) {
    SetCoverSolution best = incumbent;
    best.optimal = false;
    if (problem.sets.empty())
        return best;
    OsiClpSolverInterface solver;
    double total = 0.0;
    for (const double w : problem.weight)
        total += w;
    const double scaledTotal = problem.target > 0.0 ? total / problem.target : total;
    loadModel(problem, solver, mostCovered && scaledTotal > 0.0 ? 0.4 / scaledTotal : 0.0);
    const int nx = static_cast<int>(problem.sets.size());
    const int ny = static_cast<int>(problem.weight.size());
    for (int s = 0; s < nx; ++s)
        solver.setInteger(s);
    // The root LP too (CBC's limit is checked between its own steps only).
    limitClp(solver, timeLimitS);
    CbcModel model(solver);
    model.setLogLevel(0);
    model.messageHandler()->setLogLevel(0);
    model.setUseElapsedTime(true);
    model.setMaximumSeconds(timeLimitS);
    if (incumbent.reachedTarget) {
        // The incumbent as a start: x from its choice, y = covered by it.
        std::vector<double> start(static_cast<std::size_t>(nx + ny), 0.0);
        for (const std::uint32_t s : incumbent.chosen) {
            start[s] = 1.0;
            for (const std::uint32_t e : problem.sets[s])
                start[static_cast<std::size_t>(nx) + e] = 1.0;
        }
        double value = static_cast<double>(incumbent.chosen.size()); // its objective
        for (int c = nx; c < nx + ny; ++c)
            value += solver.getObjCoefficients()[c] * start[static_cast<std::size_t>(c)];
        model.setBestSolution(start.data(), nx + ny, value, true);
    }
    model.branchAndBound();
    const double* x = model.bestSolution();
    if (!x)
        return best;
    std::vector<std::uint32_t> chosen;
    for (int s = 0; s < nx; ++s)
        if (x[s] > 0.5)
            chosen.push_back(static_cast<std::uint32_t>(s));
    const double covered = coveredWeight(problem, chosen);
    const bool reached = covered >= problem.target * (1.0 - 1e-7);
    if (reached && (!best.reachedTarget || chosen.size() <= best.chosen.size())) {
        best.chosen = std::move(chosen);
        best.coveredWeight = covered;
        best.reachedTarget = true;
    }
    best.optimal = model.isProvenOptimal() && best.reachedTarget &&
                   best.chosen.size() <= static_cast<std::size_t>(std::llround(model.getObjValue()));
    return best;
}

} // namespace geocover::planning
