#pragma once
// The sub-commands of sarsnap-cli; each gets the arguments after its name and returns the exit
// code. Input errors are thrown as core::InputError and reported by main().
#include <string>
#include <vector>

namespace sarsnap::cli {

int sceneCommand(const std::vector<std::string>& args);
int patchCommand(const std::vector<std::string>& args);
int snapshotCommand(const std::vector<std::string>& args);
int validateCommand(const std::vector<std::string>& args);
int benchCommand(const std::vector<std::string>& args);
int batchCommand(const std::vector<std::string>& args);
int batchReportCommand(const std::vector<std::string>& args);
int coverageCommand(const std::vector<std::string>& args);
int exerciseCommand(const std::vector<std::string>& args);
int sensorBenchCommand(const std::vector<std::string>& args);
int workbenchBenchCommand(const std::vector<std::string>& args); ///< re-run time per workbench panel
int paramsCommand(const std::vector<std::string>& args);         ///< every request field (sar/RequestFields.h)
int sweepCommand(const std::vector<std::string>& args);          ///< parameter sweeps (study/Sweep.h)
int renderCommand(const std::vector<std::string>& args);         ///< links VTK (sarsnap_otw), no Qt

} // namespace sarsnap::cli
