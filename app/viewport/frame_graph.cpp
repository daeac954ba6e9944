#include "viewport/frame_graph.h"

#include "viewport/materials.h"

#include <QColor>
#include <Qt3DRender/QBlendEquation>
#include <Qt3DRender/QBlendEquationArguments>
#include <Qt3DRender/QCamera>
#include <Qt3DRender/QCameraSelector>
#include <Qt3DRender/QClearBuffers>
#include <Qt3DRender/QCullFace>
#include <Qt3DRender/QDepthTest>
#include <Qt3DRender/QFilterKey>
#include <Qt3DRender/QLayer>
#include <Qt3DRender/QLayerFilter>
#include <Qt3DRender/QMultiSampleAntiAliasing>
#include <Qt3DRender/QRenderCapture>
#include <Qt3DRender/QRenderPassFilter>
#include <Qt3DRender/QRenderStateSet>
#include <Qt3DRender/QRenderSurfaceSelector>
#include <Qt3DRender/QViewport>

namespace geocover::viewport {

namespace {

/// Layer filter (everything but the background) → pass filter → state set.
Qt3DRender::QRenderStateSet* sceneBranch(Qt3DRender::QFrameGraphNode* parent,
                                         Qt3DRender::QLayer* backgroundLayer,
                                         const char* passKind) {
    using namespace Qt3DRender;
    auto* layers = new QLayerFilter(parent);
    layers->addLayer(backgroundLayer);
    layers->setFilterMode(QLayerFilter::DiscardAnyMatchingLayers);
    return scenePassBranch(layers, passKind);
}

} // namespace

Qt3DRender::QRenderStateSet* scenePassBranch(Qt3DRender::QFrameGraphNode* parent,
                                             const char* passKind) {
    using namespace Qt3DRender;
    auto* passes = new QRenderPassFilter(parent);
    auto* key = new QFilterKey(passes);
    key->setName(QString::fromLatin1(kPassKey));
    key->setValue(QString::fromLatin1(passKind));
    passes->addMatch(key);
    auto* states = new QRenderStateSet(passes);
    auto* cull = new QCullFace;
    cull->setMode(QCullFace::NoCulling);
    auto* depth = new QDepthTest;
    depth->setDepthFunction(QDepthTest::Less);
    states->addRenderState(cull);
    states->addRenderState(depth);
    states->addRenderState(new QMultiSampleAntiAliasing);
    return states;
}

FrameGraph buildFrameGraph(QObject* surface, Qt3DRender::QCamera* camera,
                           Qt3DRender::QLayer* backgroundLayer) {
    using namespace Qt3DRender;
    auto* selector = new QRenderSurfaceSelector;
    selector->setSurface(surface);
    auto* viewport = new QViewport(selector);
    viewport->setNormalizedRect(QRectF(0, 0, 1, 1));
    auto* cameraSelector = new QCameraSelector(viewport);
    cameraSelector->setCamera(camera);

    // Branch 1: clear, then the background gradient without touching the depth buffer.
    auto* clear = new QClearBuffers(cameraSelector);
    clear->setBuffers(QClearBuffers::ColorDepthBuffer);
    clear->setClearColor(QColor(40, 46, 56));
    auto* backgroundFilter = new QLayerFilter(clear);
    backgroundFilter->addLayer(backgroundLayer);
    backgroundFilter->setFilterMode(QLayerFilter::AcceptAnyMatchingLayers);

    // Branches 2 and 3: opaque surfaces, then the blended lines over them. Any render state
    // set turns the OpenGL renderer's default depth test off, so it is added explicitly; no
    // culling keeps both sides of a panel.
    sceneBranch(cameraSelector, backgroundLayer, kSurfacePass);
    auto* lines = sceneBranch(cameraSelector, backgroundLayer, kLinePass);
    auto* blend = new QBlendEquationArguments;
    blend->setSourceRgb(QBlendEquationArguments::SourceAlpha);
    blend->setDestinationRgb(QBlendEquationArguments::OneMinusSourceAlpha);
    blend->setSourceAlpha(QBlendEquationArguments::One);
    blend->setDestinationAlpha(QBlendEquationArguments::OneMinusSourceAlpha);
    auto* equation = new QBlendEquation;
    equation->setBlendFunction(QBlendEquation::Add);
    lines->addRenderState(blend);
    lines->addRenderState(equation);
    // The capture sits on the last branch, so a captured frame holds everything.
    auto* capture = new QRenderCapture(lines);
    return {selector, capture};
}

} // namespace geocover::viewport
