#pragma once

// The viewport's three shader effects (GLSL 1.50, OpenGL 3.2 core, Qt 3D OpenGL renderer):
// * surface: per-vertex colour, two-sided CAD lighting (headlight + sky fill + a soft
//   specular), the side the normals point away from optionally tinted;
// * lines: GL lines widened to screen-space quads in a geometry shader (wide lines do not exist
//   in core profiles) with an anti-aliased edge, pulled slightly towards the eye so lines lying
//   on a surface win the depth test without visible lift;
// * background: a vertical gradient drawn in normalised device coordinates.
// The effects are created once and shared; each material only carries its parameters.

#include "viewport/geometry_batch.h"

namespace Qt3DCore {
class QNode;
}
namespace Qt3DRender {
class QEffect;
class QMaterial;
} // namespace Qt3DRender

namespace geocover::viewport {

/// Render passes carry a filter key kPassKey = kSurfacePass or kLinePass, so the frame graph
/// draws all opaque surfaces before the (blended, anti-aliased) lines.
inline constexpr char kPassKey[] = "pass";
inline constexpr char kSurfacePass[] = "surface";
inline constexpr char kLinePass[] = "lines";

struct SurfaceStyle {
    float lighting = 1.0f; ///< 0: flat colour, 1: fully lit
    Rgb backColour{0.62f, 0.52f, 0.42f};
    float backTint = 0.0f; ///< how much the back side is tinted (0: not at all)
    bool cullBack = false; ///< hide the back side (the floor seen from below)
};

class Materials {
public:
    /// The shared effects become children of `owner` (the scene's root entity).
    explicit Materials(Qt3DCore::QNode* owner);

    Qt3DRender::QMaterial* surface(const SurfaceStyle& style = {}) const;
    /// widthPx: on-screen width; depthOffset: fraction of the eye distance lines are pulled in.
    Qt3DRender::QMaterial* lines(float widthPx, float depthOffset = 5e-4f) const;
    Qt3DRender::QMaterial* background() const;
    /// X-ray: a lines material drawn over everything (no depth test) or normally again.
    void setXray(Qt3DRender::QMaterial* lines, bool on) const;

private:
    Qt3DRender::QEffect* m_surface = nullptr;
    Qt3DRender::QEffect* m_surfaceCulled = nullptr;
    Qt3DRender::QEffect* m_lines = nullptr;
    Qt3DRender::QEffect* m_linesXray = nullptr;
    Qt3DRender::QEffect* m_background = nullptr;
};

} // namespace geocover::viewport
