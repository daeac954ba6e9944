// The partial-cover LP by row generation against known answers: CLP's LP on every row, brute
// force and CBC's optimum; each round's certified bound below the LP and rising.

#include "planning/set_cover.h"
#include "planning/set_cover_row_generation.h"
#include "set_cover_instances.h"

#include <QTest>
#include <cmath>
#include <random>

using namespace geocover::planning;
using geocover::testing::bruteForce;
using geocover::testing::mixedProblem;
using geocover::testing::randomProblem;

namespace {

// Every round's certified bound at most the LP (to CLP's tolerances) and never below the last
// one's by more than them: the LP on more rows can only be larger.
bool roundsRiseBelow(const RowGenerationStats& stats, double lp) {
    double last = -1e300;
    for (const RowGenerationRound& r : stats.rounds) {
        if (r.certified > lp + 1e-6 * std::max(1.0, lp) ||
            r.certified < last - 1e-6 * std::max(1.0, std::abs(last)))
            return false;
        last = r.certified;
    }
    return true;
}

} // namespace

class TestSetCoverRowGeneration : public QObject {
    Q_OBJECT
private slots:
    void oddCycleHasItsHalfIntegralLp() {
        // Seven elements on a cycle, each set two neighbours: the LP is 7/2 (every x = 1/2),
        // the optimum 4. From one row, rows are added until all seven are in or implied.
        SetCoverProblem cycle;
        cycle.weight.assign(7, 1.0);
        for (std::uint32_t e = 0; e < 7; ++e)
            cycle.sets.push_back({std::min(e, (e + 1) % 7), std::max(e, (e + 1) % 7)});
        cycle.target = 7;
        RowGenerationOptions options;
        options.initialRows = 1;
        options.rowsPerRound = 1;
        std::vector<double> lambda;
        options.multipliers = &lambda;
        RowGenerationStats stats;
        const double bound = rowGenerationLowerBound(cycle, options, &stats);
        QVERIFY(std::abs(bound - 3.5) < 1e-6);
        QVERIFY(stats.exact);
        QCOMPARE(stats.stopReason, std::string("exact"));
        QVERIFY(stats.rounds.size() > 1);
        QVERIFY(roundsRiseBelow(stats, 3.5));
        QVERIFY(std::abs(lagrangianValue(cycle, lambda) - bound) < 1e-12);
    }

    void equalsTheFullLpOnRandomInstances() {
        // Full and partial targets, a few heavy elements; rows added a few at a time so that
        // most instances take several rounds.
        std::mt19937 rng(21);
        int severalRounds = 0;
        for (int trial = 0; trial < 80; ++trial) {
            const SetCoverProblem p = mixedProblem(rng, trial, 4 + trial % 9, 8 + trial % 13);
            const double lp = setCoverLowerBound(p);
            const std::size_t optimum = bruteForce(p);
            RowGenerationOptions options;
            options.initialRows = 1 + static_cast<std::size_t>(trial % 3);
            options.rowsPerRound = 1 + static_cast<std::size_t>(trial % 4);
            options.dropSlackRows = trial % 2 == 0; // both ways: the same LP
            RowGenerationStats stats;
            const double bound = rowGenerationLowerBound(p, options, &stats);
            const QString what = QString("trial %1: row generation %2, LP %3, optimum %4")
                                     .arg(trial)
                                     .arg(bound)
                                     .arg(lp)
                                     .arg(optimum);
            QVERIFY2(stats.exact, qPrintable(what));
            QVERIFY2(std::abs(bound - lp) <= 1e-6 * lp, qPrintable(what));
            QVERIFY2(bound <= static_cast<double>(optimum) + 1e-9, qPrintable(what));
            QVERIFY2(roundsRiseBelow(stats, lp), qPrintable(what));
            severalRounds += stats.rounds.size() > 1 ? 1 : 0;
        }
        QVERIFY(severalRounds > 40);
    }

    void staysBelowCbcsOptimum() {
        std::mt19937 rng(22);
        for (int trial = 0; trial < 8; ++trial) {
            const SetCoverProblem p = randomProblem(rng, 30, 80, trial % 2 ? 0.95 : 1.0);
            const SetCoverSolution exact =
                exactCover(p, swapImprove(p, pruneCover(p, lazyGreedyCover(p))), 30.0);
            QVERIFY(exact.optimal);
            RowGenerationOptions options;
            options.initialRows = 5;
            options.rowsPerRound = 5;
            RowGenerationStats stats;
            const double bound = rowGenerationLowerBound(p, options, &stats);
            const double lp = setCoverLowerBound(p);
            QVERIFY(bound <= static_cast<double>(exact.chosen.size()) + 1e-9);
            QVERIFY(std::abs(bound - lp) <= 1e-6 * lp);
            QVERIFY(roundsRiseBelow(stats, lp));
            // Started from the rows the LP's own multipliers weigh most: exact as well.
            std::vector<double> lambda;
            options.multipliers = &lambda;
            rowGenerationLowerBound(p, options);
            RowGenerationOptions warm = options;
            warm.startMultipliers = &lambda;
            warm.multipliers = nullptr;
            RowGenerationStats warmStats;
            QVERIFY(std::abs(rowGenerationLowerBound(p, warm, &warmStats) - lp) <= 1e-6 * lp);
            QVERIFY(warmStats.exact);
        }
    }

    void limitsAndUnreachableTargets() {
        std::mt19937 rng(23);
        const SetCoverProblem p = randomProblem(rng, 20, 60, 1.0);
        const double lp = setCoverLowerBound(p);
        // No time: the first round still runs, its bound is valid and not exact.
        RowGenerationOptions options;
        options.initialRows = 2;
        options.rowsPerRound = 2;
        options.timeLimitS = 0.0;
        RowGenerationStats stats;
        const double once = rowGenerationLowerBound(p, options, &stats);
        QCOMPARE(stats.rounds.size(), std::size_t(1));
        QVERIFY(!stats.exact);
        QVERIFY(once <= lp + 1e-9 * lp && once >= 0.0);
        options.timeLimitS = 60.0;
        options.maxRounds = 2;
        rowGenerationLowerBound(p, options, &stats);
        QCOMPARE(stats.rounds.size(), std::size_t(2));
        QCOMPARE(stats.stopReason, std::string("rounds"));
        // Unreachable: said; no target: 0.
        SetCoverProblem q;
        q.weight = {1, 1, 1};
        q.sets = {{0}, {1}};
        q.target = 2.5;
        QVERIFY(rowGenerationLowerBound(q, {}, &stats) < 0);
        QCOMPARE(stats.stopReason, std::string("unreachable target"));
        q.target = 2.0;
        QVERIFY(std::abs(rowGenerationLowerBound(q) - 2.0) < 1e-6);
        q.target = 0.0;
        QCOMPARE(rowGenerationLowerBound(q), 0.0);
    }
};

QTEST_APPLESS_MAIN(TestSetCoverRowGeneration)
#include "test_set_cover_row_generation.moc"
