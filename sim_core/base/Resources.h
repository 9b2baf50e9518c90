#pragma once
// Where the default tables live: $SARSNAP_RESOURCES, else share/sarsnap beside the executable's
// folder (bin/../share/sarsnap in an install; in a build tree, <build>/share/sarsnap, which CMake
// links to the source tree's resources/). Nothing of the build machine's paths is compiled in, so
// an installed package finds its tables wherever it was put.
#include <string>

namespace sarsnap::core {

/// Absolute path of a file under resources/ (e.g. "materials.json"). Throws InputError naming the
/// file and every folder searched when it is in none of them.
std::string resourcePath(const std::string& relative);

/// The folder of the real-data cases (../shared/data beside the source tree) for the commands
/// that default to it: $SARSNAP_DATA, else share/sarsnap-data beside the executable's folder (a
/// build tree links it to ../shared/data; an install has none unless one is put there). May not
/// exist; the caller says so.
std::string defaultDataDir();

} // namespace sarsnap::core
