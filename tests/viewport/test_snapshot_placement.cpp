// Where the report's off-screen picture window goes on a desktop of one or more screens
// (viewport::snapshotWindowPosition): one pixel on a screen, the rest where no screen shows it.

#include "viewport/panel_snapshot.h"

#include <QTest>

using geocover::viewport::snapshotWindowPosition;

class TestSnapshotPlacement : public QObject {
    Q_OBJECT

    static constexpr QSize kPicture{1600, 1100};

    // The window at `at` covers one pixel of the screens' union, and that pixel is `at`.
    static void verifyOnePixelShows(const std::vector<QRect>& screens, QPoint at) {
        const QRect window(at, kPicture);
        int shown = 0;
        for (const QRect& s : screens)
            shown += (s & window).width() * (s & window).height();
        QCOMPARE(shown, 1);
    }

private slots:
    void oneScreenItsBottomRightCorner() {
        const std::vector<QRect> screens{{0, 0, 1920, 1080}};
        QCOMPARE(snapshotWindowPosition(screens, kPicture), QPoint(1919, 1079));
        verifyOnePixelShows(screens, QPoint(1919, 1079));
    }

    void aScreenToTheRightTakesTheWindow() {
        // The primary's corner would put the window's top row on the right-hand screen.
        const std::vector<QRect> screens{{0, 0, 1920, 1080}, {1920, 0, 2560, 1440}};
        const QPoint at = snapshotWindowPosition(screens, kPicture);
        QCOMPARE(at, QPoint(4479, 1439));
        verifyOnePixelShows(screens, at);
    }

    void aScreenBelowTakesTheWindow() {
        const std::vector<QRect> screens{{0, 0, 1920, 1080}, {0, 1080, 1920, 1080}};
        const QPoint at = snapshotWindowPosition(screens, kPicture);
        QCOMPARE(at, QPoint(1919, 2159));
        verifyOnePixelShows(screens, at);
    }

    void aScreenToTheLeftLeavesThePrimarysCorner() {
        const std::vector<QRect> screens{{1920, 0, 1920, 1080}, {0, 0, 1920, 1080}};
        QCOMPARE(snapshotWindowPosition(screens, kPicture), QPoint(3839, 1079));
    }

    void aTwoByTwoWallUsesItsLastCorner() {
        const std::vector<QRect> screens{
            {0, 0, 1000, 800}, {1000, 0, 1000, 800}, {0, 800, 1000, 800}, {1000, 800, 1000, 800}};
        const QPoint at = snapshotWindowPosition(screens, kPicture);
        QCOMPARE(at, QPoint(1999, 1599));
        verifyOnePixelShows(screens, at);
    }

    void mirroredScreensFallBackToThePrimary() {
        // Every corner is on the other screen too: no better place than the primary's.
        const std::vector<QRect> screens{{0, 0, 1920, 1080}, {0, 0, 1920, 1080}};
        QCOMPARE(snapshotWindowPosition(screens, kPicture), QPoint(1919, 1079));
        QCOMPARE(snapshotWindowPosition({}, kPicture), QPoint(0, 0));
    }
};

QTEST_APPLESS_MAIN(TestSnapshotPlacement)
#include "test_snapshot_placement.moc"
