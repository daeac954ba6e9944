#pragma once

// The main() of a test that renders through Qt 3D's OpenGL renderer: it exits 77 (which ctest
// counts as skipped) when CMake found no xvfb-run or when no OpenGL context can be made, so a
// machine without them skips the test instead of failing on a black frame.

#include "viewport/gl_probe.h"

#include <QApplication>
#include <QTest>
#include <cstdio>

namespace geocover::viewport::test {

template <typename TestObject> int renderTestMain(int argc, char** argv) {
    if (qEnvironmentVariableIsSet("GEOCOVER_NO_XVFB")) {
        std::puts("xvfb-run is not installed: rendering test skipped");
        return 77;
    }
    QApplication app(argc, argv);
    if (!glSupport().available) {
        std::printf("no OpenGL here (%s): rendering test skipped\n",
                    qPrintable(glSupport().reason));
        return 77;
    }
    TestObject test;
    return QTest::qExec(&test, argc, argv);
}

} // namespace geocover::viewport::test
