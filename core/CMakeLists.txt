# puttkin_core: the Qt-free heart of Puttkin. Links only Eigen, Ceres, NLopt and json;
# no Qt or VTK type may appear in its headers (docs/ARCHITECTURE.md).
add_library(puttkin_core STATIC
  data/imu_recording.h
  data/marker_recording.h
  data/provenance.h
  data/recordings.cpp
  estimation/madgwick.cpp
  estimation/madgwick.h
  estimation/phase_segmentation.cpp
  estimation/phase_segmentation.h
  estimation/strapdown.cpp
  estimation/strapdown.h
  io/atomic_file.cpp
  io/atomic_file.h
  io/c3d_format.h
  io/c3d_reader.cpp
  io/c3d_writer.cpp
  io/c3d_writer.h
  io/csv_table_writer.cpp
  io/csv_table_writer.h
  io/file_format.cpp
  io/file_format.h
  io/imu_readers.h
  io/imu_timebase.cpp
  io/imu_timebase.h
  io/imu_writers.h
  io/marker_readers.h
  io/marker_writers.h
  io/numeric_table_reader.cpp
  io/read_error.cpp
  io/recording_summary.cpp
  io/recording_summary.h
  io/read_error.h
  io/session_file.cpp
  io/session_file.h
  io/text.cpp
  io/text.h
  io/vicon_csv_reader.cpp
  io/vicon_csv_writer.cpp
  io/xsens_dot_reader.cpp
  io/xsens_mt_manager_reader.cpp
  io/xsens_mt_manager_writer.cpp
  model/calibration.cpp
  model/calibration.h
  model/putter_model.cpp
  model/putter_model.h
  model/putter_model_json.cpp
  model/putter_model_json.h
  sim/imu_error_model.cpp
  sim/imu_error_model.h
  sim/quintic.cpp
  sim/quintic.h
  sim/stroke_motion.cpp
  sim/stroke_motion.h
  sim/session_writer.cpp
  sim/session_writer.h
  sim/stroke_simulator.cpp
  sim/stroke_simulator.h
  validation/frame_alignment.cpp
  validation/frame_alignment.h
  validation/marker_reference.cpp
  validation/marker_reference.h
  validation/metrics.cpp
  validation/metrics.h
  validation/resample.cpp
  validation/resample.h
  validation/rigid_fit.cpp
  validation/rigid_fit.h
  validation/time_sync.cpp
  validation/time_sync.h
)
add_library(Puttkin::core ALIAS puttkin_core)
target_include_directories(puttkin_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(puttkin_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE Ceres::ceres)
target_compile_definitions(puttkin_core PUBLIC PUTTKIN_VERSION="${PROJECT_VERSION}")
set_target_properties(puttkin_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
puttkin_set_warnings(puttkin_core)
