#pragma once
// The radar-mode table (resources/radar_modes.json): per mode the speckle scale and the
// intensity threshold below which no noise is added.
#include <map>
#include <string>

namespace sarsnap::core {

struct RadarMode {
    std::string name;
    double sigma = 0.0;      ///< Rayleigh scale parameter, grey levels
    double threshold = -1.0; ///< < 0: use the global default
    std::string description;
};

/// A request's own sigma and threshold for one mode of the table (request JSON "radarModes":
/// {"search": {"sigma": 12, "threshold": 20}}): the experimenter's edit of the table, carried
/// by the request so that a session reproduces it. Same meaning as the file's fields.
struct RadarModeValues {
    double sigma = 0.0;      ///< grey levels, >= 0
    double threshold = -1.0; ///< < 0: the global default
};

/// The threshold of a mode that gives none (the report's shadow and water levels stay clean).
inline constexpr double kDefaultNoiseThreshold = 16.0;

/// The speckle a snapshot applies: the request's sigma and threshold where set (>= 0), else the
/// mode's, and for the threshold kDefaultNoiseThreshold when the mode has none either.
struct NoiseInUse {
    double sigma = 0, threshold = kDefaultNoiseThreshold;
};
inline NoiseInUse noiseInUse(double requestSigma, double requestThreshold, const RadarMode& mode)
{
    return {requestSigma >= 0 ? requestSigma : mode.sigma, requestThreshold >= 0 ? requestThreshold
                                                           : mode.threshold >= 0 ? mode.threshold
                                                                                 : kDefaultNoiseThreshold};
}

/// resources/radar_modes.json (or a given file).
class RadarModeTable {
public:
    static RadarModeTable loadDefault();
    static RadarModeTable load(const std::string& path);
    /// Throws InputError naming the mode and listing the known ones.
    const RadarMode& mode(const std::string& name) const;
    const std::map<std::string, RadarMode>& modes() const { return modes_; }
    const std::string& defaultMode() const { return default_; }
    /// A copy with `values` in place of the named modes' sigma and threshold; InputError naming
    /// the mode (field radarModes.NAME) for one the table does not have.
    RadarModeTable withValues(const std::map<std::string, RadarModeValues>& values) const;

private:
    std::map<std::string, RadarMode> modes_;
    std::string default_, path_;
};

} // namespace sarsnap::core
