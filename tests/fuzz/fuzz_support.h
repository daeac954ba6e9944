#pragma once

// Shared by the fuzz targets: what counts as a well-behaved refusal, and the mesh path every
// imported panel takes. Anything a target does not catch (another exception type, a crash, a
// sanitizer report, an abort from here) is a finding for libFuzzer.

#include "geometry/error.h"
#include "geometry/mesh.h"

#include <string>
#include <string_view>

namespace geocover::fuzz {

/// With GEOCOVER_FUZZ_VERBOSE set, prints what became of an input (replaying one file with it
/// shows whether a seed is accepted, and if not, why).
void note(const std::string& outcome);

/// Aborts (a finding) unless the message is what users are promised: one non-empty line that
/// starts with `name` ("<file>: <problem>"); an empty `name` skips the prefix check.
void checkRefusal(const InputError& error, std::string_view name);

/// What the programs do with every imported mesh: cleanupMesh, PanelMesh (normals, topology,
/// folds) and its ray index, with one ray and one closest-point query. InputError from
/// cleanupMesh ("nothing left") is a valid refusal and passes through to the caller.
void exercisePanel(geometry::TriangleMesh mesh);

} // namespace geocover::fuzz
