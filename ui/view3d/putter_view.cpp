#include "ui/view3d/putter_view.h"

#include <QVTKOpenGLNativeWidget.h>
#include <QVBoxLayout>

#include <vtkActor.h>
#include <vtkAxesActor.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkPlaneSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

namespace puttkin::ui {

PutterView::PutterView(QWidget* parent) : QWidget(parent) {
  vtkWidget_ = new QVTKOpenGLNativeWidget(this);
  vtkWidget_->setRenderWindow(renderWindow_);
  renderWindow_->AddRenderer(renderer_);
  renderer_->SetBackground(0.12, 0.14, 0.17);
  renderer_->SetBackground2(0.30, 0.34, 0.40);
  renderer_->GradientBackgroundOn();

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(vtkWidget_);

  addGroundGrid();
  vtkNew<vtkAxesActor> axes;  // world frame: x red, y green, z (up) blue; 0.2 m long
  axes->SetTotalLength(0.2, 0.2, 0.2);
  axes->SetAxisLabels(false);
  renderer_->AddActor(axes);
  resetView();
}

PutterView::~PutterView() = default;

void PutterView::addGroundGrid() {
  // A 2 m x 2 m mat in 10 cm squares at z = 0 (z is up in the navigation frame).
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-1.0, -1.0, 0.0);
  plane->SetPoint1(1.0, -1.0, 0.0);
  plane->SetPoint2(-1.0, 1.0, 0.0);
  plane->SetResolution(20, 20);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> grid;
  grid->SetMapper(mapper);
  grid->GetProperty()->SetRepresentationToWireframe();
  grid->GetProperty()->SetColor(0.45, 0.62, 0.45);
  grid->GetProperty()->LightingOff();
  renderer_->AddActor(grid);
}

void PutterView::resetView() {
  vtkCamera* camera = renderer_->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.3);
  camera->SetPosition(1.6, -1.8, 1.2);
  camera->SetViewUp(0.0, 0.0, 1.0);
  renderer_->ResetCameraClippingRange();
  renderWindow_->Render();
}

}  // namespace puttkin::ui
