#pragma once
// The one main of every GUI test: offscreen platform (no display needed; OpenGL views need Xvfb
// instead), test-mode standard paths and empty settings so a test never reads or writes the
// user's own configuration.

#include <QApplication>
#include <QSettings>
#include <QStandardPaths>
#include <QTest>

#define EXO_QTEST_MAIN(TestClass)                                                                \
  int main(int argc, char** argv) {                                                              \
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen"); \
    QStandardPaths::setTestModeEnabled(true);                                                    \
    QApplication app(argc, argv);                                                                \
    QApplication::setOrganizationName("ExoStudioTest");                                          \
    QSettings().clear();                                                                         \
    TestClass tc;                                                                                \
    return QTest::qExec(&tc, argc, argv);                                                        \
  }
