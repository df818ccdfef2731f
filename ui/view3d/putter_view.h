#pragma once
// The 3D view of the putter: owns its VTK widget and pipeline, takes plain Eigen data.
// GUI thread only.

#include <QWidget>

#include <vtkNew.h>
#include <vtkSmartPointer.h>

class QVTKOpenGLNativeWidget;
class vtkGenericOpenGLRenderWindow;
class vtkRenderer;

namespace puttkin::ui {

class PutterView : public QWidget {
  Q_OBJECT
 public:
  explicit PutterView(QWidget* parent = nullptr);
  ~PutterView() override;

  /// Camera back to the default view of the mat.
  void resetView();

 private:
  void addGroundGrid();

  QVTKOpenGLNativeWidget* vtkWidget_ = nullptr;
  vtkNew<vtkGenericOpenGLRenderWindow> renderWindow_;
  vtkNew<vtkRenderer> renderer_;
};

}  // namespace puttkin::ui
