#pragma once

namespace geocover::cli {

class CliContext;

int runPluginsCommand(CliContext& context);
int runSampleCommand(CliContext& context);
int runInfoCommand(CliContext& context);
int runTraceCommand(CliContext& context);
int runPlanCommand(CliContext& context);
int runAutoCommand(CliContext& context);
int runCoverageCommand(CliContext& context);
int runFillCommand(CliContext& context);
int runPruneCommand(CliContext& context);
int runResultsCommand(CliContext& context);
int runTravelCommand(CliContext& context);
int runExportCommand(CliContext& context);
int runProjectCommand(CliContext& context);
int runDemoCommand(CliContext& context);
int runReportCommand(CliContext& context);

} // namespace geocover::cli
