#pragma once

class QColor;
class QObject;

namespace Qt3DRender {
class QCamera;
class QFrameGraphNode;
class QLayer;
class QRenderCapture;
class QRenderStateSet;
} // namespace Qt3DRender

namespace geocover::viewport {

/// The viewport's frame graph: the background layer first (gradient, no depth), then the scene
/// with both sides of every face, an explicit depth test and multisampling, ending in the render
/// capture so a captured frame holds the whole picture.
struct FrameGraph {
    Qt3DRender::QFrameGraphNode* root = nullptr;
    Qt3DRender::QRenderCapture* capture = nullptr;
};

/// A pass filter for `passKind` (the materials' pass key) under `parent`, then the scene's
/// render states: both sides of every face, depth test Less, multisampling. Returns the state
/// set, to hang further states or nodes on.
Qt3DRender::QRenderStateSet* scenePassBranch(Qt3DRender::QFrameGraphNode* parent,
                                             const char* passKind);

FrameGraph buildFrameGraph(QObject* surface, Qt3DRender::QCamera* camera,
                           Qt3DRender::QLayer* backgroundLayer);

} // namespace geocover::viewport
