#pragma once
// The workstation's main window: assembles the feature panels; computes nothing itself.

#include <QMainWindow>

namespace puttkin::ui {

class PutterView;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);

  PutterView* putterView() const { return putterView_; }

 private:
  void createMenus();

  PutterView* putterView_ = nullptr;
};

}  // namespace puttkin::ui
