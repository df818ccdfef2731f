cmake_minimum_required(VERSION 3.22)
# C is enabled on purpose: Debian's VTK 9.1 config probes MPI, which needs the C language.
project(Puttkin VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Putting-stroke analysis from inertial sensors")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PUTTKIN_BUILD_GUI "Build the Qt/VTK workstation (ui library and puttkin)" ON)
option(PUTTKIN_BUILD_TESTS "Build the unit and GUI tests" ON)
option(PUTTKIN_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(PUTTKIN_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(PUTTKIN_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(PUTTKIN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

find_program(PUTTKIN_CCACHE ccache)
if(PUTTKIN_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${PUTTKIN_CCACHE}")
  set(CMAKE_C_COMPILER_LAUNCHER "${PUTTKIN_CCACHE}")
endif()

# Where the real files that nobody here wrote live (read by tests when present).
set(PUTTKIN_EXTERNAL_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data/external"
    CACHE PATH "Folder of external real-world test files (tests skip when absent)")

include(GNUInstallDirs)
include(cmake/PuttkinWarnings.cmake)

if(PUTTKIN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  # Eigen switches to its own aligned malloc under ASan, while Debian's (uninstrumented)
  # libceres frees Eigen buffers with plain free(): keep one allocation scheme on both sides.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Ceres 2.1 REQUIRED)
find_package(NLopt 2.7 REQUIRED)

add_subdirectory(core)
add_subdirectory(app/cli)
add_subdirectory(resources)

if(PUTTKIN_BUILD_GUI)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Charts PrintSupport Concurrent Svg Test)
  # Debian's VTK 9.1 package needs MPI found before VTK itself.
  find_package(MPI REQUIRED COMPONENTS C)
  find_package(VTK 9.1 REQUIRED COMPONENTS
               GUISupportQt RenderingOpenGL2 RenderingCore InteractionStyle
               RenderingAnnotation RenderingFreeType FiltersSources FiltersCore IOImage
               CommonCore CommonDataModel CommonMath)
  add_subdirectory(ui)
  add_subdirectory(app/gui)
endif()

if(PUTTKIN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

add_subdirectory(packaging)
