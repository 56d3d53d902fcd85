#pragma once
#include "scene/scene.h"
#include "ui/frame/frame_snapshot.h"
#include "ui/frame/view_parameters.h"
#include "ui/view/layer.h"
#include "ui/view/section_plane.h"

#include <functional>
#include <memory>
#include <string>

class vtkRenderer;
class vtkRenderWindow;

namespace mv::ui {

// Where the view's camera stands and looks, in scene units; a plain copy, so another view (a video's) can
// take it.
struct CameraPose {
    Vec3 position;
    Vec3 focalPoint;
    Vec3 viewUp;
    double viewAngle = 30; // degrees
};

// The 3D view's content: one renderer holding an actor per layer, built from a FrameSnapshot. The window
// and `metavol render` both draw through it, so they show the same picture. VTK stays behind the pimpl.
class SceneView {
public:
    SceneView();
    ~SceneView();
    SceneView(const SceneView&) = delete;
    SceneView& operator=(const SceneView&) = delete;

    // Rebuilds the layers for this frame; the camera is kept (resetCamera() frames the scene).
    void setSnapshot(const Scene& scene, const FrameSnapshot& snapshot);
    void setLayers(const LayerSet& layers);
    const LayerSet& layers() const;
    // The octree layer shows the subdivision as it stood after this level: inside and outside cells of
    // levels <= limit, and the undetermined cells at the limit.
    void setDepthLimit(int level);
    int depthLimit() const;
    void setInfluenceWireframe(bool wireframe);
    // Cuts the octree's layers and the isosurface; the half hidden is the one the camera is in now.
    void setSection(const SectionPlane& section);
    const SectionPlane& section() const;
    // -1 for none.
    void setSelectedBall(int ball);
    // Index into the snapshot's octree cells, -1 for none.
    void setSelectedCell(int cell);
    // One line at the top of the view; empty for the scene's name and frame.
    void setCaption(const std::string& caption);
    void setFontScale(double scale);
    // Lines at the view's right edge (the criteria's counts per level); empty for none.
    void setSideText(const std::string& text);

    void resetCamera();
    CameraPose cameraPose() const;
    void setCameraPose(const CameraPose& pose);
    vtkRenderer* renderer() const;
    // Renders into the window the renderer was added to.
    void render();
    // Places the overlays for the window's size; a widget that renders on paint calls this first.
    void prepareRender();

    // Index of the ball whose drawn centre is within a few pixels of the display position (the nearest to the
    // eye, even inside the surface), else whose drawn influence region the position's ray meets first, or -1.
    int pickBall(int x, int y) const;
    // The world length one pixel of the view spans at a point (its depth), for sizes kept in pixels.
    double worldPerPixel(const Vec3& at) const;
    // Index into the snapshot's octree cells of the visible cell under the display position, or -1.
    int pickCell(int x, int y) const;

private:
    struct Internals;
    std::unique_ptr<Internals> d_;
};

} // namespace mv::ui
