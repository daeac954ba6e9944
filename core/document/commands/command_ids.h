#pragma once

namespace geocover::document {

/// QUndoCommand::id() of the commands that merge with their predecessor (Qt's undoframework):
/// consecutive commands with the same id on the same session become one undo step.
enum class CommandId : int {
    MoveStart = 1,    ///< dragging the start point
    RotateStart,      ///< turning the start direction (wheel)
    ProjectionFactor, ///< pf steps
    CellField = 1000, ///< robot cell edits: CellField + the caller's merge key (one per field)
};

/// The value QUndoCommand::id() returns; -1 (no merging) for every other command.
constexpr int mergeId(CommandId id) {
    return static_cast<int>(id);
}
inline constexpr int kNoMerge = -1;

} // namespace geocover::document
