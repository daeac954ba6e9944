// The exact side of the set cover: the LP relaxation (CLP) as a lower bound and branch and cut
// (CBC) for the optimum. Columns x_s (candidate s chosen) and y_e (element e counted); rows
// y_e − Σ_{s ∋ e} x_s ≤ 0 and Σ w_e·y_e ≥ target. Weights are scaled so the target is 1.
#include "planning/set_cover.h"

#include <CbcModel.hpp>
#include <CoinPackedMatrix.hpp>
#include <CoinMessageHandler.hpp>
#include <OsiClpSolverInterface.hpp>

#include <cmath>
#include <vector>

namespace geocover::planning {
namespace {

// The model of the problem in `solver`; x columns first, then y.
void loadModel(const SetCoverProblem& p, OsiClpSolverInterface& solver) {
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
    solver.loadProblem(matrix, colLo.data(), colHi.data(), obj.data(), rowLo.data(), rowHi.data());
    solver.messageHandler()->setLogLevel(0);
    solver.getModelPtr()->messageHandler()->setLogLevel(0);
}

} // namespace

double setCoverLowerBound(const SetCoverProblem& problem, double timeLimitS) {
    if (problem.sets.empty())
        return problem.target > 0.0 ? -1.0 : 0.0;
    OsiClpSolverInterface solver;
    loadModel(problem, solver);
    solver.getModelPtr()->setMaximumSeconds(timeLimitS);
    solver.setHintParam(OsiDoPresolveInInitial, true, OsiHintDo);
    solver.setHintParam(OsiDoDualInInitial, true, OsiHintDo);
    solver.initialSolve();
    if (!solver.isProvenOptimal())
        return -1.0;
    return solver.getObjValue();
}

SetCoverSolution exactCover(const SetCoverProblem& problem, const SetCoverSolution& incumbent,
                            double timeLimitS) {
    SetCoverSolution best = incumbent;
    best.optimal = false;
    if (problem.sets.empty())
        return best;
    OsiClpSolverInterface solver;
    loadModel(problem, solver);
    const int nx = static_cast<int>(problem.sets.size());
    const int ny = static_cast<int>(problem.weight.size());
    for (int s = 0; s < nx; ++s)
        solver.setInteger(s);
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
        model.setBestSolution(start.data(), nx + ny, static_cast<double>(incumbent.chosen.size()),
                              true);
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
