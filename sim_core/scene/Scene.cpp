#include "scene/Scene.h"

#include "base/JsonUtil.h"
#include "base/Units.h"
#include "scene/DefaultScene.h"

#include <algorithm>
#include <filesystem>

namespace sarsnap::core {

namespace {

std::string resolve(const std::filesystem::path& base, const std::string& p)
{
    if (p.rfind("/vsi", 0) == 0) {
        // "/vsizip/relative.zip/inner": resolve the archive path after the prefix.
        const auto slash = p.find('/', 1);
        const std::string rest = p.substr(slash + 1);
        if (!rest.empty() && rest[0] != '/') return p.substr(0, slash + 1) + (base / rest).string();
        return p;
    }
    const std::filesystem::path path(p);
    return path.is_absolute() ? p : (base / path).lexically_normal().string();
}

std::vector<std::string> stringList(const JsonField& f)
{
    std::vector<std::string> out;
    for (std::size_t i = 0; i < f.size(); ++i) out.push_back(f[i].str());
    return out;
}

} // namespace

std::shared_ptr<Scene> Scene::loadManifest(const std::string& manifestPath)
{
    const Json doc = readJsonFile(manifestPath);
    const JsonField root(doc, manifestPath);
    const std::filesystem::path base = std::filesystem::absolute(manifestPath).parent_path();
    std::shared_ptr<Scene> s(new Scene());
    s->sourcePath_ = manifestPath;
    s->name_ = root["name"].str();

    if (root.has("tables")) {
        const JsonField t = root["tables"];
        s->materials_ = MaterialTable::load(resolve(base, t["materials"].str()), resolve(base, t["reflectivity"].str()));
    } else {
        s->materials_ = MaterialTable::loadDefault();
    }

    if (root.has("terrain")) {
        const JsonField t = root["terrain"];
        s->terrain_.voids.fallbackElevationM = t.numOr("fallbackElevationM", 0.0);
        s->terrain_.voids.maxFillSpanPosts = t.intOr("maxFillSpanPosts", s->terrain_.voids.maxFillSpanPosts);
        s->terrain_.seaRule = t.boolOr("seaRule", true);
        if (s->terrain_.voids.maxFillSpanPosts < 0 || s->terrain_.voids.maxFillSpanPosts > 1024)
            t["maxFillSpanPosts"].fail("must be 0..1024");
    }

    const JsonField dems = root["dems"];
    if (dems.size() == 0) dems.fail("needs at least one DEM source");
    for (std::size_t i = 0; i < dems.size(); ++i) {
        const std::string p = resolve(base, dems[i]["path"].str());
        try {
            s->dems_.push_back(Dem::open(gdalPathFor(p), s->terrain_.voids));
        } catch (const InputError& e) {
            throw InputError(describe(manifestPath, dems[i]["path"].path(), e.what()));
        }
    }

    if (root.has("features")) {
        const JsonField feats = root["features"];
        for (std::size_t i = 0; i < feats.size(); ++i) {
            const JsonField f = feats[i];
            const std::string p = resolve(base, f["path"].str());
            try {
                const std::string mappingName = f.has("mapping") ? f["mapping"].str() : guessMappingName(p);
                const std::string mappingPath = mappingName.find('/') != std::string::npos || mappingName.find('.') != std::string::npos
                                                    ? resolve(base, mappingName)
                                                    : mappingName;
                const FeatureMapping mapping = FeatureMapping::loadNamedOrFile(mappingPath, s->materials_);
                const std::vector<std::string> layers = f.has("layers") ? stringList(f["layers"]) : std::vector<std::string>{};
                FeatureLoadReport rep;
                auto loaded = loadFeatures(p, mapping, layers, f.boolOr("sarOnly", false), &rep);
                s->features_.insert(s->features_.end(), std::make_move_iterator(loaded.begin()), std::make_move_iterator(loaded.end()));
                s->featureReports_.push_back(rep);
            } catch (const InputError& e) {
                throw InputError(describe(manifestPath, f.path(), e.what()));
            }
        }
    }

    if (root.has("landCover")) {
        const JsonField lcs = root["landCover"];
        for (std::size_t i = 0; i < lcs.size(); ++i) {
            const JsonField l = lcs[i];
            try {
                const auto mapping = LandCoverMapping::loadNamedOrFile(l["mapping"].str(), s->materials_);
                s->landCovers_.push_back(LandCover::open(gdalPathFor(resolve(base, l["path"].str())), mapping));
            } catch (const InputError& e) {
                throw InputError(describe(manifestPath, l.path(), e.what()));
            }
        }
    }

    if (root.has("defaults")) {
        const JsonField d = root["defaults"];
        const JsonField patch = d["patch"];
        s->defaults_.patchCenter = {patch["lat"].num(), patch["lon"].num()};
        s->defaults_.scaleNmi = patch.numOr("scaleNmi", 1.3);
        s->defaults_.grid = patch.intOr("grid", 256);
        if (d.has("ownship")) {
            const JsonField own = d["ownship"];
            s->defaults_.ownship.position = {own["lat"].num(), own["lon"].num()};
            s->defaults_.ownship.altFt = own["altFt"].num();
            s->defaults_.ownship.headingDeg = own.numOr("headingDeg", 0.0);
        } else {
            // As for a bare DEM: the ownship 10 nmi south of the patch, above the terrain; said so.
            s->defaults_.ownship = s->defaultOwnshipFor(s->defaults_.patchCenter);
            s->notes_.push_back(describe(manifestPath, "defaults.ownship",
                                         "absent: the ownship is placed 10 nmi south of the patch at " +
                                             std::to_string(static_cast<long>(s->defaults_.ownship.altFt)) + " ft, heading 90"));
        }
        s->hasDefaults_ = true;
    }
    s->finish();
    return s;
}

std::shared_ptr<Scene> Scene::load(const SceneRef& ref)
{
    if (!ref.dem.empty()) return fromFiles(ref.dem, ref.features);
    if (ref.manifest.empty()) throw InputError(describe("request", "scene", "no scene given (a manifest, 'default', or a DEM)"));
    return loadManifest(ref.manifest == "default" ? defaultSceneManifest() : ref.manifest);
}

std::shared_ptr<Scene> Scene::fromFiles(const std::string& demPath, const std::vector<std::string>& featurePaths,
                                        const TerrainOptions& terrain)
{
    std::shared_ptr<Scene> s(new Scene());
    s->sourcePath_ = demPath;
    s->name_ = std::filesystem::path(demPath).filename().string();
    s->terrain_ = terrain;
    s->materials_ = MaterialTable::loadDefault();
    s->dems_.push_back(Dem::open(gdalPathFor(demPath), terrain.voids));
    for (const auto& p : featurePaths) {
        const FeatureMapping mapping = FeatureMapping::loadNamedOrFile(guessMappingName(p), s->materials_);
        FeatureLoadReport rep;
        auto loaded = loadFeatures(p, mapping, {}, false, &rep);
        s->features_.insert(s->features_.end(), std::make_move_iterator(loaded.begin()), std::make_move_iterator(loaded.end()));
        s->featureReports_.push_back(rep);
    }
    s->finish();
    return s;
}

void Scene::finish()
{
    if (hasDefaults_) return;
    // No defaults given: the patch at the first DEM's centre, the ownship 10 nmi south of it at
    // 10,000 ft heading east (broadside, looking north).
    const auto b = dems_.front()->boundsWgs84();
    defaults_.patchCenter = {(b[1] + b[3]) / 2, (b[0] + b[2]) / 2};
    // With features, where they are: the median of their centres (a town, not the middle of a
    // 1-degree tile that may be open sea), when it lies on the DEM.
    if (!features_.empty()) {
        std::vector<double> lat, lon;
        for (const Feature& f : features_) {
            lat.push_back((f.bbox[1] + f.bbox[3]) / 2);
            lon.push_back((f.bbox[0] + f.bbox[2]) / 2);
        }
        std::nth_element(lat.begin(), lat.begin() + lat.size() / 2, lat.end());
        std::nth_element(lon.begin(), lon.begin() + lon.size() / 2, lon.end());
        const LatLon m{lat[lat.size() / 2], lon[lon.size() / 2]};
        if (elevation(m).onDem) defaults_.patchCenter = m;
    }
    defaults_.ownship = defaultOwnshipFor(defaults_.patchCenter);
}

Ownship Scene::defaultOwnshipFor(LatLon patchCenter) const
{
    Ownship o;
    o.position = geodesicDirect(patchCenter, 180.0, nmiToM(10.0));
    double top = -1e300;
    for (const auto& d : dems_) top = std::max(top, d->overviewMaxM());
    o.altFt = std::max(10000.0, mToFt(top) + 2000.0); // 2000 ft above the highest terrain
    o.headingDeg = 90.0;
    return o;
}

ElevationSample Scene::elevation(LatLon p) const
{
    ElevationSample s;
    elevations(&p, 1, &s);
    return s;
}

void Scene::elevations(const LatLon* points, std::size_t count, ElevationSample* out) const
{
    dems_.front()->sampleMany(points, count, out);
    for (std::size_t d = 1; d < dems_.size(); ++d)
        for (std::size_t i = 0; i < count; ++i)
            if (!out[i].onDem) out[i] = dems_[d]->sample(points[i]);
}

bool Scene::isSea(LatLon p) const
{
    if (!terrain_.seaRule) return false;
    for (const auto& dem : dems_) {
        double c = 0, r = 0;
        if (dem->toPost(p, c, r) && c >= -0.5 && r >= -0.5 && c <= dem->width() - 0.5 && r <= dem->height() - 0.5) return dem->isSea(p);
    }
    return false;
}

LandCover::Cell Scene::landCover(LatLon p) const
{
    for (const auto& lc : landCovers_) {
        const auto cell = lc->at(p);
        if (cell.material >= 0) return cell;
    }
    return {};
}

} // namespace sarsnap::core
