#include "ui/view3d/putter_view.h"

#include <QVTKOpenGLNativeWidget.h>
#include <QFile>
#include <QSurfaceFormat>
#include <QVBoxLayout>

#include <vtkActor.h>
#include <vtkAssembly.h>
#include <vtkAxesActor.h>
#include <vtkBoundingBox.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCoordinate.h>
#include <vtkCubeSource.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkLegendBoxActor.h>
#include <vtkLineSource.h>
#include <vtkMatrix4x4.h>
#include <vtkPNGWriter.h>
#include <vtkPlaneSource.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <exception>

#include "core/model/putter_posing.h"

namespace puttkin::ui {
namespace {

using Colour = std::array<double, 3>;

// Sizes (m) of what is drawn besides the model's own geometry.
constexpr double kGripRadius_m = 0.012;
constexpr double kShaftRadius_m = 0.0045;
constexpr double kImuLength_m = 0.030, kImuWidth_m = 0.020, kImuHeight_m = 0.010;
constexpr double kMarkerRadius_m = 0.0035;  // 7 mm spheres
constexpr double kJointTriadLength_m = 0.04;
constexpr double kImuTriadLength_m = 0.025;
constexpr double kGhostOpacity = 0.3;
constexpr double kMatHalfSize_m = 1.0;

constexpr Colour kGripColour = {0.08, 0.08, 0.09};
constexpr Colour kShaftColour = {0.76, 0.77, 0.80};
constexpr Colour kHeadColour = {0.30, 0.32, 0.36};
constexpr Colour kImuColour = {1.00, 0.55, 0.10};
constexpr Colour kMarkerColour = {0.85, 0.85, 0.85};
constexpr Colour kGhostColour = {0.72, 0.84, 1.00};
constexpr Colour kGoodResidualColour = {0.15, 0.75, 0.25};  // 0 mm
constexpr Colour kFairResidualColour = {1.00, 0.85, 0.10};  // 1 mm
constexpr Colour kBadResidualColour = {0.90, 0.15, 0.10};   // 2 mm and above

Colour mix(const Colour& from, const Colour& to, double fraction) {
  return {from[0] + fraction * (to[0] - from[0]), from[1] + fraction * (to[1] - from[1]),
          from[2] + fraction * (to[2] - from[2])};
}

Colour residualColour(double residual_m) {
  if (!std::isfinite(residual_m)) return kMarkerColour;
  const double residual_mm = std::max(0.0, residual_m * 1000.0);
  if (residual_mm <= 1.0) return mix(kGoodResidualColour, kFairResidualColour, residual_mm);
  return mix(kFairResidualColour, kBadResidualColour, std::min(residual_mm - 1.0, 1.0));
}

vtkSmartPointer<vtkMatrix4x4> toVtkMatrix(const Eigen::Isometry3d& pose) {
  auto matrix = vtkSmartPointer<vtkMatrix4x4>::New();
  for (int row = 0; row < 4; ++row) {
    for (int column = 0; column < 4; ++column) {
      matrix->SetElement(row, column, pose.matrix()(row, column));
    }
  }
  return matrix;
}

vtkSmartPointer<vtkActor> actorOf(vtkAlgorithm* source) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

vtkSmartPointer<vtkActor> actorOf(vtkPolyData* polyData) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(polyData);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

vtkSmartPointer<vtkActor> tubeActor(const Eigen::Vector3d& from_m, const Eigen::Vector3d& to_m,
                                    double radius_m) {
  vtkNew<vtkLineSource> line;
  line->SetPoint1(from_m.x(), from_m.y(), from_m.z());
  line->SetPoint2(to_m.x(), to_m.y(), to_m.z());
  vtkNew<vtkTubeFilter> tube;
  tube->SetInputConnection(line->GetOutputPort());
  tube->SetRadius(radius_m);
  tube->SetNumberOfSides(24);
  tube->CappingOn();
  return actorOf(tube);
}

vtkSmartPointer<vtkActor> boxActor(const Eigen::Vector3d& size_m, const Eigen::Isometry3d& pose) {
  vtkNew<vtkCubeSource> box;
  box->SetXLength(size_m.x());
  box->SetYLength(size_m.y());
  box->SetZLength(size_m.z());
  vtkSmartPointer<vtkActor> actor = actorOf(box);
  actor->SetUserMatrix(toVtkMatrix(pose));
  return actor;
}

vtkSmartPointer<vtkActor> sphereActor(const Eigen::Vector3d& centre_m, double radius_m) {
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(centre_m.x(), centre_m.y(), centre_m.z());
  sphere->SetRadius(radius_m);
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(12);
  return actorOf(sphere);
}

/// Three lines from the frame's origin along its x (red), y (green) and z (blue) axes.
vtkSmartPointer<vtkActor> triadActor(const Eigen::Isometry3d& pose, double length_m) {
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0.0, 0.0, 0.0);
  points->InsertNextPoint(length_m, 0.0, 0.0);
  points->InsertNextPoint(0.0, length_m, 0.0);
  points->InsertNextPoint(0.0, 0.0, length_m);
  vtkNew<vtkCellArray> lines;
  for (vtkIdType axis = 1; axis <= 3; ++axis) {
    const vtkIdType ends[2] = {0, axis};
    lines->InsertNextCell(2, ends);
  }
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  colours->InsertNextTuple3(230, 60, 60);
  colours->InsertNextTuple3(60, 200, 80);
  colours->InsertNextTuple3(70, 120, 240);
  vtkNew<vtkPolyData> triad;
  triad->SetPoints(points);
  triad->SetLines(lines);
  triad->GetCellData()->SetScalars(colours);

  vtkSmartPointer<vtkActor> actor = actorOf(triad);
  auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
  mapper->SetScalarModeToUseCellData();
  mapper->SetColorModeToDirectScalars();
  actor->GetProperty()->SetLineWidth(2.5);
  actor->GetProperty()->LightingOff();
  actor->SetUserMatrix(toVtkMatrix(pose));
  return actor;
}

/// The legend's symbol: a unit square in the x-y plane.
vtkSmartPointer<vtkPolyData> squareSymbol() {
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0.0, 0.0, 0.0);
  points->InsertNextPoint(1.0, 0.0, 0.0);
  points->InsertNextPoint(1.0, 1.0, 0.0);
  points->InsertNextPoint(0.0, 1.0, 0.0);
  vtkNew<vtkCellArray> polygons;
  const vtkIdType corners[4] = {0, 1, 2, 3};
  polygons->InsertNextCell(4, corners);
  auto square = vtkSmartPointer<vtkPolyData>::New();
  square->SetPoints(points);
  square->SetPolys(polygons);
  return square;
}

/// The valid, finite positions of a trajectory, in sample order.
std::vector<Eigen::Vector3d> validPositions_m(const Trajectory& trajectory) {
  const auto rows = std::min<Eigen::Index>(static_cast<Eigen::Index>(trajectory.size()),
                                           trajectory.position_m.rows());
  const bool flagsUsable = trajectory.valid.empty() || trajectory.valid.size() >= trajectory.size();
  std::vector<Eigen::Vector3d> positions_m;
  positions_m.reserve(static_cast<std::size_t>(rows));
  for (Eigen::Index row = 0; row < rows; ++row) {
    const auto sample = static_cast<std::size_t>(row);
    if (flagsUsable && !trajectory.isValid(sample)) continue;
    if (!trajectory.position_m.row(row).allFinite()) continue;
    positions_m.push_back(trajectory.position_m.row(row).transpose());
  }
  return positions_m;
}

/// Whether `trajectory` can pose sensor `sensor` of `model` (sensorPoseAt() and
/// basePoseFromSensor() succeed), so that setTime() never meets an exception.
bool canPose(const model::PutterModel& model, std::size_t sensor, const Trajectory& trajectory) {
  if (sensor >= model.sensors.size() || trajectory.size() == 0) return false;
  try {
    model::basePoseFromSensor(model, sensor,
                              model::sensorPoseAt(trajectory, trajectory.time_s.front()));
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

void PutterView::setDefaultSurfaceFormat() {
  QSurfaceFormat format = QVTKOpenGLNativeWidget::defaultFormat();
  format.setSamples(0);
  QSurfaceFormat::setDefaultFormat(format);
}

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

  legend_ = vtkSmartPointer<vtkLegendBoxActor>::New();
  legend_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  legend_->UseBackgroundOn();
  // Dark: the entries are drawn in their paths' colours, which are light.
  legend_->SetBackgroundColor(0.08, 0.09, 0.11);
  legend_->SetBackgroundOpacity(0.75);
  legend_->BorderOff();
  legend_->GetEntryTextProperty()->SetColor(0.95, 0.95, 0.95);
  legend_->GetEntryTextProperty()->SetFontSize(12);
  legend_->GetEntryTextProperty()->ShadowOff();
  legend_->SetVisibility(false);
  renderer_->AddActor2D(legend_);

  resetView();
}

PutterView::~PutterView() = default;

void PutterView::addGroundGrid() {
  // A 2 m x 2 m mat in 10 cm squares around the origin; placeGrid() moves it under the scene.
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-kMatHalfSize_m, -kMatHalfSize_m, 0.0);
  plane->SetPoint1(kMatHalfSize_m, -kMatHalfSize_m, 0.0);
  plane->SetPoint2(-kMatHalfSize_m, kMatHalfSize_m, 0.0);
  plane->SetResolution(20, 20);
  grid_ = actorOf(plane);
  grid_->GetProperty()->SetRepresentationToWireframe();
  grid_->GetProperty()->SetColor(0.45, 0.62, 0.45);
  grid_->GetProperty()->LightingOff();
  renderer_->AddActor(grid_);
}

PutterView::PutterActors PutterView::buildPutter(const model::PutterModel& model,
                                                 PutterLook look) const {
  const model::PutterShape shape = model::putterShape(model);
  const model::PutterFrames frames = model::forwardKinematics(model, model::zeroPose(model));

  PutterActors actors;
  actors.assembly = vtkSmartPointer<vtkAssembly>::New();
  const bool ghost = look == PutterLook::Ghost;
  auto addPart = [&](const vtkSmartPointer<vtkActor>& part, const Colour& colour, double specular) {
    vtkProperty* property = part->GetProperty();
    if (ghost) {
      property->SetColor(kGhostColour[0], kGhostColour[1], kGhostColour[2]);
      property->SetOpacity(kGhostOpacity);
    } else {
      property->SetColor(colour[0], colour[1], colour[2]);
      property->SetSpecular(specular);
      property->SetSpecularPower(30.0);
    }
    actors.assembly->AddPart(part);
  };

  for (const model::PutterShape::Segment& segment : shape.segments) {
    addPart(
        tubeActor(segment.from_m, segment.to_m, segment.isGrip ? kGripRadius_m : kShaftRadius_m),
        segment.isGrip ? kGripColour : kShaftColour, segment.isGrip ? 0.1 : 0.8);
  }
  addPart(boxActor(shape.headBoxSize_m, shape.headBoxToBase), kHeadColour, 0.6);

  const Eigen::Vector3d imuSize_m(kImuLength_m, kImuWidth_m, kImuHeight_m);
  for (const Eigen::Isometry3d& sensorToBase : frames.sensors) {
    addPart(boxActor(imuSize_m, sensorToBase), kImuColour, 0.3);
    if (!ghost) actors.assembly->AddPart(triadActor(sensorToBase, kImuTriadLength_m));
  }
  if (ghost) return actors;

  for (const Eigen::Isometry3d& linkToBase : frames.links) {
    vtkSmartPointer<vtkActor> triad = triadActor(linkToBase, kJointTriadLength_m);
    triad->SetVisibility(jointFramesVisible_);
    actors.jointFrames.push_back(triad);
    actors.assembly->AddPart(triad);
  }
  for (const Eigen::Vector3d& marker_m : frames.markers_m) {
    vtkSmartPointer<vtkActor> sphere = sphereActor(marker_m, kMarkerRadius_m);
    actors.markers.push_back(sphere);
    addPart(sphere, kMarkerColour, 0.2);
  }
  return actors;
}

void PutterView::removePutters() {
  if (putter_.assembly) renderer_->RemoveActor(putter_.assembly);
  if (ghost_.assembly) renderer_->RemoveActor(ghost_.assembly);
  putter_ = {};
  ghost_ = {};
}

void PutterView::setModel(const model::PutterModel& model) {
  removePutters();
  model_.reset();
  if (!model::findProblem(model)) {
    try {
      PutterActors solid = buildPutter(model, PutterLook::Solid);
      PutterActors ghost = buildPutter(model, PutterLook::Ghost);
      putter_ = std::move(solid);
      ghost_ = std::move(ghost);
      model_ = model;
      headCentreInBase_m_ = model::putterShape(model).headBoxToBase.translation();
      renderer_->AddActor(putter_.assembly);
      renderer_->AddActor(ghost_.assembly);
    } catch (const std::exception&) {
      // findProblem() passed, so this is not expected; show no putter rather than half of one.
      putter_ = {};
      ghost_ = {};
    }
  }
  updateUsability();
  applyMarkerColours();
  poseAtCurrentTime();
  render();
}

bool PutterView::hasPutter() const {
  return putter_.assembly != nullptr;
}

void PutterView::setJointFramesVisible(bool visible) {
  jointFramesVisible_ = visible;
  for (const vtkSmartPointer<vtkActor>& triad : putter_.jointFrames) triad->SetVisibility(visible);
  render();
}

void PutterView::setMarkerResiduals(const std::vector<double>& residual_m) {
  markerResidual_m_ = residual_m;
  applyMarkerColours();
  render();
}

void PutterView::applyMarkerColours() {
  for (std::size_t marker = 0; marker < putter_.markers.size(); ++marker) {
    const Colour colour = marker < markerResidual_m_.size()
                              ? residualColour(markerResidual_m_[marker])
                              : kMarkerColour;
    putter_.markers[marker]->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
  }
}

void PutterView::setScene(const PlaybackScene& scene) {
  scene_ = scene;
  rebuildPaths();
  rebuildLegend();
  placeGrid();
  updateUsability();
  time_s_ = timeRange().first;
  poseAtCurrentTime();
  render();
}

void PutterView::updateUsability() {
  poseUsable_ = model_ && scene_.poseFrom && canPose(*model_, scene_.poseSensor, *scene_.poseFrom);
  ghostUsable_ =
      model_ && scene_.ghostFrom && canPose(*model_, scene_.poseSensor, *scene_.ghostFrom);
}

void PutterView::rebuildPaths() {
  for (const vtkSmartPointer<vtkActor>& actor : pathActors_) renderer_->RemoveActor(actor);
  pathActors_.clear();
  pathLabels_.clear();
  pathColours_.clear();
  for (const ViewPath& path : scene_.paths) {
    const std::vector<Eigen::Vector3d> positions_m = validPositions_m(path.trajectory);
    if (positions_m.empty()) continue;
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> polyline;
    polyline->InsertNextCell(static_cast<int>(positions_m.size()));
    for (const Eigen::Vector3d& position_m : positions_m) {
      polyline->InsertCellPoint(
          points->InsertNextPoint(position_m.x(), position_m.y(), position_m.z()));
    }
    vtkNew<vtkPolyData> polyData;
    polyData->SetPoints(points);
    polyData->SetLines(polyline);
    vtkSmartPointer<vtkActor> actor = actorOf(polyData);
    actor->GetProperty()->SetColor(path.color.redF(), path.color.greenF(), path.color.blueF());
    actor->GetProperty()->SetLineWidth(2.0);
    actor->GetProperty()->LightingOff();
    renderer_->AddActor(actor);
    pathActors_.push_back(actor);
    pathLabels_.push_back(path.label.isEmpty() ? QStringLiteral("path %1").arg(pathActors_.size())
                                               : path.label);
    pathColours_.push_back(path.color);
  }
}

void PutterView::rebuildLegend() {
  const int entries = static_cast<int>(pathLabels_.size());
  legend_->SetVisibility(entries > 0);
  if (entries == 0) return;
  const vtkSmartPointer<vtkPolyData> symbol = squareSymbol();
  legend_->SetNumberOfEntries(entries);
  for (int entry = 0; entry < entries; ++entry) {
    const QColor& colour = pathColours_[static_cast<std::size_t>(entry)];
    double rgb[3] = {colour.redF(), colour.greenF(), colour.blueF()};
    legend_->SetEntry(entry, symbol.Get(),
                      pathLabels_[static_cast<std::size_t>(entry)].toUtf8().constData(), rgb);
  }
  // Top left, one line of about 3.5 % of the view's height per path.
  const double height = std::min(0.035 * entries, 0.7);
  legend_->SetPosition(0.01, 0.99 - height);
  legend_->SetPosition2(0.3, height);
}

void PutterView::addStrokeBounds(vtkBoundingBox& bounds) const {
  // With a posed putter, the trajectories posing it and the ghost: a drifting pipeline's path
  // can wander a metre off and would leave the putter a speck and the mat far from it.
  if (poseUsable_) {
    for (const std::optional<Trajectory>* trajectory : {&scene_.poseFrom, &scene_.ghostFrom}) {
      if (!trajectory->has_value()) continue;
      for (const Eigen::Vector3d& position_m : validPositions_m(**trajectory)) {
        bounds.AddPoint(position_m.x(), position_m.y(), position_m.z());
      }
    }
    return;
  }
  for (const vtkSmartPointer<vtkActor>& actor : pathActors_) bounds.AddBounds(actor->GetBounds());
}

void PutterView::placeGrid() {
  vtkBoundingBox bounds;
  addStrokeBounds(bounds);
  matCentre_m_ = Eigen::Vector3d::Zero();
  if (bounds.IsValid()) {
    // Marker lab frames put the mat wherever they like: lay it under the lowest point.
    double centre[3];
    bounds.GetCenter(centre);
    matCentre_m_ = Eigen::Vector3d(centre[0], centre[1], bounds.GetMinPoint()[2]);
  }
  grid_->SetPosition(matCentre_m_.x(), matCentre_m_.y(), matCentre_m_.z());
}

std::pair<double, double> PutterView::timeRange() const {
  if (!scene_.poseFrom || scene_.poseFrom->time_s.empty()) return {0.0, 0.0};
  return {scene_.poseFrom->time_s.front(), scene_.poseFrom->time_s.back()};
}

int PutterView::pathCount() const {
  return static_cast<int>(pathActors_.size());
}

void PutterView::setTime(double time_s) {
  if (!std::isfinite(time_s)) return;
  time_s_ = time_s;
  poseAtCurrentTime();
  render();
}

void PutterView::poseAtCurrentTime() {
  if (!putter_.assembly || !model_) return;
  // canPose() checked both trajectories with this model, so nothing below is expected to
  // throw; the catch keeps a slot from letting an exception into Qt's event loop.
  try {
    if (poseUsable_) {
      putterBase_ = model::basePoseFromSensor(*model_, scene_.poseSensor,
                                              model::sensorPoseAt(*scene_.poseFrom, time_s_));
    } else {
      putterBase_ = Eigen::Translation3d(matCentre_m_) * model::standingBasePose(*model_);
    }
    putter_.assembly->SetUserMatrix(toVtkMatrix(putterBase_));

    ghost_.assembly->SetVisibility(ghostUsable_);
    if (ghostUsable_) {
      const Eigen::Isometry3d ghostBase = model::basePoseFromSensor(
          *model_, scene_.poseSensor, model::sensorPoseAt(*scene_.ghostFrom, time_s_));
      ghost_.assembly->SetUserMatrix(toVtkMatrix(ghostBase));
    }
  } catch (const std::exception&) {
    ghost_.assembly->SetVisibility(false);
  }
}

Eigen::Vector3d PutterView::targetDirection() const {
  if (poseUsable_) {
    try {
      const Eigen::Vector2d direction = model::mainHorizontalDirection(
          model::headCentrePath(*model_, scene_.poseSensor, *scene_.poseFrom));
      return Eigen::Vector3d(direction.x(), direction.y(), 0.0);
    } catch (const std::exception&) {
      // A head that does not move sideways has no direction of its own: use the lab's.
    }
  }
  return Eigen::Vector3d::UnitX();
}

Eigen::Vector3d PutterView::faceOnDirection() const {
  // For a right-handed golfer the camera in front of them looks along -(target x up); the
  // grip leans towards the golfer, so its side of the head settles either hand.
  Eigen::Vector3d faceOn = targetDirection().cross(Eigen::Vector3d::UnitZ());
  if (model_) {
    const Eigen::Vector3d gripTop_m = putterBase_.translation();
    const Eigen::Vector3d headCentre_m = putterBase_ * headCentreInBase_m_;
    Eigen::Vector3d towardsGolfer = gripTop_m - headCentre_m;
    towardsGolfer.z() = 0.0;
    if (towardsGolfer.dot(faceOn) > 0.0) faceOn = -faceOn;
  }
  return faceOn.normalized();
}

std::vector<double> PutterView::sceneBounds() const {
  vtkBoundingBox bounds;
  addStrokeBounds(bounds);
  for (const PutterActors* putter : {&putter_, &ghost_}) {
    if (putter->assembly && putter->assembly->GetVisibility()) {
      bounds.AddBounds(putter->assembly->GetBounds());
    }
  }
  if (!bounds.IsValid()) return {-0.5, 0.5, -0.5, 0.5, 0.0, 1.0};
  std::vector<double> values(6);
  bounds.GetBounds(values.data());
  return values;
}

void PutterView::lookFrom(const Eigen::Vector3d& towardsCamera, const Eigen::Vector3d& viewUp) {
  std::vector<double> bounds = sceneBounds();
  const Eigen::Vector3d centre((bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2,
                               (bounds[4] + bounds[5]) / 2);
  const Eigen::Vector3d position = centre + towardsCamera.normalized();
  vtkCamera* camera = renderer_->GetActiveCamera();
  camera->SetFocalPoint(centre.x(), centre.y(), centre.z());
  camera->SetPosition(position.x(), position.y(), position.z());
  camera->SetViewUp(viewUp.x(), viewUp.y(), viewUp.z());
  // ResetCamera keeps the direction and moves the camera back until the bounds fit; a little
  // further back leaves a margin around the putter's ends.
  renderer_->ResetCamera(bounds.data());
  camera->Dolly(0.9);
  renderer_->ResetCameraClippingRange();
  render();
}

void PutterView::resetView() {
  const Eigen::Vector3d target = targetDirection();
  lookFrom(faceOnDirection() - 0.5 * target + 0.55 * Eigen::Vector3d::UnitZ(),
           Eigen::Vector3d::UnitZ());
}

void PutterView::viewFromTarget() {
  // A little above the target line, so that the mat reads as a plane.
  lookFrom(targetDirection() + 0.15 * Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ());
}

void PutterView::viewFromSide() {
  lookFrom(faceOnDirection(), Eigen::Vector3d::UnitZ());
}

void PutterView::viewFromAbove() {
  // Up on the screen towards the golfer: the target line runs across.
  lookFrom(Eigen::Vector3d::UnitZ(), -faceOnDirection());
}

void PutterView::render() {
  renderWindow_->Render();
}

vtkSmartPointer<vtkImageData> PutterView::captureFrame() {
  // A widget never shown has no layout pass and no OpenGL context yet: size the VTK widget to
  // the view (the layout has no margins) and grab its framebuffer, which makes the context.
  if (!isVisible() && vtkWidget_->size() != size()) vtkWidget_->setGeometry(rect());
  if (!vtkWidget_->isValid()) vtkWidget_->grabFramebuffer();
  if (!vtkWidget_->isValid()) return nullptr;
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(renderWindow_);
  capture->SetInputBufferTypeToRGB();
  capture->ReadFrontBufferOff();
  capture->ShouldRerenderOn();
  capture->Update();
  vtkSmartPointer<vtkImageData> image = capture->GetOutput();
  int dimensions[3] = {0, 0, 0};
  image->GetDimensions(dimensions);
  if (dimensions[0] <= 0 || dimensions[1] <= 0 || image->GetNumberOfScalarComponents() != 3 ||
      image->GetScalarType() != VTK_UNSIGNED_CHAR) {
    return nullptr;
  }
  return image;
}

bool PutterView::saveScreenshot(const QString& pngPath) {
  const vtkSmartPointer<vtkImageData> image = captureFrame();
  if (!image) return false;
  vtkNew<vtkPNGWriter> writer;
  const QByteArray fileName = QFile::encodeName(pngPath);
  writer->SetFileName(fileName.constData());
  writer->SetInputData(image);
  writer->Write();
  return writer->GetErrorCode() == 0 && QFile::exists(pngPath);
}

QImage PutterView::grabImage() {
  const vtkSmartPointer<vtkImageData> image = captureFrame();
  if (!image) return {};
  int dimensions[3] = {0, 0, 0};
  image->GetDimensions(dimensions);
  const int width = dimensions[0], height = dimensions[1];
  QImage frame(width, height, QImage::Format_RGB888);
  const auto rowBytes = static_cast<std::size_t>(width) * 3;
  for (int row = 0; row < height; ++row) {
    // VTK's rows run bottom to top, QImage's top to bottom.
    const auto* source =
        static_cast<const unsigned char*>(image->GetScalarPointer(0, height - 1 - row, 0));
    std::memcpy(frame.scanLine(row), source, rowBytes);
  }
  return frame;
}

}  // namespace puttkin::ui
