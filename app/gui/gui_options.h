#pragma once

#include "geometry/mesh.h"

#include <QString>
#include <QStringList>
#include <optional>

namespace geocover::gui {

/// The command line of `geocover` (README, "The workstation GUI"):
///   geocover [PROJECT.cppproj | MESH] [--sample NAME] [--start X,Y,Z] [--angle DEG] [--preview]
///            [--screenshot FILE.png]
struct GuiOptions {
    QString file;                        ///< a project or a mesh to open; may be empty
    QString sample;                      ///< a built-in reference panel; may be empty
    std::optional<geometry::Vec3> start; ///< a start point, placed on the panel's closest point
    std::optional<double> angleDeg;      ///< start direction of that session
    bool preview = false;                ///< generate the preview after loading
    QString screenshot;                  ///< render the window to this PNG and exit
    QString language;                    ///< overrides the preference ("en", "de", "fr")
};

/// Parses the arguments (argv[0] first). Throws InputError naming the bad option; the message
/// for --help is the usage text (see GuiOptionsHelp).
GuiOptions parseGuiOptions(const QStringList& arguments);

/// Thrown by parseGuiOptions for --help / --version: the text to print, exit status 0.
struct GuiOptionsHelp {
    QString text;
};

} // namespace geocover::gui
