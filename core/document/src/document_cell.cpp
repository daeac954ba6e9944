// The robot cell of the Document: the cell as an undo step, and which derived robot results a
// change leaves standing. The jobs themselves are in document_robot_jobs.cpp.
#include "background_jobs.h"
#include "document/commands/command_ids.h"
#include "document/commands/settings_commands.h"
#include "document/document.h"
#include "robot_jobs.h"

#include <QUndoStack>

namespace geocover::document {

namespace {

/// A cell change; with a merge id, the next change of the same id becomes part of this one
/// (Qt undoframework), and one merged back to where it started vanishes.
class SetCellCommand : public SetValueCommand<std::optional<RobotCell>> {
public:
    SetCellCommand(Document& document, Apply apply, std::optional<RobotCell> before,
                   std::optional<RobotCell> after, const QString& text, int mergeId)
        : SetValueCommand(document, apply, std::move(before), std::move(after), text)
        , m_mergeId(mergeId) {}

    int id() const override { return m_mergeId; }
    bool mergeWith(const QUndoCommand* other) override {
        const auto* edit = dynamic_cast<const SetCellCommand*>(other);
        if (!edit || m_mergeId == kNoMerge || edit->m_mergeId != m_mergeId)
            return false;
        setAfter(edit->after());
        setObsolete(after() == before());
        return true;
    }

private:
    int m_mergeId;
};

} // namespace

void Document::initRobotJobs() {
    m_robot = std::make_shared<detail::RobotJobs>();
    // Viewpoints moved, added or removed: every answer and the map are of other viewpoints.
    const auto dropAll = [this] { dropRobotResults(false, tr("the viewpoints changed")); };
    connect(this, &Document::placementChanged, this, dropAll);
    connect(this, &Document::setAdded, this, dropAll);
    connect(this, &Document::setRemoved, this, dropAll);
    connect(this, &Document::documentReset, this, dropAll);
    // The camera's d0 is the tilt tolerance's pivot and bounds the stand-off (the depth band).
    connect(this, &Document::cameraChanged, this,
            [this] { dropRobotResults(false, tr("the camera changed")); });
    // Renaming, recolouring or hiding a set keeps its nodes (shared, immutable): keep the answers.
    connect(this, &Document::setChanged, this, [this, dropAll](auto id) {
        const SavedSet* s = set(id);
        if (!m_robot)
            return;
        bool stale = !s;
        if (const auto& reach = m_robot->reach; reach && !stale) {
            const auto it = reach->sets.find(id);
            stale = it != reach->sets.end() && it->second.nodes != s->nodes;
        }
        if (const auto& job = m_robot->job; job && !stale)
            for (std::size_t k = 0; k < job->setIds.size(); ++k)
                stale = stale || (job->setIds[k] == id && job->setNodes[k] != s->nodes);
        if (stale)
            dropAll();
    });
}

void Document::setCell(std::optional<RobotCell> cell, const QString& text, int mergeKey) {
    if (cell)
        validateCell(*cell);
    if (cell == m_data.cell)
        return;
    const int merge = mergeKey < 0 ? kNoMerge : mergeId(CommandId::CellField) + mergeKey;
    m_undo->push(new SetCellCommand(*this, &Document::applyCell, m_data.cell, std::move(cell),
                                    text.isEmpty() ? tr("Change robot cell") : text, merge));
}

void Document::applyCell(const std::optional<RobotCell>& cell) {
    if (cell == m_data.cell)
        return;
    // How the program is simulated changes neither what the robot reaches nor where its base
    // may go: the reachability, the placement map and a running robot job stay.
    const bool reachSame = cell && m_data.cell && cell->sameButSimulation(*m_data.cell);
    m_data.cell = cell;
    touched();
    if (!m_robot->delivering && !reachSame) {
        const bool keepMap = cell && m_robot->map && m_robot->mapCell.sameButBase(*cell);
        dropRobotResults(keepMap, tr("the robot cell changed"));
    }
    // A reachable-only automatic coverage run built its filter from the cell it started with
    // (even a base moved by Place Robot Automatically): its viewpoints would be the old cell's.
    if (m_autoJob && m_autoJob->reach)
        abandonAutoCoverage(tr("the robot cell changed"));
    emit cellChanged();
}

void Document::setRobotProvider(const RobotProvider* robots) {
    m_robot->provider = robots;
}

// m_robot goes first when the document is destroyed: views asking while it dies see nothing.
const RobotProvider* Document::robotProvider() const {
    return m_robot ? m_robot->provider : nullptr;
}

std::shared_ptr<const CellReachability> Document::reachability() const {
    return m_robot ? m_robot->reach : nullptr;
}

std::shared_ptr<const BaseMap> Document::baseMap() const {
    return m_robot ? m_robot->map : nullptr;
}

void Document::dropRobotResults(bool keepMap, const QString& reason) {
    if (!m_robot)
        return;
    if (m_robot->job) {
        m_robot->job->cancel();
        m_robot->job.reset();
        emit robotJobFinished(false, reason);
    }
    const bool had = m_robot->reach || (!keepMap && m_robot->map);
    m_robot->reach.reset();
    if (!keepMap)
        m_robot->map.reset();
    if (had)
        emit reachabilityChanged();
}

} // namespace geocover::document
