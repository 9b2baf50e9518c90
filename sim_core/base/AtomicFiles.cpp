#include "base/AtomicFiles.h"

#include "base/Error.h"

#include <cstdio>
#include <filesystem>
#include <system_error>
#include <unistd.h>

namespace sarsnap::core {

namespace fs = std::filesystem;

AtomicFiles::~AtomicFiles()
{
    if (committed_) return;
    for (const Entry& e : entries_) {
        std::error_code ec;
        fs::remove(e.temp, ec);
    }
}

std::string AtomicFiles::add(const std::string& finalPath)
{
    const fs::path p(finalPath);
    const fs::path temp = p.parent_path() / ("." + p.stem().string() + ".part" + std::to_string(::getpid()) + p.extension().string());
    entries_.push_back({temp.string(), finalPath});
    return temp.string();
}

std::vector<std::string> AtomicFiles::commit()
{
    std::vector<std::string> done;
    for (const Entry& e : entries_) {
        std::error_code ec;
        fs::rename(e.temp, e.final, ec);
        if (ec) throw InputError(describe(e.final, "", "cannot write (rename from " + e.temp + "): " + ec.message()));
        done.push_back(e.final);
    }
    committed_ = true;
    return done;
}

void refuseOutputsThatAreInputs(const std::vector<std::string>& outputs, const std::vector<std::string>& inputs)
{
    for (const std::string& in : inputs) {
        if (in.empty() || in == "default" || in.rfind("/vsi", 0) == 0) continue;
        std::error_code ec;
        if (!fs::exists(in, ec)) continue;
        for (const std::string& out : outputs) {
            if (fs::exists(out, ec) ? fs::equivalent(in, out, ec) : fs::weakly_canonical(in, ec) == fs::weakly_canonical(out, ec))
                throw InputError(
                    describe(out, "", "is an input of this run (" + in + "); refusing to overwrite it: choose another output name"));
        }
    }
}

} // namespace sarsnap::core
