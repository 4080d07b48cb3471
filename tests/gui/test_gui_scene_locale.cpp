// SPDX-License-Identifier: GPL-3.0-or-later
// Scene files do not depend on the locale: a scene saved by the workbench under a German locale
// (QLocale::setDefault(de_DE) for Qt, setlocale(LC_NUMERIC, "de_DE.UTF-8") for the C library,
// whose decimal separator is then ',') holds the same bytes as under the C locale, and reads
// back to them. The German C locale is the system's when it is generated (Debian: locales,
// locale-gen), else one made here with localedef from Debian's locale sources into a
// temporary folder (LOCPATH), so that the test never depends on the machine's setup.
#include <QtTest>

#include <QFile>
#include <QLocale>
#include <QProcess>
#include <QTemporaryDir>

#include <clocale>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "app/gui/main_window.hpp"
#include "support/file_bytes.hpp"
#include "support/isolated_settings.hpp"
#include "support/main_window_fixture.hpp"
#include "support/properties_fields.hpp"

using namespace posturelab::gui;

namespace {

constexpr int kIdleWait = 60000;
constexpr const char* kGermanLocale = "de_DE.UTF-8";

/// 0.5 as the C library prints it under the current LC_NUMERIC.
QString printedHalf() {
  char text[16];
  std::snprintf(text, sizeof text, "%.1f", 0.5);
  return QString::fromLatin1(text);
}

}  // namespace

class TestGuiSceneLocale : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QVERIFY(settings_.install("test_gui_scene_locale")); }

  void cleanupTestCase() {
    std::setlocale(LC_NUMERIC, "C");
    QLocale::setDefault(QLocale::c());
  }

  void savedUnderGermanLocaleReadsBackExactly() {
    QTemporaryDir folder;
    QVERIFY(folder.isValid());
    // The reference: the workbench saves the paper scene under the C locale.
    const QString reference = folder.filePath("c.plab.json");
    {
      auto window = posturelab::testing::windowOnFile(QStringLiteral(POSTURELAB_SCENES_DIR "/paper.json"), QSize(1280, 800), kIdleWait);
      QVERIFY(window != nullptr);
      QVERIFY(window->saveFileAs(reference));
    }
    const QByteArray expected = posturelab::testing::readBytes(reference);
    QVERIFY(expected.contains("0.08"));  // link_length: a decimal point to get wrong

    // German, for Qt and for the C library.
    germanCLocale();
    QCOMPARE(printedHalf(), QStringLiteral("0,5"));
    QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
    QCOMPARE(QLocale().toString(0.5), QStringLiteral("0,5"));

    // Read under German, then saved with Ctrl+S into the file it came from, which is gone by
    // then: what is on disk afterwards is the German save.
    const QString german = folder.filePath("de.plab.json");
    QVERIFY(QFile::copy(reference, german));
    auto window = posturelab::testing::windowOnFile(german, QSize(1280, 800), kIdleWait);
    QVERIFY(window != nullptr);
    window->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window.get()));  // Ctrl+S goes to the active window
    // The number fields write German numbers (the file does not).
    auto* length = posturelab::testing::propertiesField(*window, "/arm/link_length");
    QVERIFY(length != nullptr);
    QCOMPARE(length->cleanText(), QStringLiteral("0,08"));
    QVERIFY(QFile::remove(german));
    QTest::keyClick(window.get(), Qt::Key_S, Qt::ControlModifier);
    QTRY_VERIFY(QFile::exists(german));
    const QByteArray saved = posturelab::testing::readBytes(german);
    QCOMPARE(saved.size(), expected.size());
    QVERIFY2(saved == expected, saved.constData());
    QCOMPARE(printedHalf(), QStringLiteral("0,5"));  // still German while it saved
  }

 private:
  /// Sets LC_NUMERIC to German: the system's de_DE.UTF-8, else one compiled here.
  void germanCLocale() {
    if (std::setlocale(LC_NUMERIC, kGermanLocale) != nullptr) return;
    QVERIFY2(locales_.isValid(), "no temporary folder for the German locale");
    const QString target = locales_.filePath(QString::fromLatin1(kGermanLocale));
    QProcess localedef;
    localedef.start(QStringLiteral("localedef"), {"-i", "de_DE", "-f", "UTF-8", target});
    QVERIFY2(localedef.waitForFinished(-1) && localedef.exitCode() == 0,
             qPrintable("localedef could not make de_DE.UTF-8 (Debian's locales package has its sources): " +
                        localedef.errorString() + " " + QString::fromLocal8Bit(localedef.readAllStandardError())));
    qputenv("LOCPATH", locales_.path().toLocal8Bit());
    QVERIFY2(std::setlocale(LC_NUMERIC, kGermanLocale) != nullptr,
             qPrintable("setlocale(LC_NUMERIC, de_DE.UTF-8) failed with LOCPATH=" + locales_.path()));
  }

  posturelab::testing::IsolatedSettings settings_;
  QTemporaryDir locales_;
};

QTEST_MAIN(TestGuiSceneLocale)
#include "test_gui_scene_locale.moc"
