#pragma once

#include "report_data.h"

namespace geocover::report {

/// The report's plugin list from a plugin manager's records. A template so this library needs
/// no link to the host that loads plugins (the CLI and the GUI each pass their manager's).
template <class Records, class StateName>
std::vector<PluginEntry> pluginEntries(const Records& records, StateName stateName) {
    std::vector<PluginEntry> entries;
    for (const auto& record : records)
        entries.push_back(
            {record.meta.id, record.meta.kind, record.meta.version, stateName(record.state)});
    return entries;
}

} // namespace geocover::report
