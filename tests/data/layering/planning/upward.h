#pragma once
// A planning header that reaches up into the document layer: the include layering check
// (cmake/GeocoverLayering.cmake) must refuse it. Test data only; never compiled.
#include "geometry/mesh.h"
#include "document/document.h"
