#pragma once

#include "report/report_data.h"

namespace geocover::report {

/// The report's plugin list from a plugin manager's records (the state named by the
/// manager's own pluginStateName, found next to the record type). A template so this library
/// needs no link to the host that loads plugins: the CLI and the GUI pass their manager's.
template <class Records> std::vector<PluginEntry> pluginEntries(const Records& records) {
    std::vector<PluginEntry> entries;
    for (const auto& record : records)
        entries.push_back(
            {record.meta.id, record.meta.kind, record.meta.version, pluginStateName(record.state)});
    return entries;
}

} // namespace geocover::report
