#pragma once

#include <QString>

class QSettings;

namespace geocover::gui {

/// The user's preferences (Edit › Preferences), kept in QSettings under "preferences/".
struct Preferences {
    QString language;                 ///< "" = follow the system, "en", "de", "fr"
    int autosaveMinutes = 5;          ///< 0 = off
    bool autoPreview = true;          ///< recompute the preview after every change
    double previewLineLengthMm = 200; ///< length of the start direction line in the viewport
    bool paperYellowSets = false;     ///< every saved set in the paper's yellow, not its colour
    QString robotsFolder; ///< the user's URDF files, searched before the robot library; "": none

    static constexpr int kMaxAutosaveMinutes = 120;
    static constexpr double kMinPreviewLineLengthMm = 1.0;
    static constexpr double kMaxPreviewLineLengthMm = 10000.0;

    /// Reads the saved preferences; anything missing or unusable (an unknown language, a
    /// number out of range, text in a number) takes its default.
    static Preferences load(QSettings& settings);
    void save(QSettings& settings) const;

    bool operator==(const Preferences&) const = default;
};

/// The languages offered: "en", "de", "fr".
inline constexpr const char* kPreferenceLanguages[] = {"en", "de", "fr"};

} // namespace geocover::gui
