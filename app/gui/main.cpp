// puttkin: the desktop workstation.
//   puttkin [SESSION.json]     opens the session (the bundled sample with --sample)

#include <QVTKOpenGLNativeWidget.h>
#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>

#include <exception>
#include <iostream>

#include "ui/mainwindow/main_window.h"
#include "ui/view3d/putter_view.h"

int main(int argc, char** argv) {
  try {
    // VTK needs its OpenGL format set before the QApplication exists.
    puttkin::ui::PutterView::setDefaultSurfaceFormat();
    QApplication application(argc, argv);
    QApplication::setApplicationName(QStringLiteral("Puttkin"));
    QApplication::setOrganizationName(QStringLiteral("Puttkin"));
    QApplication::setApplicationVersion(QStringLiteral(PUTTKIN_VERSION));

    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Putting-stroke analysis from inertial sensors."));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption sample(QStringLiteral("sample"),
                                    QStringLiteral("Open the bundled sample session."));
    parser.addOption(sample);
    parser.addPositionalArgument(QStringLiteral("session"),
                                 QStringLiteral("A session file (puttkin-session/1) to open."));
    parser.process(application);

    puttkin::ui::MainWindow window;
    window.show();
    if (!parser.positionalArguments().isEmpty()) {
      window.openSession(parser.positionalArguments().constFirst());
    } else if (parser.isSet(sample)) {
      window.openSampleSession();
    }
    return QApplication::exec();
  } catch (const std::exception& error) {
    std::cerr << "puttkin: fatal error: " << error.what() << '\n';
    return 1;
  }
}
