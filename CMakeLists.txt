cmake_minimum_required(VERSION 3.25)
# C as well as CXX: Debian's VTK config needs MPI::MPI_C (see ARCHITECTURE.md).
project(sarsnap VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "SAR snapshot simulation workstation")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The baseline instruction set is x86-64-v2 (SSE4.2, POPCNT: any x86-64 CPU since about 2009), so
# the build and the DEB made from it run on other machines; the hot loops are compiled again for
# x86-64-v3 (AVX2) and x86-64-v4 (AVX-512) and the CPU picks at run time (GCC target_clones,
# base/CpuDispatch.h; the explicit AVX-512 paths check the CPU once). -ffp-contract=off keeps the
# bytes: no fused multiply-add where the source has a multiply and an add, so every path gives the
# same outputs (tests/golden; tests/portability runs them under qemu as older CPUs).
# SARSNAP_NATIVE_ARCH (opt-in) compiles everything for the build machine alone (-march=native, no
# clones): for that machine only, never for a package.
option(SARSNAP_NATIVE_ARCH "Compile for the build machine's instruction set only (-march=native; not portable)" OFF)
add_compile_options(-ffp-contract=off)
if(SARSNAP_NATIVE_ARCH)
  add_compile_options(-march=native)
  add_compile_definitions(SARSNAP_NATIVE_ARCH=1)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  add_compile_options(-march=x86-64-v2)
endif()
# Every target with the same warnings (system headers, Qt's and VTK's among them, are not ours).
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wall> $<$<COMPILE_LANGUAGE:CXX>:-Wextra>)

# GeographicLib ships a Find module, not a config file.
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)

include(GNUInstallDirs)
find_package(GDAL CONFIG REQUIRED)
find_package(GeographicLib REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(nlohmann_json 3.10 REQUIRED)
# SARSNAP_GUI OFF builds sim_core and sarsnap-cli alone, with neither Qt nor VTK (a batch or
# cluster node): no workstation, no out-the-window view (so no `render` command), no test suite.
option(SARSNAP_GUI "Build the workstation (Qt 6), the out-the-window view (VTK) and the test suite" ON)
if(SARSNAP_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Concurrent Test LinguistTools)
  qt_standard_project_setup()
  # VTK for the out-the-window view (otw/OtwScene, shown by widgets/PerspectiveView; sarsnap-cli
  # render), never for sim_core. Debian's VTK 9.1 config needs MPI::MPI_C first; its Qt module is
  # Qt 5, so only the rendering modules are used (see widgets/PerspectiveView.h).
  find_package(MPI COMPONENTS C)
  find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel FiltersCore FiltersGeneral FiltersSources
               RenderingCore RenderingOpenGL2)
endif()

# Default tables (materials, reflectivity, mappings) live in resources/ and are looked up at
# run time beside the executable (base/Resources.h): $SARSNAP_RESOURCES, else
# <exe dir>/../share/sarsnap. The build tree gets the same layout as an install by links, so its
# executables (build/app, build/tests) find the source tree's tables and ../shared/data with no
# path compiled in.
file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/share")
file(CREATE_LINK "${CMAKE_CURRENT_SOURCE_DIR}/resources" "${CMAKE_BINARY_DIR}/share/sarsnap" SYMBOLIC)
file(CREATE_LINK "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" "${CMAKE_BINARY_DIR}/share/sarsnap-data" SYMBOLIC)

add_subdirectory(sim_core)
if(SARSNAP_GUI)
  add_subdirectory(otw)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)
add_subdirectory(resources)

# CPack: a Debian package whose dependencies dpkg-shlibdeps derives from the binaries.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME sarsnap)
set(CPACK_PACKAGE_CONTACT "sarsnap developers <dev@sarsnap.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "SAR snapshot simulation workstation")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "gdal-data, libqt6widgets6, qt6-qpa-plugins")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
include(CPack)

include(CTest)
if(BUILD_TESTING AND SARSNAP_GUI)
  add_subdirectory(tests)
endif()
