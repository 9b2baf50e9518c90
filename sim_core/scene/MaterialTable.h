#pragma once
// The report's two tables: surface material -> 5-bit reflectivity index (materials.json), and
// reflectivity index -> 8-bit reflectivity (reflectivity.json). Both are editable data files.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace sarsnap::core {

struct Material {
    std::string name;
    int reflectivityIndex = 0;      ///< 0..31
    bool water = false;             ///< counts as water for the water flag (far-shore enhancement)
    double textureAmplitude = 0.0;  ///< relative modulation of the SAR-only texture, 0..1
    double textureWavelengthM = 20; ///< dominant wavelength of the texture, metres
};

class MaterialTable {
public:
    /// Loads both tables; throws InputError naming the file and field on any problem (unknown
    /// index, out-of-range value, missing field).
    static MaterialTable load(const std::string& materialsPath, const std::string& reflectivityPath);
    /// The tables in resources/.
    static MaterialTable loadDefault();

    /// Material id (index into materials()) of a name, or -1.
    int find(const std::string& name) const;
    const Material& material(int id) const { return materials_.at(static_cast<std::size_t>(id)); }
    const std::vector<Material>& materials() const { return materials_; }
    int defaultMaterial() const { return defaultMaterial_; }
    int seaMaterial() const { return seaMaterial_; }
    /// 8-bit reflectivity of a 5-bit index.
    std::uint8_t reflectivity8(int index) const { return reflectivity_.at(static_cast<std::size_t>(index & 31)); }
    const std::array<std::uint8_t, 32>& reflectivityTable() const { return reflectivity_; }
    const std::string& materialsPath() const { return materialsPath_; }
    const std::string& reflectivityPath() const { return reflectivityPath_; }

private:
    std::vector<Material> materials_;
    std::map<std::string, int> byName_;
    std::array<std::uint8_t, 32> reflectivity_{};
    int defaultMaterial_ = 0;
    int seaMaterial_ = 0;
    std::string materialsPath_, reflectivityPath_;
};

} // namespace sarsnap::core
