find_package(GTest 1.12 REQUIRED)
# BROAD's ground truth comes as HDF5: a test-only dependency, core never reads HDF5.
find_package(HDF5 REQUIRED COMPONENTS C)
include(GoogleTest)

# Unit tests of the core (no display needed). Real files from PUTTKIN_EXTERNAL_DATA_DIR are
# read when present; those tests skip with a message when the folder is absent.
add_executable(puttkin_core_tests
  core/test_atomic_file.cpp
  core/test_c3d_reader.cpp
  core/test_c3d_writer.cpp
  core/test_calibration.cpp
  core/test_csv_table_writer.cpp
  core/test_file_format.cpp
  core/test_frame_alignment.cpp
  core/test_fused_smoother.cpp
  core/test_imu_timebase.cpp
  core/test_imu_writers.cpp
  core/test_madgwick.cpp
  core/test_madgwick_broad.cpp
  core/test_malformed_inputs.cpp
  core/test_low_pass.cpp
  core/test_marker_reference.cpp
  core/test_numeric_table_reader.cpp
  core/test_phase_segmentation.cpp
  core/pipeline_scoring.h
  core/test_pipeline_registry.cpp
  core/test_pipelines.cpp
  core/test_putter_model.cpp
  core/test_putter_model_json.cpp
  core/test_putter_posing.cpp
  core/test_real_marker_files.cpp
  core/test_recording_summary.cpp
  core/test_resample.cpp
  core/test_rigid_fit.cpp
  core/test_rotation.cpp
  core/test_session_file.cpp
  core/test_settings_file.cpp
  core/test_stroke_motion.cpp
  core/test_stroke_simulator.cpp
  core/test_stroke_metrics.cpp
  core/test_trial_metrics.cpp
  core/test_strapdown.cpp
  core/test_text.cpp
  core/test_time_sync.cpp
  core/test_trajectory.cpp
  core/test_trial_series.cpp
  core/test_trial_validation.cpp
  core/test_validation_metrics.cpp
  core/test_vicon_csv_reader.cpp
  core/test_vicon_csv_writer.cpp
  core/test_xsens_dot_reader.cpp
  core/test_xsens_mt_manager_reader.cpp
  test_support.h
)
target_include_directories(puttkin_core_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(puttkin_core_tests PRIVATE
  PUTTKIN_EXTERNAL_DATA_DIR="${PUTTKIN_EXTERNAL_DATA_DIR}"
  PUTTKIN_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources")
target_link_libraries(puttkin_core_tests PRIVATE puttkin_core Ceres::ceres HDF5::HDF5
                      nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
gtest_discover_tests(puttkin_core_tests PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)

add_subdirectory(layering)
add_subdirectory(fuzz)
add_subdirectory(cli)
if(PUTTKIN_BUILD_GUI)
  add_subdirectory(ui)
endif()
if(PUTTKIN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
