#include "cad_reader.h"

#include "geometry/error.h"
#include "planning/cancel.h"

#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Reader.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <Message_ProgressRange.hxx>
#include <QFile>
#include <QFileInfo>
#include <STEPControl_Controller.hxx>
#include <STEPControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <XSControl_Reader.hxx>
#include <fstream>
#include <mutex>

namespace geocover::plugins::step {

namespace {

[[noreturn]] void fail(const QString& path, const QString& reason) {
    throw InputError((filePrefix(path) + reason).toStdString());
}

// OpenCASCADE's data exchange keeps its settings in process-wide statics (Interface_Static,
// the unit in UnitsMethods, the controller registry), and every transfer writes the session
// unit back into UnitsMethods. So: register the translators once, and let one translation run
// at a time.
// Tessellation, the expensive part, works on the caller's own shape and runs in parallel.
std::mutex& translationMutex() {
    static std::mutex mutex;
    return mutex;
}

void configureOcctOnce() {
    static std::once_flag once;
    std::call_once(once, [] {
        // The console statistics OCCT prints for every file are noise on the CLI's stderr.
        Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
        STEPControl_Controller::Init();
        IGESControl_Controller::Init();
    });
}

void checkFile(const QString& path) {
    const QFileInfo info(path);
    if (!info.exists())
        fail(path, QStringLiteral("no such file"));
    if (info.isDir())
        fail(path, QStringLiteral("is a directory, not a file"));
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        fail(path, QStringLiteral("cannot be opened: ") + file.errorString());
    if (info.size() == 0)
        fail(path, QStringLiteral("the file is empty"));
}

// STEP Part 21 files open with this magic; checking it gives a clear message for a file that
// merely has the extension instead of a parser's complaint about line 1. Returns the length of
// a UTF-8 byte order mark to skip (some exporters write one; OpenCASCADE's parser chokes on it).
std::streamoff checkStepHeader(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        fail(path, QStringLiteral("cannot be opened: ") + file.errorString());
    QByteArray head = file.read(256);
    const std::streamoff bom = head.startsWith("\xEF\xBB\xBF") ? 3 : 0;
    head.remove(0, bom);
    if (!head.trimmed().startsWith("ISO-10303-21"))
        fail(path, QStringLiteral("not a STEP file (it does not start with ISO-10303-21;)"));
    return bom;
}

QString readStatusReason(IFSelect_ReturnStatus status, const char* formatName) {
    switch (status) {
    case IFSelect_RetVoid:
        return QStringLiteral("holds no %1 data").arg(QLatin1String(formatName));
    case IFSelect_RetFail:
        return QStringLiteral("could not be read as %1").arg(QLatin1String(formatName));
    default:
        return QStringLiteral("is not a valid %1 file").arg(QLatin1String(formatName));
    }
}

void readInto(XSControl_Reader& reader, const QString& path, const char* formatName,
              std::streamoff skip = 0) {
    const QByteArray nativePath = QFile::encodeName(path);
    IFSelect_ReturnStatus status = IFSelect_RetError;
    if (skip == 0) {
        status = reader.ReadFile(nativePath.constData());
    } else {
        std::ifstream stream(nativePath.constData(), std::ios::binary);
        stream.seekg(skip);
        status = reader.ReadStream(nativePath.constData(), stream);
    }
    if (status != IFSelect_RetDone)
        fail(path, readStatusReason(status, formatName));
}

TopoDS_Shape transferAll(XSControl_Reader& reader, const QString& path, const char* formatName,
                         const Message_ProgressRange& range) {
    const int transferred = reader.TransferRoots(range);
    // A transfer broken off by Cancel returns what it has: not the file's fault.
    if (range.UserBreak())
        throw planning::Cancelled();
    if (transferred == 0 || reader.NbShapes() == 0)
        fail(path,
             QStringLiteral("no geometry found in the %1 file").arg(QLatin1String(formatName)));
    TopoDS_Shape shape = reader.OneShape();
    // A junk IGES file "reads" fine and transfers nothing useful: only this check catches it.
    if (shape.IsNull())
        fail(path,
             QStringLiteral("no geometry found in the %1 file").arg(QLatin1String(formatName)));
    return shape;
}

} // namespace

QString occtFailureText(const Standard_Failure& failure) {
    QString message = QString::fromUtf8(failure.GetMessageString()).simplified();
    if (message.isEmpty())
        message = QString::fromLatin1(failure.DynamicType()->Name());
    return QStringLiteral("OpenCASCADE: ") + message;
}

std::optional<CadFormat> cadFormatForExtension(QStringView extension) {
    const QString ext = extension.toString().toLower();
    if (ext == QLatin1String("step") || ext == QLatin1String("stp"))
        return CadFormat::Step;
    if (ext == QLatin1String("iges") || ext == QLatin1String("igs"))
        return CadFormat::Iges;
    return std::nullopt;
}

QString filePrefix(const QString& path) {
    return path + QStringLiteral(": ");
}

TopoDS_Shape readCadFile(const QString& path, CadFormat format,
                         const Message_ProgressRange& range) {
    checkFile(path);
    const std::streamoff skip = format == CadFormat::Step ? checkStepHeader(path) : 0;
    configureOcctOnce();
    try {
        const std::lock_guard<std::mutex> lock(translationMutex());
        // Millimetres inside, whatever the file declares (docs/design.md, units). IGES follows this
        // session setting; set on every read because any OCCT user in the process may change it.
        Interface_Static::SetCVal("xstep.cascade.unit", "MM");
        if (format == CadFormat::Step) {
            STEPControl_Reader reader;
            readInto(reader, path, "STEP", skip);
            // STEP follows the reader's own target unit (mm per unit), which needs the model
            // that ReadFile creates: calling it earlier crashes.
            reader.SetSystemLengthUnit(1.0);
            return transferAll(reader, path, "STEP", range);
        }
        IGESControl_Reader reader;
        readInto(reader, path, "IGES");
        return transferAll(reader, path, "IGES", range);
    } catch (const Standard_Failure& failure) {
        fail(path, occtFailureText(failure));
    }
}

} // namespace geocover::plugins::step
