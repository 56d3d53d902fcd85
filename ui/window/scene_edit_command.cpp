#include "ui/window/scene_edit_command.h"

namespace mv::ui {

SceneEditCommand::SceneEditCommand(const QString& text, Scene before, Scene after, Apply apply, int mergeKey)
    : QUndoCommand(text), before_(std::move(before)), after_(std::move(after)), apply_(std::move(apply)),
      mergeKey_(mergeKey)
{
}

void SceneEditCommand::undo()
{
    apply_(before_);
}

void SceneEditCommand::redo()
{
    apply_(after_);
}

int SceneEditCommand::id() const
{
    return mergeKey_;
}

bool SceneEditCommand::mergeWith(const QUndoCommand* other)
{
    const auto* o = dynamic_cast<const SceneEditCommand*>(other);
    if (!o || o->mergeKey_ != mergeKey_ || mergeKey_ < 0)
        return false;
    after_ = o->after_;
    return true;
}

} // namespace mv::ui
