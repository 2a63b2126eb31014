cmake_minimum_required(VERSION 3.25)
project(BalanceStudio VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Authoring of optimal-jerk motion scripts for the G-Balance training robot")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(BS_BUILD_TESTS "Build the test suite" ON)
option(BS_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
# libFuzzer targets of tests/fuzz (docs/fuzzing.md): the readers' libraries get libFuzzer's coverage
# instrumentation. libFuzzer is Clang's: asked for with another compiler, the configuration stops
# rather than build a tree without the targets that were asked for.
option(BS_FUZZ "Build the libFuzzer targets (tests/fuzz; needs Clang)" OFF)
if(BS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "BS_FUZZ=ON needs Clang (libFuzzer is part of Clang), but the C++ compiler "
                        "is ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER}. Use the `asan` preset "
                        "(cmake --preset asan) or set CXX=clang++-14 in a new build folder.")
  endif()
  if(NOT BS_BUILD_TESTS)
    message(FATAL_ERROR "BS_FUZZ=ON needs BS_BUILD_TESTS=ON (the targets are in tests/fuzz)")
  endif()
  if(NOT CMAKE_CXX_FLAGS MATCHES "sanitize=address")
    message(WARNING "BS_FUZZ=ON without AddressSanitizer in CMAKE_CXX_FLAGS: the fuzz targets "
                    "find crashes only, no memory errors or leaks (the `asan` preset sets it)")
  endif()
endif()
# Precompiled Qt, Eigen and standard headers: about half the compile time of a clean build.
option(BS_PCH "Precompile the common system headers" ON)

# Every dependency comes from Debian 12's packages; nothing is downloaded.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Boost.Math (header-only, libboost-dev): the F distribution's quantiles of the sway measures.
find_package(Boost 1.74 REQUIRED)
# libnlopt-dev and libnlopt-cxx-dev both install an "NLopt" config; nlopt.hpp is a header-only
# wrapper over the C API that either library provides.
find_package(NLopt 2.7 REQUIRED CONFIG)
if(TARGET NLopt::nlopt_cxx)
  set(BS_NLOPT NLopt::nlopt_cxx)
else()
  set(BS_NLOPT NLopt::nlopt)
endif()
find_package(LAPACK REQUIRED)
find_path(LAPACKE_INCLUDE_DIR lapacke.h REQUIRED)
find_library(LAPACKE_LIBRARY lapacke REQUIRED)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Test)
# The window (widgets/, app/): Qt Widgets and Qt Charts.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Charts)
# The 3D view (widgets/): Qt Quick 3D embedded with QQuickWidget.
find_package(Qt6 6.4 REQUIRED COMPONENTS Quick QuickWidgets Quick3D)
find_package(Qt6 6.4 REQUIRED COMPONENTS LinguistTools)
# Scene files (glTF, FBX, OBJ, ...) are read and the glTF animation written through Assimp.
find_package(assimp 5.2 REQUIRED CONFIG)
# SHA-256 of the motion files' samples (libcrypto uses the processor's SHA instructions).
find_package(OpenSSL 3.0 REQUIRED COMPONENTS Crypto)
qt_standard_project_setup()

# Warnings for the project's own targets only.
add_library(bs_warnings INTERFACE)
target_compile_options(bs_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                             -Wno-sign-conversion)

# The system headers most of a layer's files include, precompiled once per library (BS_PCH); the
# tests reuse theirs per folder (tests/CMakeLists.txt).
set(bs_pch_planner_headers <Eigen/Core> <algorithm> <array> <cmath> <functional> <limits> <memory>
    <optional> <sstream> <string> <vector>)
set(bs_pch_model_headers ${bs_pch_planner_headers} <QByteArray> <QCoreApplication> <QDir> <QFile>
    <QFileInfo> <QJsonArray> <QJsonDocument> <QJsonObject> <QRegularExpression> <QString>
    <QStringList>)
set(bs_pch_widgets_headers ${bs_pch_model_headers} <QAction> <QApplication> <QChart> <QComboBox>
    <QDoubleSpinBox> <QLabel> <QLineEdit> <QPushButton> <QTableView> <QUndoStack> <QWidget>)
function(bs_precompile target layer)
  if(BS_PCH)
    target_precompile_headers(${target} PRIVATE ${bs_pch_${layer}_headers})
  endif()
endfunction()

add_subdirectory(planner)
add_subdirectory(model)
if(BS_FUZZ)
  # Coverage for libFuzzer in the libraries that read outside data (the targets link libFuzzer).
  target_compile_options(planner PRIVATE -fsanitize=fuzzer-no-link)
  target_compile_options(model PRIVATE -fsanitize=fuzzer-no-link)
endif()
add_subdirectory(widgets)
add_subdirectory(app)

if(BS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BS_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# Installation and the Debian package (cmake --install, cpack -G DEB).
add_subdirectory(assets)
set(CPACK_PACKAGE_NAME balance-studio)
set(CPACK_PACKAGE_VENDOR "Balance Studio developers")
set(CPACK_PACKAGE_CONTACT "Balance Studio developers <balance-studio@example.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Author optimal-jerk motion scripts for the G-Balance training platform")
# The extended description, one line per line of the control file (lintian: at most 80 columns).
set(CPACK_PACKAGE_DESCRIPTION
    "Balance Studio plans smooth (optimal-jerk) motions of the six cylinders of\n"
    "the G-Balance gait and balance trainer within their limits, verifies them\n"
    "exactly and exports them linked to a VR scene.")
string(CONCAT CPACK_PACKAGE_DESCRIPTION ${CPACK_PACKAGE_DESCRIPTION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# dpkg-shlibdeps derives the library dependencies (Qt 6, NLopt, LAPACK, Assimp) from the binary.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Loaded at run time, so invisible to dpkg-shlibdeps: Qt's platform plugins (xcb, wayland) and
# the QML modules the 3D view imports (QtQuick, its QtQml.WorkerScript, QtQuick3D).
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "qt6-qpa-plugins, qml6-module-qtquick, qml6-module-qtqml-workerscript, qml6-module-quick3d")
# Qt's own strings in Chinese, and a font that has the characters.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-translations-l10n, fonts-noto-cjk")
# The program stripped, its debug symbols apart in balance-studio-dbgsym (.ddeb); this strips by
# itself (CPACK_STRIP_FILES would strip before the symbols are saved). Needs a build with debug
# information (RelWithDebInfo, the default).
set(CPACK_DEBIAN_DEBUGINFO_PACKAGE ON)
set(CPACK_GENERATOR DEB)
include(CPack)
