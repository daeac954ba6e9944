#pragma once

#include "planning/set_cover.h"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace geocover::planning {

/// One round of the row generation: the rows in the LP, CLP's value on them, the certified
/// value of its duals, the rows outside it its cover leaves short, and the seconds so far.
struct RowGenerationRound {
    int round = 0;
    std::size_t rows = 0, shortRows = 0;
    double lp = 0.0, certified = 0.0, seconds = 0.0;
    int status = 0;     ///< CLP's (0: optimal)
    int iterations = 0; ///< CLP's simplex iterations in this round's solve
};

struct RowGenerationOptions {
    double timeLimitS = 600.0; ///< wall seconds for every round together
    int maxRounds = 1000;
    std::size_t initialRows = 2000;  ///< the first LP's rows (rarest seen, then spread)
    std::size_t rowsPerRound = 2000; ///< short rows added a round, most weight × shortfall first
    /// Rows the last optimum leaves slack leave the LP (and come back when short again): the
    /// LP stays the size of what binds.
    bool dropSlackRows = true;
    /// When given (one per element): the first rows are those weighing most in it instead.
    const std::vector<double>* startMultipliers = nullptr;
    std::vector<double>* multipliers = nullptr; ///< gets the best certified λ
    std::function<void(const RowGenerationRound&)> log;
};

struct RowGenerationStats {
    std::vector<RowGenerationRound> rounds;
    double lp = 0.0;    ///< CLP's value on the last rows (to its tolerances; not certified)
    bool exact = false; ///< the last LP's cover reached the target on every row: LP = lp
    double seconds = 0.0;
    std::string stopReason; ///< "exact", "time", "rounds", "solver" or "unreachable target"
};

/// The partial-cover LP (lagrangianLowerBound's) by row generation: solved by CLP's dual
/// simplex on a subset S of the element rows — every other element counted as covered, a
/// relaxation — and S grown by the rows its cover leaves short, warm-started, until none is
/// (then its optimum is the full LP's). Each round's bound is lagrangianValue at the LP's duals
/// (0 off S): certified whatever CLP's tolerances; the largest is returned, −1 when the sets
/// cannot reach the target.
double rowGenerationLowerBound(const SetCoverProblem& problem,
                               const RowGenerationOptions& options = {},
                               RowGenerationStats* stats = nullptr);

} // namespace geocover::planning
