#pragma once
// The 3D view of the putter: owns its VTK widget and pipeline, takes plain Eigen data.
// Draws the DH putter (rigid, zero joint angles) posed by one sensor's trajectory, a
// semi-transparent ghost posed by the reference, the sensor paths, the mat and the world axes.
// World frame z up, metres. GUI thread only; no call throws (bad input is drawn as far as it
// goes, see each call).

#include <QColor>
#include <QImage>
#include <QString>
#include <QWidget>

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <Eigen/Geometry>

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "core/data/trajectory.h"
#include "core/model/putter_model.h"

class QVTKOpenGLNativeWidget;
class vtkActor;
class vtkAssembly;
class vtkBoundingBox;
class vtkGenericOpenGLRenderWindow;
class vtkImageData;
class vtkLegendBoxActor;
class vtkRenderer;

namespace puttkin::ui {

/// One sensor path: drawn as a polyline through its valid positions, listed in the legend.
struct ViewPath {
  QString label;
  QColor color;
  Trajectory trajectory;
};

/// What the view plays back. Trajectories are all in one frame (the world of the view).
struct PlaybackScene {
  std::vector<ViewPath> paths;          ///< every sensor of every pipeline and the reference
  std::optional<Trajectory> poseFrom;   ///< trajectory of sensor `poseSensor`: poses the putter
  std::optional<Trajectory> ghostFrom;  ///< reference trajectory of the same sensor: the ghost
  std::size_t poseSensor = 0;           ///< index into the model's sensors
};

class PutterView : public QWidget {
  Q_OBJECT
 public:
  explicit PutterView(QWidget* parent = nullptr);

  /// The OpenGL format every window must use, set before the QApplication exists. No
  /// multisampling: VTK's default asks for 8 samples, which software OpenGL renders several
  /// times slower (and FXAA instead renders black on Mesa's llvmpipe).
  static void setDefaultSurfaceFormat();
  ~PutterView() override;

  /// Draws `model` (replacing the previous one): grip, shaft and hosel as tubes, the head as a
  /// box, a triad at every link frame, each IMU as an orange 3 x 2 x 1 cm box with its own
  /// triad, markers as 7 mm spheres in the default colour. Posed at the current time of the
  /// scene, or standing on the mat without one. An invalid model removes the putter.
  void setModel(const model::PutterModel& model);
  /// Whether a putter is drawn (setModel() with a valid model).
  bool hasPutter() const;

  /// Shows or hides the triads at the link frames (shown by default).
  void setJointFramesVisible(bool visible);
  bool jointFramesVisible() const { return jointFramesVisible_; }

  /// Replaces the scene: the paths, the legend, the putter and the ghost. The mat moves to the
  /// lowest valid z of the paths, centred under them. A poseFrom or ghostFrom without a valid
  /// sample is left out (the putter stands on the mat, the ghost is hidden); so is a poseSensor
  /// the model does not have. An empty scene shows the putter standing on the mat at z = 0.
  /// The time is set to the start of timeRange(); the camera is not moved (see resetView()).
  void setScene(const PlaybackScene& scene);
  /// Number of paths drawn (those of the scene with at least one valid position).
  int pathCount() const;
  /// First and last time (s) of the scene's poseFrom, or (0, 0) without one.
  std::pair<double, double> timeRange() const;
  /// Poses the putter and the ghost at time_s (clamped to their trajectories) and renders.
  void setTime(double time_s);
  double time() const { return time_s_; }

  /// Writes the rendered view to a PNG file. False when nothing could be rendered or written.
  bool saveScreenshot(const QString& pngPath);
  /// The rendered view (a null image when nothing could be rendered).
  QImage grabImage();

 public slots:
  /// Colours the markers (model.markers order) by residual (m): green at 0, yellow at 1 mm,
  /// red at 2 mm and above. Non-finite entries and markers past the end of the vector get the
  /// default colour, entries past the last marker are ignored; an empty vector restores the
  /// default colour everywhere.
  void setMarkerResiduals(const std::vector<double>& residual_m);

  /// Fits the camera to the paths and the putter, looking from in front of the golfer, a
  /// little behind the ball and above.
  void resetView();
  /// Looks back along the target line from beyond the target: the head path's main horizontal
  /// direction (mainHorizontalDirection()) with a posed scene, else the world's +x.
  void viewFromTarget();
  /// Looks face on: across the target line from the side away from the golfer (the grip's).
  void viewFromSide();
  /// Looks straight down, the target line from left to right.
  void viewFromAbove();

 private:
  /// A putter drawn with every part under one assembly, so that one base pose places it.
  struct PutterActors {
    vtkSmartPointer<vtkAssembly> assembly;
    std::vector<vtkSmartPointer<vtkActor>> markers;      ///< model.markers order
    std::vector<vtkSmartPointer<vtkActor>> jointFrames;  ///< one triad per link
  };
  enum class PutterLook { Solid, Ghost };

  void addGroundGrid();
  PutterActors buildPutter(const model::PutterModel& model, PutterLook look) const;
  void removePutters();
  /// Whether the scene's trajectories can pose the current model (see poseUsable_).
  void updateUsability();
  void rebuildPaths();
  void rebuildLegend();
  void placeGrid();
  /// The stroke the camera frames and the mat lies under, into `bounds`.
  void addStrokeBounds(vtkBoundingBox& bounds) const;
  void applyMarkerColours();
  /// Puts the putter and ghost where the scene says at time_s_ (standing without a scene).
  void poseAtCurrentTime();
  /// The world target direction (unit, horizontal) and the face-on direction (unit, horizontal,
  /// pointing from the golfer's side to the camera's).
  Eigen::Vector3d targetDirection() const;
  Eigen::Vector3d faceOnDirection() const;
  /// Points the camera along -towardsCamera with `viewUp`, then fits the scene.
  void lookFrom(const Eigen::Vector3d& towardsCamera, const Eigen::Vector3d& viewUp);
  /// Bounds (xmin, xmax, ymin, ymax, zmin, zmax) of the paths and the putters.
  std::vector<double> sceneBounds() const;
  vtkSmartPointer<vtkImageData> captureFrame();
  void render();

  QVTKOpenGLNativeWidget* vtkWidget_ = nullptr;
  vtkNew<vtkGenericOpenGLRenderWindow> renderWindow_;
  vtkNew<vtkRenderer> renderer_;
  vtkSmartPointer<vtkActor> grid_;
  vtkSmartPointer<vtkLegendBoxActor> legend_;

  std::optional<model::PutterModel> model_;
  PutterActors putter_;
  PutterActors ghost_;
  bool jointFramesVisible_ = true;
  std::vector<double> markerResidual_m_;

  PlaybackScene scene_;
  bool poseUsable_ = false;   ///< scene_.poseFrom has a valid sample and the model the sensor
  bool ghostUsable_ = false;  ///< the same for scene_.ghostFrom
  std::vector<vtkSmartPointer<vtkActor>> pathActors_;  ///< the drawn paths, in scene order
  std::vector<QString> pathLabels_;                    ///< of the drawn paths
  std::vector<QColor> pathColours_;
  Eigen::Vector3d matCentre_m_ = Eigen::Vector3d::Zero();  ///< where placeGrid() put the mat
  double time_s_ = 0.0;
  /// The solid putter's current base pose (world), for the camera directions.
  Eigen::Isometry3d putterBase_ = Eigen::Isometry3d::Identity();
  /// The head centre (last link origin) in base coordinates.
  Eigen::Vector3d headCentreInBase_m_ = Eigen::Vector3d::Zero();
};

}  // namespace puttkin::ui
