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

# The hot loops are written for the compiler to vectorise; with the build machine's own
# instruction set (AVX-512 here: eight doubles a vector instead of SSE2's two, and gathers) the
# 1024 incidence and noise stages take about half the CPU time (README, "What changed for
# speed"). -ffp-contract=off keeps the bytes: no fused multiply-add where the source has a
# multiply and an add, so the outputs are the same whatever the instruction set (tests/golden
# passes on both builds). Turn it off for a package meant for other machines (cpack below) and
# for valgrind, which cannot decode AVX-512.
option(SARSNAP_NATIVE_ARCH "Compile for the build machine's instruction set (-march=native)" ON)
add_compile_options(-ffp-contract=off)
if(SARSNAP_NATIVE_ARCH)
  add_compile_options(-march=native)
endif()

# GeographicLib ships a Find module, not a config file.
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)

include(GNUInstallDirs)
find_package(GDAL CONFIG REQUIRED)
find_package(GeographicLib REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Concurrent Test LinguistTools)
qt_standard_project_setup()
# VTK for the out-the-window view (widgets/OtwScene, shown by PerspectiveView; sarsnap-cli render),
# never for sim_core. Debian's VTK 9.1 config needs MPI::MPI_C first; its Qt module is Qt 5, so
# only the rendering modules are used (see widgets/PerspectiveView.h for how VTK gets into Qt).
find_package(MPI COMPONENTS C)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel FiltersCore FiltersGeneral FiltersSources
             RenderingCore RenderingOpenGL2)

# Default tables (materials, reflectivity, mappings) live in resources/ and are looked up at
# run time: first $SARSNAP_RESOURCES, then the install location, then this source tree.
set(SARSNAP_SOURCE_RESOURCES "${CMAKE_CURRENT_SOURCE_DIR}/resources")
set(SARSNAP_INSTALL_RESOURCES "${CMAKE_INSTALL_FULL_DATADIR}/sarsnap")

add_subdirectory(sim_core)
add_subdirectory(widgets)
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
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
