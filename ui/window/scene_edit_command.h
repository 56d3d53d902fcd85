#pragma once
#include "scene/scene.h"

#include <QUndoCommand>

#include <functional>

namespace mv::ui {

// One edit of the scene, kept as the whole scene before and after: undo restores it exactly, bit for bit.
// Edits with the same non-negative mergeKey in a row (the steps of one drag, one spin box) merge into one.
class SceneEditCommand : public QUndoCommand {
public:
    using Apply = std::function<void(const Scene&)>;
    SceneEditCommand(const QString& text, Scene before, Scene after, Apply apply, int mergeKey = -1);

    void undo() override;
    void redo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    Scene before_;
    Scene after_;
    Apply apply_;
    int mergeKey_;
};

// Merge keys: edits of one kind on one ball.
constexpr int kMergeDragBase = 1 << 20;

} // namespace mv::ui
