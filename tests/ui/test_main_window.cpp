// The real main window, shown on a (virtual) X display and looked at like a user would.

#include <QVTKOpenGLNativeWidget.h>
#include <QDir>
#include <QImage>
#include <QMenuBar>
#include <QSurfaceFormat>
#include <QTest>

#include <cmath>

#include "ui/mainwindow/main_window.h"
#include "ui/view3d/putter_view.h"

namespace {

// Standard deviation of the grey level: a blank (one-colour) image has none.
double greyLevelSpread(const QImage& image) {
  double sum = 0.0, sumSquares = 0.0;
  const int step = 4;
  int count = 0;
  for (int y = 0; y < image.height(); y += step) {
    for (int x = 0; x < image.width(); x += step) {
      const double grey = qGray(image.pixel(x, y));
      sum += grey;
      sumSquares += grey * grey;
      ++count;
    }
  }
  const double mean = sum / count;
  return std::sqrt(std::max(0.0, sumSquares / count - mean * mean));
}

}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT
 private slots:
  void showsTitleMenusAndA3dView() {
    puttkin::ui::MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QCOMPARE(window.windowTitle(), QStringLiteral("Puttkin"));
    QStringList menus;
    for (QAction* action : window.menuBar()->actions()) menus << action->text();
    QCOMPARE(menus, (QStringList{"&File", "&View", "&Help"}));
    QVERIFY(window.findChild<QVTKOpenGLNativeWidget*>() != nullptr);
  }

  void rendersANonBlankScreenshot() {
    puttkin::ui::MainWindow window;
    window.resize(1280, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.putterView()->resetView();
    QTest::qWait(200);
    const QImage view = window.putterView()->grab().toImage();
    QVERIFY(!view.isNull());
    QDir().mkpath(PUTTKIN_SCREENSHOT_DIR);
    QVERIFY(window.grab().save(QStringLiteral(PUTTKIN_SCREENSHOT_DIR "/main_window.png")));
    // The 3D view shows a gradient background, the mat grid and the axes: far from blank.
    QVERIFY2(greyLevelSpread(view) > 5.0, "the 3D view rendered a blank image");
  }
};

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication application(argc, argv);
  MainWindowTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_main_window.moc"
