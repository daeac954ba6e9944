// libFuzzer target: the plugin metadata check (host::parsePluginMetadataJson), which reads
// what a plugin says about itself before any of its code runs.

#include "fuzz_support.h"
#include "host/metadata_check.h"

#include <QByteArray>
#include <QJsonDocument>
#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const QByteArray bytes =
        QByteArray::fromRawData(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    try {
        const auto meta = geocover::host::parsePluginMetadataJson(bytes);
        geocover::fuzz::note("accepted: " + meta.kind.toStdString() + " " + meta.id.toStdString());
    } catch (const geocover::InputError& error) {
        geocover::fuzz::checkRefusal(error, {}); // reasons stand beside the plugin's file name
    }
    // A refused plugin is still listed with what it says: that path must not fail either.
    const QJsonDocument doc = QJsonDocument::fromJson(bytes);
    if (doc.isObject())
        geocover::host::readPluginMetadataUnchecked(doc.object());
    return 0;
}
