# froth: the OpenFOAM-free foam core, its programs and its unit tests.
# The function object (src/functionObjects/froth) is built separately with wmake.
cmake_minimum_required(VERSION 3.16)
project(froth LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# The core is linked statically into libfroth.so, so it must be position independent.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# Off: the hot loops also get an x86-64-v3 (AVX2, FMA) copy, chosen at load
# time (froth/CpuClones.h).  On: baseline code only.
option(FROTH_PORTABLE "baseline x86-64 code only (no AVX2 copies chosen at run time)" OFF)
if(FROTH_PORTABLE)
  add_compile_definitions(FROTH_PORTABLE)
endif()

# Sanitizers (Allwmake --sanitize, in a build directory of its own): these
# flags compile and link every target, programs and tests included.
set(FROTH_SANITIZE_FLAGS "" CACHE STRING
  "sanitizer flags for every target, e.g. -fsanitize=address,undefined -fno-omit-frame-pointer")
if(FROTH_SANITIZE_FLAGS)
  separate_arguments(froth_sanitize_flags UNIX_COMMAND "${FROTH_SANITIZE_FLAGS}")
  add_compile_options(${froth_sanitize_flags})
  add_link_options(${froth_sanitize_flags})
endif()

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GTest REQUIRED)

# The function object (wmake) includes the core's headers, which use Eigen:
# tell Allwmake where Eigen's headers are.
get_target_property(FROTH_EIGEN_INCLUDE Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
file(WRITE ${PROJECT_BINARY_DIR}/eigen-include-dir "${FROTH_EIGEN_INCLUDE}")

add_subdirectory(core)
add_subdirectory(dynamics)
add_subdirectory(apps)

enable_testing()
add_subdirectory(${PROJECT_SOURCE_DIR}/../tests ${PROJECT_BINARY_DIR}/tests)

# Version of the core, compiled into frothCore so the function object proves it links.
target_sources(frothCore PRIVATE ${PROJECT_SOURCE_DIR}/core/src/version.cpp)

# Programs go to FOAM_USER_APPBIN (the install prefix Allwmake sets), on the PATH of etc/bashrc.
install(TARGETS frothBench frothVerify frothFuzz RUNTIME DESTINATION bin)
