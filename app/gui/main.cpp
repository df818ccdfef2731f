// puttkin: the desktop workstation.

#include <QVTKOpenGLNativeWidget.h>
#include <QApplication>
#include <QSurfaceFormat>

#include <exception>
#include <iostream>

#include "ui/mainwindow/main_window.h"

int main(int argc, char** argv) {
  try {
    // VTK needs its OpenGL format set before the QApplication exists.
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    QApplication application(argc, argv);
    QApplication::setApplicationName(QStringLiteral("Puttkin"));
    QApplication::setOrganizationName(QStringLiteral("Puttkin"));
    QApplication::setApplicationVersion(QStringLiteral(PUTTKIN_VERSION));
    puttkin::ui::MainWindow window;
    window.show();
    return QApplication::exec();
  } catch (const std::exception& error) {
    std::cerr << "puttkin: fatal error: " << error.what() << '\n';
    return 1;
  }
}
