#include "OtwScene.h"

#include "base/Error.h"
#include "base/Units.h"
#include "sensors/MaterialColours.h"

#include <vtkActor.h>
#include <vtkBox.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkClipPolyData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkOpenGLTexture.h>
#include <vtkTextureObject.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTexture.h>
#include <vtkTriangleFilter.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <map>

namespace sarsnap::ui {

using namespace core;

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

constexpr double kPi = 3.14159265358979323846;
/// Earth radius for the curvature drop of the view (geometric: light, unlike radar, is taken as
/// unrefracted here), metres.
constexpr double kEarthRadiusM = 6371008.8;

vtkSmartPointer<vtkTexture> textureOf(const cv::Mat& rgb)
{
    vtkNew<vtkImageData> img;
    img->SetDimensions(rgb.cols, rgb.rows, 1);
    img->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    auto* dst = static_cast<unsigned char*>(img->GetScalarPointer());
    // VTK's image rows run bottom-up (t = 0 at the bottom): row 0 of ours (farthest) goes last.
    for (int r = 0; r < rgb.rows; ++r)
        std::copy_n(rgb.ptr<unsigned char>(rgb.rows - 1 - r), 3 * rgb.cols, dst + static_cast<std::size_t>(r) * 3 * rgb.cols);
    auto tex = vtkSmartPointer<vtkTexture>::New();
    tex->SetInputData(img);
    tex->InterpolateOn();
    tex->MipmapOn();
    tex->RepeatOff();
    tex->EdgeClampOn();
    return tex;
}

void setTexCoords(vtkPolyData* pd, double leftM, double bottomM, double widthM, double heightM)
{
    vtkNew<vtkFloatArray> tc;
    tc->SetNumberOfComponents(2);
    tc->SetNumberOfTuples(pd->GetNumberOfPoints());
    for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i) {
        double p[3];
        pd->GetPoint(i, p);
        tc->SetTuple2(i, (p[0] - leftM) / widthM, (p[1] - bottomM) / heightM);
    }
    pd->GetPointData()->SetTCoords(tc);
}

vtkSmartPointer<vtkActor> actorOf(vtkPolyData* pd)
{
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(pd);
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    return actor;
}

} // namespace

std::array<unsigned char, 3> materialColour(const std::string& name)
{
    // The visual database's colours (resources/colours.json), as the visual plan view uses them;
    // lighting is VTK's. A visual plan view can be draped instead.
    return core::ColourTable::defaults().forMaterial(name);
}

cv::Mat materialColours(const PlanView& pv, const MaterialTable& materials)
{
    std::vector<std::array<unsigned char, 3>> lut;
    for (const Material& m : materials.materials()) lut.push_back(materialColour(m.name));
    cv::Mat rgb(pv.material.size(), CV_8UC3);
    for (int r = 0; r < rgb.rows; ++r)
        for (int c = 0; c < rgb.cols; ++c) {
            const std::size_t id = pv.material.at<std::uint16_t>(r, c);
            const auto col = id < lut.size() ? lut[id] : std::array<unsigned char, 3>{150, 150, 150};
            rgb.at<cv::Vec3b>(r, c) = {col[0], col[1], col[2]};
        }
    return rgb;
}

DrapeImage drapeOnPatch(const PatchGeometry& g, const cv::Mat& rgb)
{
    DrapeImage d;
    d.rgb = rgb;
    d.pixelSizeM = g.sideM() / rgb.cols;
    d.leftM = -0.5 * g.sideM();
    d.topM = 0.5 * g.sideM();
    return d;
}

bool CameraModel::project(const std::array<double, 3>& p, int width, int height, double& sx, double& sy) const
{
    auto sub = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
        return std::array<double, 3>{a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    };
    auto dot = [](const std::array<double, 3>& a, const std::array<double, 3>& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
    auto cross = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
        return std::array<double, 3>{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    };
    auto unit = [&](std::array<double, 3> a) {
        const double n = std::sqrt(dot(a, a));
        return std::array<double, 3>{a[0] / n, a[1] / n, a[2] / n};
    };
    const auto f = unit(sub(target, eye));
    const auto r = unit(cross(f, up));
    const auto u = cross(r, f);
    const auto d = sub(p, eye);
    const double depth = dot(d, f);
    if (depth <= 0) return false;
    // Vertical view angle: half the height spans tan(angle / 2) at unit depth.
    const double scale = 0.5 * height / std::tan(viewAngleDeg * kPi / 360.0);
    sx = 0.5 * width + scale * dot(d, r) / depth;
    sy = 0.5 * height - scale * dot(d, u) / depth;
    return true;
}

OtwInputs prepareOtw(const Scene& scene, const PatchGeometry& g, std::shared_ptr<const TerrainMesh> mesh, int groundTexturePx)
{
    const auto t0 = Clock::now();
    OtwInputs in;
    in.mesh = mesh;
    in.patch = g.request();
    const double half = mesh->halfSideM();

    // The ground: the plan view's rasteriser over the mesh square, visual features only.
    PatchRequest ground = mesh->region;
    ground.grid = groundTexturePx;
    ground.scaleNmi = mToNmi(2 * half);
    GeometryLimits limits;
    limits.maxRangeNmi = 1e6;
    limits.minGrid = 2;
    limits.maxGrid = 1 << 16;
    limits.minScaleNmi = 0;
    limits.maxScaleNmi = 1e6;
    const PatchGeometry groundGeom(ground, limits);
    PlanViewParams params;
    params.texture = false;
    // Lattice tolerance 0.1 post and 1 m: a texel here is tens of metres.
    const PlanView pv = buildPlanView(scene, groundGeom, params, PlanViewSource{nullptr, true, 100.0});
    in.groundRgb = materialColours(pv, scene.materials());

    // Buildings: visual features with a height, extruded from the lowest ground under them.
    for (const Feature& f : scene.features()) {
        if (f.sarOnly || f.kind != GeometryKind::Polygon || f.heightM <= 0 || f.rings.empty()) continue;
        OtwInputs::Building b;
        double lo = 1e300;
        bool inside = true;
        for (const LatLon& p : f.rings.front()) {
            double x = 0, y = 0;
            g.latLonToXY(p, x, y);
            if (std::abs(x) > half || std::abs(y) > half) {
                inside = false;
                break;
            }
            b.ring.push_back({x, y});
            lo = std::min(lo, mesh->elevationAt(x, y));
        }
        if (!inside || b.ring.size() < 3) continue;
        b.baseM = lo - 1.0; // a metre into the ground, so no sliver of sky shows under a wall
        b.roofM = lo + f.heightM;
        b.colour = materialColour(scene.materials().material(f.material).name);
        in.buildings.push_back(std::move(b));
    }
    in.prepareMs = msSince(t0);
    return in;
}

struct OtwScene::Impl {
    vtkNew<vtkRenderer> renderer;
    std::shared_ptr<const TerrainMesh> mesh;
    PatchRequest patch;
    std::unique_ptr<PatchGeometry> geometry;
    std::vector<vtkSmartPointer<vtkActor>> actors;
    vtkSmartPointer<vtkActor> marker;
    vtkSmartPointer<vtkActor> buildingsActor;
    std::vector<vtkSmartPointer<vtkTexture>> groundTextures;
    long terrainTriangles = 0, buildingTriangles = 0;
    int buildings = 0;
    double buildMs = 0;
    double markerRadiusM = 100;
    bool built = false;

    std::array<double, 3> world(double x, double y, double z) const { return {x, y, z - (x * x + y * y) / (2 * kEarthRadiusM)}; }
};

OtwScene::OtwScene() : d_(std::make_unique<Impl>())
{
    // Sky: pale at the horizon, deeper overhead.
    d_->renderer->GradientBackgroundOn();
    d_->renderer->SetBackground(0.80, 0.87, 0.94);
    d_->renderer->SetBackground2(0.36, 0.56, 0.84);
}

OtwScene::~OtwScene() = default;

bool OtwScene::built() const { return d_->built; }
vtkRenderer* OtwScene::renderer() const { return d_->renderer; }
long OtwScene::terrainTriangles() const { return d_->terrainTriangles; }
long OtwScene::buildingTriangles() const { return d_->buildingTriangles; }
int OtwScene::buildings() const { return d_->buildings; }
double OtwScene::buildMs() const { return d_->buildMs; }
std::shared_ptr<const TerrainMesh> OtwScene::mesh() const { return d_->mesh; }

std::array<double, 3> OtwScene::world(double x, double y, double z) const { return d_->world(x, y, z); }

std::array<double, 3> OtwScene::patchCentre() const { return world(0, 0, d_->mesh->elevationAt(0, 0)); }

std::array<std::array<double, 3>, 4> OtwScene::patchCorners() const
{
    const double h = 0.5 * d_->mesh->patchSideM;
    const double xs[4] = {-h, h, h, -h}, ys[4] = {h, h, -h, -h};
    std::array<std::array<double, 3>, 4> out;
    for (int i = 0; i < 4; ++i) out[i] = world(xs[i], ys[i], d_->mesh->elevationAt(xs[i], ys[i]));
    return out;
}

void OtwScene::build(const OtwInputs& in, const DrapeImage* drape)
{
    const auto t0 = Clock::now();
    Impl& d = *d_;
    for (auto& a : d.actors) d.renderer->RemoveActor(a);
    d.actors.clear();
    d.buildingsActor = nullptr;
    d.groundTextures.clear();
    d.mesh = in.mesh;
    d.patch = in.patch;
    d.geometry = std::make_unique<PatchGeometry>(in.patch, GeometryLimits{1e6, 2, 1 << 16, 0, 1e6});
    const TerrainMesh& m = *in.mesh;
    const double half = m.halfSideM();

    // Terrain: the mesh as it is (every triangle of the budget, no more).
    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToDouble();
    pts->SetNumberOfPoints(static_cast<vtkIdType>(m.vertices.size()));
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
        const auto w = d.world(m.vertices[i][0], m.vertices[i][1], m.vertices[i][2]);
        pts->SetPoint(static_cast<vtkIdType>(i), w.data());
    }
    vtkNew<vtkCellArray> tris;
    tris->AllocateExact(static_cast<vtkIdType>(m.triangles.size()), static_cast<vtkIdType>(3 * m.triangles.size()));
    for (const auto& t : m.triangles) {
        const vtkIdType ids[3] = {t[0], t[1], t[2]};
        tris->InsertNextCell(3, ids);
    }
    vtkNew<vtkPolyData> terrain;
    terrain->SetPoints(pts);
    terrain->SetPolys(tris);
    setTexCoords(terrain, -half, -half, 2 * half, 2 * half);
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputData(terrain);
    normals->SplittingOff();   // smooth shading across the mesh; the triangles stay as they are
    normals->ConsistencyOff(); // already counter-clockwise from above
    normals->ComputePointNormalsOn();
    normals->Update();
    vtkSmartPointer<vtkPolyData> ground = normals->GetOutput();

    auto addGround = [&](vtkPolyData* pd, const cv::Mat& rgb) {
        auto a = actorOf(pd);
        a->SetTexture(textureOf(rgb));
        d.groundTextures.push_back(a->GetTexture());
        a->GetProperty()->SetAmbient(0.35);
        a->GetProperty()->SetDiffuse(0.75);
        a->GetProperty()->SetSpecular(0.0);
        d.renderer->AddActor(a);
        d.actors.push_back(a);
    };
    d.terrainTriangles = ground->GetNumberOfPolys();
    if (drape && !drape->rgb.empty()) {
        // The drape's own surface is cut out of the terrain (no two surfaces fight for depth).
        const double w = drape->rgb.cols * drape->pixelSizeM, h = drape->rgb.rows * drape->pixelSizeM;
        vtkNew<vtkBox> box;
        box->SetBounds(drape->leftM, drape->leftM + w, drape->topM - h, drape->topM, -1e7, 1e7);
        vtkNew<vtkClipPolyData> clip;
        clip->SetInputData(ground);
        clip->SetClipFunction(box);
        clip->InsideOutOn();
        clip->GenerateClippedOutputOn();
        clip->Update();
        vtkSmartPointer<vtkPolyData> inside = clip->GetOutput();
        vtkSmartPointer<vtkPolyData> outside = clip->GetClippedOutput();
        setTexCoords(inside, drape->leftM, drape->topM - h, w, h);
        addGround(outside, in.groundRgb);
        addGround(inside, drape->rgb);
    } else {
        addGround(ground, in.groundRgb);
    }

    // Buildings: walls and a flat roof per footprint, one colour each (cell colours).
    vtkNew<vtkPoints> bpts;
    vtkNew<vtkCellArray> bpolys;
    vtkNew<vtkUnsignedCharArray> bcol;
    bcol->SetNumberOfComponents(3);
    for (const auto& b : in.buildings) {
        const vtkIdType n = static_cast<vtkIdType>(b.ring.size());
        const vtkIdType base = bpts->GetNumberOfPoints();
        for (const auto& p : b.ring) {
            bpts->InsertNextPoint(d.world(p[0], p[1], b.baseM).data());
            bpts->InsertNextPoint(d.world(p[0], p[1], b.roofM).data());
        }
        std::vector<vtkIdType> roof;
        for (vtkIdType i = 0; i < n; ++i) roof.push_back(base + 2 * i + 1);
        bpolys->InsertNextCell(n, roof.data());
        const unsigned char roofCol[3] = {static_cast<unsigned char>(std::min(255, b.colour[0] + 20)),
                                          static_cast<unsigned char>(std::min(255, b.colour[1] + 20)),
                                          static_cast<unsigned char>(std::min(255, b.colour[2] + 20))};
        bcol->InsertNextTypedTuple(roofCol);
        for (vtkIdType i = 0; i < n; ++i) {
            const vtkIdType j = (i + 1) % n;
            const vtkIdType q[4] = {base + 2 * i, base + 2 * j, base + 2 * j + 1, base + 2 * i + 1};
            bpolys->InsertNextCell(4, q);
            bcol->InsertNextTypedTuple(b.colour.data());
        }
    }
    d.buildings = static_cast<int>(in.buildings.size());
    d.buildingTriangles = 0;
    if (!in.buildings.empty()) {
        vtkNew<vtkPolyData> bpd;
        bpd->SetPoints(bpts);
        bpd->SetPolys(bpolys);
        bpd->GetCellData()->SetScalars(bcol);
        // Footprints are often concave: triangulate properly rather than as fans.
        vtkNew<vtkTriangleFilter> tri;
        tri->SetInputData(bpd);
        tri->Update();
        vtkNew<vtkPolyDataNormals> bn;
        bn->SetInputConnection(tri->GetOutputPort());
        bn->ComputeCellNormalsOn();
        bn->ComputePointNormalsOff();
        bn->SplittingOff();
        bn->Update();
        vtkSmartPointer<vtkPolyData> out = bn->GetOutput();
        d.buildingTriangles = out->GetNumberOfPolys();
        auto a = actorOf(out);
        a->GetMapper()->SetScalarModeToUseCellData();
        a->GetProperty()->SetAmbient(0.3);
        a->GetProperty()->SetDiffuse(0.8);
        d.renderer->AddActor(a);
        d.actors.push_back(a);
        d.buildingsActor = a;
    }

    // The patch outline on the ground, its far edge red (as on the map), a few metres up.
    const double ph = 0.5 * m.patchSideM;
    const double cx[5] = {-ph, ph, ph, -ph, -ph}, cy[5] = {ph, ph, -ph, -ph, ph};
    for (int e = 0; e < 4; ++e) {
        vtkNew<vtkPoints> lp;
        constexpr int kSteps = 128;
        for (int k = 0; k <= kSteps; ++k) {
            const double t = static_cast<double>(k) / kSteps;
            const double x = cx[e] + t * (cx[e + 1] - cx[e]), y = cy[e] + t * (cy[e + 1] - cy[e]);
            lp->InsertNextPoint(d.world(x, y, m.elevationAt(x, y) + 4.0).data());
        }
        vtkNew<vtkCellArray> line;
        line->InsertNextCell(kSteps + 1);
        for (int k = 0; k <= kSteps; ++k) line->InsertCellPoint(k);
        vtkNew<vtkPolyData> lpd;
        lpd->SetPoints(lp);
        lpd->SetLines(line);
        auto a = actorOf(lpd);
        if (e == 0) a->GetProperty()->SetColor(1.0, 0.15, 0.15);
        else a->GetProperty()->SetColor(1.0, 0.86, 0.0);
        a->GetProperty()->SetLineWidth(3);
        a->GetProperty()->LightingOff();
        d.renderer->AddActor(a);
        d.actors.push_back(a);
    }

    // The line of sight, ownship to patch centre, and the ownship marker.
    const PatchGeometry& g = *d.geometry;
    const auto own = d.world(g.radarX(), g.radarY(), g.radarAltM());
    const auto centre = patchCentre();
    {
        vtkNew<vtkPoints> lp;
        lp->InsertNextPoint(own.data());
        lp->InsertNextPoint(centre.data());
        vtkNew<vtkCellArray> line;
        const vtkIdType ids[2] = {0, 1};
        line->InsertNextCell(2, ids);
        vtkNew<vtkPolyData> lpd;
        lpd->SetPoints(lp);
        lpd->SetLines(line);
        auto a = actorOf(lpd);
        a->GetProperty()->SetColor(0.0, 0.9, 1.0);
        a->GetProperty()->SetLineWidth(2);
        a->GetProperty()->LightingOff();
        d.renderer->AddActor(a);
        d.actors.push_back(a);
    }
    d.markerRadiusM = std::max(30.0, 0.01 * std::hypot(g.radarX(), g.radarY()));
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(own.data());
    sphere->SetRadius(d.markerRadiusM);
    sphere->SetThetaResolution(24);
    sphere->SetPhiResolution(12);
    sphere->Update();
    d.marker = actorOf(sphere->GetOutput());
    d.marker->GetProperty()->SetColor(1.0, 1.0, 1.0);
    d.renderer->AddActor(d.marker);
    d.actors.push_back(d.marker);

    // Light: a sun from the south-east at 45 degrees (in the patch frame), and ambient sky.
    d.renderer->RemoveAllLights();
    const PatchGeometry::Axes ax = g.axes();
    const double e = std::sin(135 * kPi / 180), n = std::cos(135 * kPi / 180), el = 45 * kPi / 180;
    const double lx = std::cos(el) * (e * ax.xEast + n * ax.xNorth), ly = std::cos(el) * (e * ax.yEast + n * ax.yNorth);
    vtkNew<vtkLight> sun;
    sun->SetLightTypeToSceneLight();
    sun->PositionalOff();
    sun->SetPosition(lx, ly, std::sin(el));
    sun->SetFocalPoint(0, 0, 0);
    sun->SetIntensity(0.95);
    d.renderer->AddLight(sun);

    d.built = true;
    d.buildMs = msSince(t0);
    resetToOwnship();
}

CameraModel OtwScene::ownshipCamera() const
{
    const PatchGeometry& g = *d_->geometry;
    CameraModel cam;
    cam.eye = world(g.radarX(), g.radarY(), g.radarAltM());
    cam.target = patchCentre();
    const double horiz = std::hypot(cam.target[0] - cam.eye[0], cam.target[1] - cam.eye[1]);
    // Straight down onto the patch (radar over it): "up" on the screen is the line of sight.
    if (horiz < 1e-3 * std::abs(cam.eye[2] - cam.target[2])) cam.up = {0, 1, 0};
    // Frame the patch: the widest angle from the view axis to a corner, with room around it.
    double widest = 0;
    const auto f = std::array<double, 3>{cam.target[0] - cam.eye[0], cam.target[1] - cam.eye[1], cam.target[2] - cam.eye[2]};
    const double fn = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    for (const auto& c : patchCorners()) {
        const std::array<double, 3> v{c[0] - cam.eye[0], c[1] - cam.eye[1], c[2] - cam.eye[2]};
        const double vn = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        widest = std::max(widest, std::acos(std::clamp((v[0] * f[0] + v[1] * f[1] + v[2] * f[2]) / (vn * fn), -1.0, 1.0)));
    }
    cam.viewAngleDeg = std::clamp(2.6 * widest * 180 / kPi, 12.0, 60.0);
    return cam;
}

void OtwScene::resetToOwnship()
{
    const CameraModel m = ownshipCamera();
    vtkCamera* cam = d_->renderer->GetActiveCamera();
    cam->SetPosition(m.eye.data());
    cam->SetFocalPoint(m.target.data());
    cam->SetViewUp(m.up.data());
    cam->SetViewAngle(m.viewAngleDeg);
    cam->OrthogonalizeViewUp();
    updateMarker();
}

void OtwScene::orbit(double azimuthDeg, double elevationDeg)
{
    vtkCamera* cam = d_->renderer->GetActiveCamera();
    cam->Azimuth(azimuthDeg);
    cam->Elevation(elevationDeg);
    cam->OrthogonalizeViewUp();
    updateMarker();
}

void OtwScene::dolly(double factor)
{
    d_->renderer->GetActiveCamera()->Dolly(factor);
    updateMarker();
}

void OtwScene::updateMarker()
{
    if (!d_->built) return;
    const PatchGeometry& g = *d_->geometry;
    const auto own = world(g.radarX(), g.radarY(), g.radarAltM());
    double p[3];
    d_->renderer->GetActiveCamera()->GetPosition(p);
    const double dist = std::hypot(p[0] - own[0], p[1] - own[1], p[2] - own[2]);
    d_->marker->SetVisibility(dist > 4 * d_->markerRadiusM);
    d_->renderer->ResetCameraClippingRange();
}

void OtwScene::setContentVisible(bool visible)
{
    for (auto& a : d_->actors) a->SetVisibility(visible);
    if (visible) updateMarker();
}

bool OtwScene::tuneTextures()
{
    // VTK 9.1 samples a mipmapped texture trilinearly (two mip levels a fragment); under llvmpipe
    // that was half of a frame. The nearest mip level, filtered bilinearly, keeps the distance free
    // of aliasing at the cost of one sample. VTK sets the filter when it creates the texture object
    // in the first frame, so it is changed after that (and the texture object sends it on its next
    // bind).
    bool changed = false;
    for (const auto& t : d_->groundTextures) {
        auto* gt = vtkOpenGLTexture::SafeDownCast(t);
        vtkTextureObject* to = gt ? gt->GetTextureObject() : nullptr;
        if (to && to->GetHandle() != 0 && to->GetMinificationFilter() != vtkTextureObject::LinearMipmapNearest) {
            to->SetMinificationFilter(vtkTextureObject::LinearMipmapNearest);
            changed = true;
        }
    }
    return changed;
}

void OtwScene::setBuildingsVisible(bool visible)
{
    if (d_->buildingsActor) d_->buildingsActor->SetVisibility(visible);
}

void requireDisplay()
{
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display)
        throw InputError("the out-the-window view renders with OpenGL on an X display (Mesa), and DISPLAY is not set: "
                         "run under xvfb-run -a -s \"-screen 0 1920x1080x24\"");
}

OffscreenWindow::OffscreenWindow(OtwScene& scene, int width, int height, int multiSamples) : scene_(scene)
{
    requireDisplay();
    window_ = vtkRenderWindow::New();
    window_->SetOffScreenRendering(1);
    window_->SetMultiSamples(multiSamples);
    window_->AddRenderer(scene.renderer());
    window_->SetSize(width, height);
}

OffscreenWindow::~OffscreenWindow()
{
    window_->RemoveRenderer(scene_.renderer());
    window_->Finalize();
    window_->Delete();
}

void OffscreenWindow::renderFrame()
{
    // (The marker and clipping range follow the camera in orbit/dolly/resetToOwnship, not here.)
    window_->Render();
    if (scene_.tuneTextures()) window_->Render(); // the first frame: again with the final filter
    // Reading one pixel waits for the frame to be finished (OpenGL queues its work).
    unsigned char* px = window_->GetPixelData(0, 0, 0, 0, 0);
    delete[] px;
}

cv::Mat OffscreenWindow::grab()
{
    renderFrame();
    const int* size = window_->GetSize();
    const int w = size[0], h = size[1];
    unsigned char* px = window_->GetPixelData(0, 0, w - 1, h - 1, 0); // front = 0: the back buffer, bottom-up
    cv::Mat rgb(h, w, CV_8UC3);
    for (int r = 0; r < h; ++r) std::copy_n(px + static_cast<std::size_t>(h - 1 - r) * 3 * w, 3 * w, rgb.ptr<unsigned char>(r));
    delete[] px;
    return rgb;
}

cv::Mat renderOffscreen(OtwScene& scene, int width, int height)
{
    OffscreenWindow w(scene, width, height);
    return w.grab();
}

} // namespace sarsnap::ui
