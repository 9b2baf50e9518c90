#pragma once
// The out-the-window scene, in VTK and without Qt (so sarsnap-cli renders it offscreen and the
// PerspectiveView widget shows it inside a QOpenGLWidget): the visual database's terrain mesh
// (sim_core/patch/TerrainMesh.h) coloured by material, buildings extruded from their footprints
// and heights, the patch outlined on the ground (far edge red, as on the map), the line of sight,
// and an ownship marker; the camera at the ownship looking at the patch centre.
//
// World frame: the patch frame (metres: x cross-range right of the line of sight, y along it away
// from the radar, z up) with the earth's curvature applied as a drop of (x^2 + y^2) / 2R below the
// tangent plane at the patch centre, so a distant ridge sinks as it does from the cockpit.
#include "patch/PatchGeometry.h"
#include "patch/PlanView.h"
#include "patch/TerrainMesh.h"
#include "scene/Scene.h"

#include <opencv2/core.hpp>

#include <array>
#include <memory>

class vtkActor;
class vtkCamera;
class vtkRenderer;
class vtkRenderWindow;

namespace sarsnap::ui {

/// An RGB image to drape over the terrain, with its georeference in the patch frame: pixel
/// (row, col) covers x in [leftM + col p, leftM + (col + 1) p], y in [topM - (row + 1) p, topM - row p]
/// (axis-aligned with the patch, row 0 farthest from the radar, as every plan view of the patch).
struct DrapeImage {
    cv::Mat rgb; ///< CV_8UC3, R, G, B
    double leftM = 0, topM = 0, pixelSizeM = 1;
};

/// The drape for an image on the patch grid of `g` (the SAR, visual or IR plan view).
DrapeImage drapeOnPatch(const core::PatchGeometry& g, const cv::Mat& rgb);
/// Material colours of a plan view (CV_8UC3 RGB), from the scene's material names.
cv::Mat materialColours(const core::PlanView& pv, const core::MaterialTable& materials);
/// The out-the-window colour of a material (RGB, 0..255), by name; grey for unknown names.
std::array<unsigned char, 3> materialColour(const std::string& materialName);

/// A pinhole camera, our own model of what VTK's camera does, so tests can check the rendering
/// against it. Screen pixels from the top-left corner; the view angle is vertical.
struct CameraModel {
    std::array<double, 3> eye{}, target{}, up{0, 0, 1};
    double viewAngleDeg = 30;
    /// Screen position (pixels, x right, y down from the top-left corner) of a world point in a
    /// width x height view; false when the point is behind the camera.
    bool project(const std::array<double, 3>& p, int width, int height, double& sx, double& sy) const;
};

/// What the scene is built from, prepared without VTK or a GL context (so the GUI prepares it off
/// its thread): the mesh, the visual database's material colours over the mesh's square (the
/// plan view's rasteriser at groundTexturePx a side, SAR-only features left out) and the
/// buildings as footprints in the patch frame with their base and roof heights.
struct OtwInputs {
    std::shared_ptr<const core::TerrainMesh> mesh;
    core::PatchRequest patch;
    cv::Mat groundRgb; ///< CV_8UC3 RGB over the mesh square, row 0 farthest
    struct Building {
        std::vector<std::array<double, 2>> ring; ///< footprint, patch frame metres, not closed
        double baseM = 0, roofM = 0;             ///< metres MSL
        std::array<unsigned char, 3> colour{};
    };
    std::vector<Building> buildings;
    double prepareMs = 0;
};

OtwInputs prepareOtw(const core::Scene& scene, const core::PatchGeometry& g, std::shared_ptr<const core::TerrainMesh> mesh,
                     int groundTexturePx = 2048);

class OtwScene {
public:
    OtwScene();
    ~OtwScene();
    OtwScene(const OtwScene&) = delete;
    OtwScene& operator=(const OtwScene&) = delete;

    /// Builds the scene from `inputs`. `drape`, when given, is laid over the terrain where it
    /// covers (the rest keeps the visual database's material colours).
    void build(const OtwInputs& inputs, const DrapeImage* drape = nullptr);
    bool built() const;

    vtkRenderer* renderer() const;
    /// Puts the camera back at the ownship, looking at the patch centre.
    void resetToOwnship();
    /// The camera at the ownship as our own model (what resetToOwnship sets).
    CameraModel ownshipCamera() const;
    /// Orbits the camera about its focal point (degrees of azimuth and elevation) and dollies it
    /// (factor > 1 moves closer).
    void orbit(double azimuthDeg, double elevationDeg);
    void dolly(double factor);
    /// Shows the ownship marker only when the camera has left the ownship.
    void updateMarker();

    /// A world point of the frame (curvature drop applied) from patch coordinates and height MSL.
    std::array<double, 3> world(double xM, double yM, double zM) const;
    /// The patch centre on the mesh surface, world frame.
    std::array<double, 3> patchCentre() const;
    /// The patch corners on the mesh surface (far left, far right, near right, near left).
    std::array<std::array<double, 3>, 4> patchCorners() const;

    /// Triangles drawn for the terrain (the polygon budget bounds them) and for buildings.
    long terrainTriangles() const;
    long buildingTriangles() const;
    int buildings() const;
    double buildMs() const;
    std::shared_ptr<const core::TerrainMesh> mesh() const;

    /// Hides or shows everything but the background (tests compare against the bare background).
    void setContentVisible(bool visible);
    /// After a frame has created the ground's texture objects: their minification filter set to
    /// the nearest mip level (bilinear) rather than VTK's trilinear. True when it changed anything
    /// (the caller renders the frame again, so the first frame looks like every other).
    bool tuneTextures();
    /// Hides or shows the buildings only (tests: what a building hides of the terrain).
    void setBuildingsVisible(bool visible);

private:
    struct Impl;
    std::unique_ptr<Impl> d_;
};

/// Throws core::InputError saying how to run when there is no X display to render with.
void requireDisplay();

/// Renders the scene offscreen (VTK with Mesa; needs an X display, e.g. xvfb-run) to an RGB image
/// (CV_8UC3, R, G, B, row 0 at the top). Throws core::InputError when there is no display.
cv::Mat renderOffscreen(OtwScene& scene, int width, int height);

/// A reusable offscreen window (for the frame-rate benchmark).
class OffscreenWindow {
public:
    /// `multiSamples`: 0 for none, 4 for smooth edges (what the PNGs use).
    OffscreenWindow(OtwScene& scene, int width, int height, int multiSamples = 4);
    ~OffscreenWindow();
    /// Renders one frame and waits for it to finish.
    void renderFrame();
    cv::Mat grab();

private:
    vtkRenderWindow* window_ = nullptr;
    OtwScene& scene_;
};

} // namespace sarsnap::ui
