#include "base/Resources.h"

#include "base/Error.h"

#include <cstdlib>
#include <filesystem>
#include <vector>

namespace sarsnap::core {

namespace {

/// <exe dir>/../share/<name>, or empty where /proc/self/exe cannot be read.
std::string besideExecutable(const char* name)
{
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) return {};
    return (exe.parent_path().parent_path() / "share" / name).string();
}

} // namespace

std::string resourcePath(const std::string& relative)
{
    std::vector<std::string> dirs;
    if (const char* env = std::getenv("SARSNAP_RESOURCES"); env && *env) dirs.emplace_back(env);
    if (std::string d = besideExecutable("sarsnap"); !d.empty()) dirs.push_back(std::move(d));
    std::string searched;
    for (const auto& d : dirs) {
        const std::filesystem::path p = std::filesystem::path(d) / relative;
        if (std::filesystem::exists(p)) return p.string();
        searched += (searched.empty() ? "" : ", ") + d;
    }
    throw InputError(describe(
        relative, "", "resource not found in " + (searched.empty() ? std::string("(no folder: set SARSNAP_RESOURCES)") : searched)));
}

std::string defaultDataDir()
{
    if (const char* env = std::getenv("SARSNAP_DATA"); env && *env) return env;
    return besideExecutable("sarsnap-data");
}

} // namespace sarsnap::core
