#include "viewport/materials.h"

#include <QVector3D>
#include <Qt3DRender/QCullFace>
#include <Qt3DRender/QDepthTest>
#include <Qt3DRender/QEffect>
#include <Qt3DRender/QFilterKey>
#include <Qt3DRender/QGraphicsApiFilter>
#include <Qt3DRender/QMaterial>
#include <Qt3DRender/QNoDepthMask>
#include <Qt3DRender/QParameter>
#include <Qt3DRender/QRenderPass>
#include <Qt3DRender/QShaderProgram>
#include <Qt3DRender/QTechnique>

namespace geocover::viewport {

namespace {

// Qt 3D fills the standard uniforms (mvp, modelMatrix, modelNormalMatrix, modelView,
// projectionMatrix, viewportMatrix, eyePosition) and binds attributes by their default names.

constexpr char kSurfaceVertex[] = R"(#version 150 core
in vec3 vertexPosition;
in vec3 vertexNormal;
in vec3 vertexColor;
out vec3 worldPosition;
out vec3 worldNormal;
out vec3 color;
uniform mat4 modelMatrix;
uniform mat3 modelNormalMatrix;
uniform mat4 mvp;
void main() {
    worldPosition = (modelMatrix * vec4(vertexPosition, 1.0)).xyz;
    worldNormal = modelNormalMatrix * vertexNormal;
    color = vertexColor;
    gl_Position = mvp * vec4(vertexPosition, 1.0);
}
)";

// Two-sided: the normal is turned towards the viewer, so an open panel seen from below is lit
// like its upper side; the back side can be tinted to show which side is the inspected one.
constexpr char kSurfaceFragment[] = R"(#version 150 core
in vec3 worldPosition;
in vec3 worldNormal;
in vec3 color;
out vec4 fragColor;
uniform vec3 eyePosition;
uniform float lighting;
uniform vec3 backColor;
uniform float backTint;
void main() {
    vec3 n = normalize(worldNormal);
    if (!gl_FrontFacing)
        n = -n;
    vec3 v = normalize(eyePosition - worldPosition);
    vec3 base = gl_FrontFacing ? color : mix(color, backColor, backTint);
    float head = max(dot(n, v), 0.0);
    vec3 skyDir = normalize(vec3(0.35, 0.25, 1.0));
    float sky = max(dot(n, skyDir), 0.0);
    vec3 ambient = mix(vec3(0.17, 0.17, 0.18), vec3(0.26, 0.27, 0.30), 0.5 + 0.5 * n.z);
    float spec = pow(head, 64.0) * 0.10;
    vec3 lit = base * (ambient + 0.56 * head + 0.16 * sky) + vec3(spec);
    fragColor = vec4(mix(base, lit, lighting), 1.0);
}
)";

constexpr char kLineVertex[] = R"(#version 150 core
in vec3 vertexPosition;
in vec3 vertexColor;
out vec3 vColor;
uniform mat4 modelView;
uniform mat4 projectionMatrix;
uniform float depthOffset;
void main() {
    vec4 p = modelView * vec4(vertexPosition, 1.0);
    // Towards the eye along the view ray: the same pixel, a slightly smaller depth.
    p.xyz *= (1.0 - depthOffset);
    gl_Position = projectionMatrix * p;
    vColor = vertexColor;
}
)";

// Each segment becomes a quad lineWidth pixels wide with square caps, clipped at the near
// plane first so points behind the eye never reach the perspective divide.
constexpr char kLineGeometry[] = R"(#version 150 core
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
in vec3 vColor[];
out vec3 gColor;
out float gEdge; // distance from the centre line in pixels, signed
uniform mat4 viewportMatrix;
uniform float lineWidth;
void main() {
    vec4 a = gl_in[0].gl_Position;
    vec4 b = gl_in[1].gl_Position;
    vec3 ca = vColor[0];
    vec3 cb = vColor[1];
    float da = a.z + a.w;
    float db = b.z + b.w;
    if (da < 0.0 && db < 0.0)
        return;
    if (da < 0.0) {
        float t = da / (da - db);
        a = mix(a, b, t);
        ca = mix(ca, cb, t);
    } else if (db < 0.0) {
        float t = db / (db - da);
        b = mix(b, a, t);
        cb = mix(cb, ca, t);
    }
    vec2 pxPerNdc = vec2(viewportMatrix[0][0], viewportMatrix[1][1]);
    vec2 sa = a.xy / a.w * pxPerNdc;
    vec2 sb = b.xy / b.w * pxPerNdc;
    vec2 d = sb - sa;
    float len = length(d);
    vec2 dir = len > 1e-6 ? d / len : vec2(1.0, 0.0);
    // One pixel of fringe on each side for the anti-aliased edge.
    float halfWidth = 0.5 * lineWidth + 1.0;
    vec2 side = vec2(-dir.y, dir.x) * halfWidth / pxPerNdc;
    vec2 cap = dir * (0.5 * lineWidth) / pxPerNdc;
    gColor = ca;
    gEdge = -halfWidth;
    gl_Position = vec4(a.xy + (-cap - side) * a.w, a.z, a.w);
    EmitVertex();
    gEdge = halfWidth;
    gl_Position = vec4(a.xy + (-cap + side) * a.w, a.z, a.w);
    EmitVertex();
    gColor = cb;
    gEdge = -halfWidth;
    gl_Position = vec4(b.xy + (cap - side) * b.w, b.z, b.w);
    EmitVertex();
    gEdge = halfWidth;
    gl_Position = vec4(b.xy + (cap + side) * b.w, b.z, b.w);
    EmitVertex();
    EndPrimitive();
}
)";

// Coverage of the pixel by a line lineWidth wide: 1 inside, falling to 0 over the fringe.
constexpr char kLineFragment[] = R"(#version 150 core
in vec3 gColor;
in float gEdge;
out vec4 fragColor;
uniform float lineWidth;
void main() {
    float alpha = clamp(0.5 * lineWidth + 0.5 - abs(gEdge), 0.0, 1.0);
    if (alpha < 0.02)
        discard;
    fragColor = vec4(gColor, alpha);
}
)";

constexpr char kFlatFragment[] = R"(#version 150 core
in vec3 gColor;
out vec4 fragColor;
void main() {
    fragColor = vec4(gColor, 1.0);
}
)";

constexpr char kBackgroundVertex[] = R"(#version 150 core
in vec3 vertexPosition;
in vec3 vertexColor;
out vec3 gColor;
void main() {
    gColor = vertexColor;
    gl_Position = vec4(vertexPosition.xy, 0.0, 1.0);
}
)";

Qt3DRender::QEffect* makeEffect(Qt3DCore::QNode* owner, const char* vertex, const char* geometry,
                                const char* fragment,
                                std::initializer_list<Qt3DRender::QRenderState*> states,
                                const char* passKind) {
    auto* effect = new Qt3DRender::QEffect(owner);
    auto* technique = new Qt3DRender::QTechnique(effect);
    Qt3DRender::QGraphicsApiFilter* api = technique->graphicsApiFilter();
    api->setApi(Qt3DRender::QGraphicsApiFilter::OpenGL);
    api->setProfile(Qt3DRender::QGraphicsApiFilter::CoreProfile);
    api->setMajorVersion(3);
    api->setMinorVersion(2);
    auto* program = new Qt3DRender::QShaderProgram(technique);
    program->setVertexShaderCode(vertex);
    if (geometry)
        program->setGeometryShaderCode(geometry);
    program->setFragmentShaderCode(fragment);
    auto* pass = new Qt3DRender::QRenderPass(technique);
    pass->setShaderProgram(program);
    for (Qt3DRender::QRenderState* state : states)
        pass->addRenderState(state);
    if (passKind) {
        auto* key = new Qt3DRender::QFilterKey(pass);
        key->setName(QString::fromLatin1(kPassKey));
        key->setValue(QString::fromLatin1(passKind));
        pass->addFilterKey(key);
    }
    technique->addRenderPass(pass);
    effect->addTechnique(technique);
    return effect;
}

Qt3DRender::QDepthTest* depthTest(Qt3DRender::QDepthTest::DepthFunction function) {
    auto* test = new Qt3DRender::QDepthTest;
    test->setDepthFunction(function);
    return test;
}

Qt3DRender::QMaterial* materialFor(Qt3DRender::QEffect* effect) {
    auto* material = new Qt3DRender::QMaterial;
    material->setEffect(effect);
    return material;
}

} // namespace

Materials::Materials(Qt3DCore::QNode* owner) {
    m_surface = makeEffect(owner, kSurfaceVertex, nullptr, kSurfaceFragment, {}, kSurfacePass);
    auto* cull = new Qt3DRender::QCullFace;
    cull->setMode(Qt3DRender::QCullFace::Back);
    // A pass with its own states needs its own depth test (the OpenGL renderer drops it).
    m_surfaceCulled = makeEffect(owner, kSurfaceVertex, nullptr, kSurfaceFragment,
                                 {cull, depthTest(Qt3DRender::QDepthTest::Less)}, kSurfacePass);
    m_lines = makeEffect(owner, kLineVertex, kLineGeometry, kLineFragment, {}, kLinePass);
    // Cameras behind or under the panel (a grid wrapped round a leading edge) shown through it.
    m_linesXray = makeEffect(owner, kLineVertex, kLineGeometry, kLineFragment,
                             {depthTest(Qt3DRender::QDepthTest::Always)}, kLinePass);
    m_background = makeEffect(
        owner, kBackgroundVertex, nullptr, kFlatFragment,
        {depthTest(Qt3DRender::QDepthTest::Always), new Qt3DRender::QNoDepthMask}, nullptr);
}

Qt3DRender::QMaterial* Materials::surface(const SurfaceStyle& style) const {
    auto* material = materialFor(style.cullBack ? m_surfaceCulled : m_surface);
    material->addParameter(new Qt3DRender::QParameter("lighting", style.lighting));
    material->addParameter(new Qt3DRender::QParameter(
        "backColor", QVector3D(style.backColour.r, style.backColour.g, style.backColour.b)));
    material->addParameter(new Qt3DRender::QParameter("backTint", style.backTint));
    return material;
}

Qt3DRender::QMaterial* Materials::lines(float widthPx, float depthOffset) const {
    auto* material = materialFor(m_lines);
    material->addParameter(new Qt3DRender::QParameter("lineWidth", widthPx));
    material->addParameter(new Qt3DRender::QParameter("depthOffset", depthOffset));
    return material;
}

void Materials::setXray(Qt3DRender::QMaterial* lines, bool on) const {
    lines->setEffect(on ? m_linesXray : m_lines);
}

Qt3DRender::QMaterial* Materials::background() const {
    return materialFor(m_background);
}

} // namespace geocover::viewport
