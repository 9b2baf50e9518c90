// sarsnap-cli: the command line tool. Uses sim_core (and, for `render` only, the VTK scene), no Qt;
// batch runs need no display, `render` an X display (xvfb-run).
#include "Commands.h"

#include "base/Error.h"
#include "base/Memory.h"
#include "base/OpenCvThreads.h"

#include <cpl_error.h>

#include <cstdio>
#include <exception>
#include <csignal>
#include <iostream>
#include <string>
#include <vector>

namespace {

const char* kUsage = "usage: sarsnap-cli COMMAND [options]   (COMMAND --help for its options)\n"
                     "commands:\n"
                     "  scene info SOURCE   what a scene manifest, DEM or feature file holds\n"
                     "  patch ...           the geometry of a request (radar position, ranges, squint, depression)\n"
                     "  snapshot ...        simulate a SAR snapshot and write PNG, GeoTIFF, JSON (and layers)\n"
                     "  validate ...        shadows and incidence against gdal_viewshed and gdaldem (prints agreement)\n"
                     "  bench ...           speed against error for every fidelity preset (Markdown, CSV, plot)\n"
                     "  batch JOBS ...      one shard of a job list (Slurm / Kubernetes arrays), resumable\n"
                     "  batch-report DIR    a batch's done-records as CSV and a summary\n"
                     "  coverage ...        the ground the radar sees from the ownship, as a GeoTIFF\n"
                     "  exercise ...        exercise files: check, pre-render every trial, score trainees' results\n"
                     "  bench-sensors ...   speed of the visual and IR plan views and their thermal tables\n"
                     "  bench-workbench ... re-run time of one edit in each workbench panel\n"
                     "  sweep ...           a parameter sweep: every combination of --vary values, images, contact sheet, CSV\n"
                     "  render ...          the out-the-window perspective view (VTK, offscreen) to a PNG; --bench its frame rate\n"
                     "  params [--json]     every request field: default, allowed values, unit, stage, description\n";

} // namespace

int main(int argc, char** argv)
{
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        std::cout << kUsage;
        return args.empty() ? 2 : 0;
    }
    // Past a file-size limit (ulimit -f) a write should fail with EFBIG and be reported, naming
    // the file, instead of the process dying of SIGXFSZ with half a file.
    std::signal(SIGXFSZ, SIG_IGN);
    // GDAL's own warnings would interleave with our output; our errors carry GDAL's message.
    CPLSetErrorHandler(CPLQuietErrorHandler);
    sarsnap::core::retainLayerMemory();
    const std::string cmd = args[0];
    args.erase(args.begin());
    try {
        sarsnap::core::applyOpenCvThreadsVariable(); // Debian's OpenCV ignores it (base/OpenCvThreads.h)
        if (cmd == "scene") return sarsnap::cli::sceneCommand(args);
        if (cmd == "patch") return sarsnap::cli::patchCommand(args);
        if (cmd == "snapshot") return sarsnap::cli::snapshotCommand(args);
        if (cmd == "validate") return sarsnap::cli::validateCommand(args);
        if (cmd == "bench") return sarsnap::cli::benchCommand(args);
        if (cmd == "batch") return sarsnap::cli::batchCommand(args);
        if (cmd == "batch-report") return sarsnap::cli::batchReportCommand(args);
        if (cmd == "coverage") return sarsnap::cli::coverageCommand(args);
        if (cmd == "exercise") return sarsnap::cli::exerciseCommand(args);
        if (cmd == "bench-sensors") return sarsnap::cli::sensorBenchCommand(args);
        if (cmd == "bench-workbench") return sarsnap::cli::workbenchBenchCommand(args);
        if (cmd == "sweep") return sarsnap::cli::sweepCommand(args);
#if SARSNAP_WITH_OTW
        if (cmd == "render") return sarsnap::cli::renderCommand(args);
#else
        if (cmd == "render")
            throw sarsnap::core::InputError("render: this sarsnap-cli was built without the out-the-window view (VTK); "
                                            "configure with -DSARSNAP_GUI=ON");
#endif
        if (cmd == "params") return sarsnap::cli::paramsCommand(args);
        std::cerr << "sarsnap-cli: unknown command '" << cmd << "'\n" << kUsage;
        return 2;
    } catch (const sarsnap::core::InputError& e) {
        std::cerr << "sarsnap-cli: error: " << e.what() << "\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "sarsnap-cli: internal error: " << e.what() << "\n";
        return 3;
    }
}
