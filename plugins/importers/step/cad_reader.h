#pragma once

#include <Message_ProgressRange.hxx>
#include <QString>
#include <QStringView>
#include <TopoDS_Shape.hxx>

class Standard_Failure;

#include <optional>

namespace geocover::plugins::step {

enum class CadFormat { Step, Iges };

/// STEP for "step"/"stp", IGES for "iges"/"igs" (any case); nullopt otherwise.
std::optional<CadFormat> cadFormatForExtension(QStringView extension);

/// Reads the file and transfers all its roots into one shape, in millimetres whatever unit the
/// file declares. Throws InputError "<file>: reason" for a missing, empty or unreadable file, a
/// file OpenCASCADE cannot parse, or one that holds no geometry. Safe to call from any thread.
/// `range` follows the transfer (parsing reports nothing in OCCT 7.6); throws
/// planning::Cancelled when its indicator asked to stop during the transfer.
TopoDS_Shape readCadFile(const QString& path, CadFormat format,
                         const Message_ProgressRange& range = Message_ProgressRange());

/// "OpenCASCADE: <message>" on one line, for InputError messages.
QString occtFailureText(const Standard_Failure& failure);

/// Prefix for messages about this file: the path as the user gave it, then ": ".
QString filePrefix(const QString& path);

} // namespace geocover::plugins::step
