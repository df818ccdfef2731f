#include "ui/mainwindow/main_window.h"

#include <QAction>
#include <QApplication>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>

#include "ui/view3d/putter_view.h"

namespace puttkin::ui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(QStringLiteral("Puttkin"));
  putterView_ = new PutterView(this);
  setCentralWidget(putterView_);
  createMenus();
  statusBar()->showMessage(tr("Ready"));
  resize(1280, 800);
}

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  QAction* reset = view->addAction(tr("&Reset 3D view"), putterView_, &PutterView::resetView);
  reset->setShortcut(QKeySequence(Qt::Key_R));

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About Puttkin"), this, [this] {
    QMessageBox::about(this, tr("About Puttkin"),
                       tr("Puttkin %1\nPutting-stroke analysis from inertial sensors.")
                           .arg(QStringLiteral(PUTTKIN_VERSION)));
  });
}

}  // namespace puttkin::ui
