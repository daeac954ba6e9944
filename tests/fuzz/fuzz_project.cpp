// libFuzzer target: the .cppproj loader (document::projectFromBytes): JSON, the embedded mesh
// (base64, zlib), the PanelMesh built from it, sessions with start points, saved sets, and
// criterion parameters checked through a small in-test CriterionProvider.

#include "document/criterion_provider.h"
#include "document/project_json.h"
#include "fuzz_support.h"
#include "pluginapi/parameter_schema.h"

#include <QByteArray>
#include <QString>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

using namespace geocover;

/// The two built-in criteria's ids and schemas, validated as the plugins validate them, without
/// loading plugins into the fuzzer; create() is never reached by loading a project.
class FuzzCriteria final : public document::CriterionProvider {
public:
    QStringList ids() const override {
        return {QStringLiteral("direct"), QStringLiteral("indirect")};
    }

    QVariantMap validate(const QString& id, const QVariantMap& values) const override {
        return pluginapi::validateParameters(schema(id), values, id);
    }

    std::unique_ptr<planning::StoppageCriterion> create(const QString& id,
                                                        const QVariantMap&) const override {
        throw InputError("fuzz: criterion '" + id.toStdString() + "' cannot be created here");
    }

private:
    static pluginapi::ParameterSchema schema(const QString& id) {
        using namespace pluginapi::param;
        // The real plugins' schemas (plugins/criteria), so their saved parameters pass.
        if (id == QLatin1String("direct"))
            return {number("rmin", 0.8, 0.0, 10.0, "", QStringLiteral("fraction of the step")),
                    number("rmax", 1.2, 0.0, 10.0, "", QStringLiteral("fraction of the step"))};
        if (id == QLatin1String("indirect"))
            return {number("theta_n", 60.0, 0.0, 180.0, "deg", QStringLiteral("normal angle"))};
        throw InputError("unknown criterion '" + id.toStdString() + "'");
    }
};

const QString kSource = QStringLiteral("fuzz.cppproj");

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const FuzzCriteria criteria;
    const QByteArray bytes =
        QByteArray::fromRawData(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    document::ProjectData project;
    try {
        QString autosaveOf;
        project = document::projectFromBytes(bytes, kSource, &criteria, &autosaveOf);
    } catch (const InputError& error) {
        fuzz::checkRefusal(error, kSource.toStdString());
        return 0;
    }
    // A project that loads must save and load again (Save and autosave do exactly this): a
    // refusal here is a finding, not a refusal.
    try {
        document::projectFromBytes(document::projectToBytes(project), kSource, &criteria);
    } catch (const InputError& error) {
        std::fprintf(stderr, "a loaded project does not load again once saved: %s\n", error.what());
        std::abort();
    }
    fuzz::note("accepted: " + std::to_string(project.sessions.size()) + " sessions, " +
               std::to_string(project.sets.size()) + " sets");
    return 0;
}
