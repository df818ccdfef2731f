# The Qt-free heart of Puttkin: one static library per folder (layer), each linking only the
# layers below it that it may use (docs/ARCHITECTURE.md). Links only Eigen, Ceres, NLopt and
# json; no Qt or VTK type may appear in its headers.
#
# The build enforces the layering. The repository root is on no core target's include path:
# each layer gets an include root of its own in the build tree, <build>/core-include/<layer>,
# holding only core/<layer> (a symbolic link to the source folder), and passes it on to the
# targets that link it. A file of a layer therefore finds its own headers and its
# dependencies' ("core/model/putter_model.h"), and an include of any other layer's header
# fails to compile: "core/session/session_file.h: No such file or directory". The test
# core.layering (tests/layering) proves it for every pair of layers.

set(PUTTKIN_CORE_INCLUDE_ROOT ${PROJECT_BINARY_DIR}/core-include)

# puttkin_core_layer(<layer> [DEPENDS <layer>...] SOURCES <file>...): the library
# puttkin_<layer> of the folder core/<layer>, linking the layers it DEPENDS on (declared
# earlier). Records the layers a file of it may include (itself and, transitively, what it
# depends on) in the global property PUTTKIN_CORE_LAYER_REACH_<layer>, and one of its headers
# in PUTTKIN_CORE_LAYER_HEADER_<layer>, for the layering test.
function(puttkin_core_layer layer)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "DEPENDS;SOURCES")
  set(root ${PUTTKIN_CORE_INCLUDE_ROOT}/${layer})
  file(MAKE_DIRECTORY ${root}/core)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${layer} ${root}/core/${layer} SYMBOLIC)

  list(TRANSFORM arg_SOURCES PREPEND ${layer}/ OUTPUT_VARIABLE sources)
  add_library(puttkin_${layer} STATIC ${sources})
  target_include_directories(puttkin_${layer} PUBLIC $<BUILD_INTERFACE:${root}>)
  set(reach ${layer})
  foreach(dependency IN LISTS arg_DEPENDS)
    if(NOT TARGET puttkin_${dependency})
      message(FATAL_ERROR "core layer ${layer} depends on ${dependency}, not declared before it")
    endif()
    target_link_libraries(puttkin_${layer} PUBLIC puttkin_${dependency})
    get_property(below GLOBAL PROPERTY PUTTKIN_CORE_LAYER_REACH_${dependency})
    list(APPEND reach ${below})
  endforeach()
  list(REMOVE_DUPLICATES reach)
  set_target_properties(puttkin_${layer} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  puttkin_set_warnings(puttkin_${layer})

  list(FILTER arg_SOURCES INCLUDE REGEX "\\.h$")
  list(GET arg_SOURCES 0 header)
  set_property(GLOBAL APPEND PROPERTY PUTTKIN_CORE_LAYERS ${layer})
  set_property(GLOBAL PROPERTY PUTTKIN_CORE_LAYER_REACH_${layer} ${reach})
  set_property(GLOBAL PROPERTY PUTTKIN_CORE_LAYER_HEADER_${layer} core/${layer}/${header})
endfunction()

# Progress and cooperative cancellation, resources, small statistics, rotations and units.
puttkin_core_layer(common SOURCES
  resources.cpp
  resources.h
  rotation.h
  run_control.h
  settings_schema.cpp
  settings_schema.h
  statistics.h
  units.h
)
target_link_libraries(puttkin_common PUBLIC Eigen3::Eigen)
# The program's version, which the summary, the report and both programs print.
target_compile_definitions(puttkin_common PUBLIC PUTTKIN_VERSION="${PROJECT_VERSION}")
# Where findResource()/findSampleSession() look last: the trees this build came from.
set_source_files_properties(common/resources.cpp PROPERTIES COMPILE_DEFINITIONS
  "PUTTKIN_SOURCE_RESOURCES_DIR=\"${PROJECT_SOURCE_DIR}/resources\";PUTTKIN_BUILD_SAMPLE_SESSION_DIR=\"${PROJECT_BINARY_DIR}/sample-session\"")

# Recordings and trajectories as values.
puttkin_core_layer(data DEPENDS common SOURCES
  imu_recording.h
  marker_recording.h
  provenance.h
  recordings.cpp
  trajectory.h
)
target_link_libraries(puttkin_data PUBLIC Eigen3::Eigen)

# The DH putter model, its posing and its calibration from a static capture.
puttkin_core_layer(model DEPENDS data common SOURCES
  calibration.cpp
  calibration.h
  putter_model.cpp
  putter_model.h
  putter_posing.cpp
  putter_posing.h
)
target_link_libraries(puttkin_model PRIVATE Ceres::ceres)

# File formats: the recording readers and writers, the putter model file, CSV tables.
puttkin_core_layer(io DEPENDS model data common SOURCES
  atomic_file.cpp
  atomic_file.h
  c3d_format.h
  c3d_reader.cpp
  c3d_writer.cpp
  c3d_writer.h
  csv_table_writer.cpp
  csv_table_writer.h
  file_format.cpp
  file_format.h
  imu_readers.h
  imu_timebase.cpp
  imu_timebase.h
  imu_writers.h
  marker_readers.h
  marker_writers.h
  numeric_table_reader.cpp
  putter_model_json.cpp
  putter_model_json.h
  read_error.cpp
  read_error.h
  recording_summary.cpp
  recording_summary.h
  text.cpp
  text.h
  vicon_csv_reader.cpp
  vicon_csv_writer.cpp
  xsens_dot_reader.cpp
  xsens_mt_manager_reader.cpp
  xsens_mt_manager_writer.cpp
)
target_link_libraries(puttkin_io PRIVATE nlohmann_json::nlohmann_json)

# The strict JSON reader of the documents (core/io_internal/json_document.h): its interface is
# nlohmann's JSON type, which the readers navigate, so it is on no public include path. It is
# compiled into io (the putter model file) and seen, through a private include root of its
# own, by io and session (the settings and session files) only, which link nlohmann PRIVATE.
set(PUTTKIN_JSON_DOCUMENT_ROOT ${PUTTKIN_CORE_INCLUDE_ROOT}/io-internal)
file(MAKE_DIRECTORY ${PUTTKIN_JSON_DOCUMENT_ROOT}/core)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/io_internal
     ${PUTTKIN_JSON_DOCUMENT_ROOT}/core/io_internal SYMBOLIC)
target_sources(puttkin_io PRIVATE io_internal/json_document.cpp io_internal/json_document.h)
target_include_directories(puttkin_io PRIVATE ${PUTTKIN_JSON_DOCUMENT_ROOT})

# Filters, pipelines, optimisers: IMU data and the model only, never io, markers or truth.
puttkin_core_layer(estimation DEPENDS model data common SOURCES
  fused_smoother.cpp
  fused_smoother.h
  madgwick.cpp
  madgwick.h
  phase_segmentation.cpp
  phase_segmentation.h
  pipeline.cpp
  pipeline.h
  pipeline_settings.cpp
  pipeline_settings.h
  sensor_pass.h
  sqp_optimiser.cpp
  sqp_optimiser.h
  strapdown.cpp
  strapdown.h
  stroke_problem.cpp
  stroke_problem.h
)
target_link_libraries(puttkin_estimation PRIVATE Ceres::ceres NLopt::nlopt)

# The marker reference, sync, alignment and metrics of estimation results.
puttkin_core_layer(validation DEPENDS estimation model data common SOURCES
  frame_alignment.cpp
  frame_alignment.h
  low_pass.cpp
  low_pass.h
  marker_reference.cpp
  marker_reference.h
  metrics.cpp
  metrics.h
  resample.cpp
  resample.h
  rigid_fit.cpp
  rigid_fit.h
  time_sync.cpp
  time_sync.h
  trial_validation.cpp
  trial_validation.h
  validation_settings.cpp
  validation_settings.h
)

# One trial end to end from recordings, the session tables, the stroke metrics.
puttkin_core_layer(analysis DEPENDS validation estimation io model data common SOURCES
  analysis_settings.h
  session_table.cpp
  session_table.h
  stroke_metrics.cpp
  stroke_metrics.h
  trial_analysis.cpp
  trial_analysis.h
  trial_metrics.cpp
  trial_metrics.h
  trial_series.cpp
  trial_series.h
)

# The top of core: the session and settings documents, a session trial read and analysed,
# the files an analysis writes (summary.json, trajectories), the report's content.
puttkin_core_layer(session DEPENDS analysis validation estimation io model data common SOURCES
  analysis_writer.cpp
  analysis_writer.h
  session_analysis.cpp
  session_analysis.h
  session_file.cpp
  session_file.h
  session_report.cpp
  session_report.h
  settings_file.cpp
  settings_file.h
  trial_files.cpp
  trial_files.h
)
target_link_libraries(puttkin_session PRIVATE nlohmann_json::nlohmann_json)
target_include_directories(puttkin_session PRIVATE ${PUTTKIN_JSON_DOCUMENT_ROOT})

# The stroke simulator and the simulated session it writes.
puttkin_core_layer(sim DEPENDS session io model data common SOURCES
  imu_error_model.cpp
  imu_error_model.h
  quintic.cpp
  quintic.h
  session_writer.cpp
  session_writer.h
  simulator_degrees.h
  stroke_motion.cpp
  stroke_motion.h
  stroke_simulator.cpp
  stroke_simulator.h
)
target_link_libraries(puttkin_sim PRIVATE nlohmann_json::nlohmann_json)

# Every layer, for the programs, the ui and the tests.
add_library(puttkin_core INTERFACE)
add_library(Puttkin::core ALIAS puttkin_core)
target_link_libraries(puttkin_core INTERFACE puttkin_sim puttkin_session)
