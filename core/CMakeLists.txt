# puttkin_core: the Qt-free heart of Puttkin. Links only Eigen, Ceres, NLopt and json;
# no Qt or VTK type may appear in its headers (docs/ARCHITECTURE.md).
add_library(puttkin_core STATIC
  analysis/session_analysis.cpp
  analysis/session_analysis.h
  analysis/session_table.cpp
  analysis/session_table.h
  analysis/stroke_metrics.cpp
  analysis/stroke_metrics.h
  analysis/trial_analysis.cpp
  analysis/trial_analysis.h
  analysis/trial_files.cpp
  analysis/trial_files.h
  analysis/trial_series.cpp
  analysis/trial_series.h
  data/imu_recording.h
  data/marker_recording.h
  data/provenance.h
  data/recordings.cpp
  estimation/madgwick.cpp
  estimation/madgwick.h
  common/resources.cpp
  common/resources.h
  common/run_control.h
  estimation/phase_segmentation.cpp
  estimation/phase_segmentation.h
  estimation/pipeline.cpp
  estimation/pipeline.h
  estimation/pipeline_settings.cpp
  estimation/pipeline_settings.h
  estimation/sensor_pass.h
  estimation/sqp_optimiser.cpp
  estimation/sqp_optimiser.h
  estimation/strapdown.cpp
  estimation/strapdown.h
  estimation/stroke_problem.cpp
  estimation/stroke_problem.h
  io/analysis_writer.cpp
  io/analysis_writer.h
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
  io/settings_file.cpp
  io/settings_file.h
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
  model/putter_posing.cpp
  model/putter_posing.h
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
  validation/trial_validation.cpp
  validation/trial_validation.h
)
add_library(Puttkin::core ALIAS puttkin_core)
target_include_directories(puttkin_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(puttkin_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE Ceres::ceres NLopt::nlopt)
target_compile_definitions(puttkin_core PUBLIC PUTTKIN_VERSION="${PROJECT_VERSION}")
# Where findResource()/findSampleSession() look last: the trees this build came from.
set_source_files_properties(common/resources.cpp PROPERTIES COMPILE_DEFINITIONS
  "PUTTKIN_SOURCE_RESOURCES_DIR=\"${PROJECT_SOURCE_DIR}/resources\";PUTTKIN_BUILD_SAMPLE_SESSION_DIR=\"${PROJECT_BINARY_DIR}/sample-session\"")
set_target_properties(puttkin_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
puttkin_set_warnings(puttkin_core)
