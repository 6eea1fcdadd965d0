// The inspector's editor parts by parameter, for the inspector suites: the child
// widget named `name` ("value", "devices", ...) of the editor of `param`, or nullptr.
// Control (test) thread.
#pragma once

#include "ui/inspector/inspector.h"
#include "ui/inspector/param_editors.h"

#include <QString>

namespace kg::test {

template <typename T>
T* part(const ui::Inspector& in, const QString& param, const QString& name = "value")
{
    ui::ParamEditor* e = in.editor(param);
    return e ? e->findChild<T*>(name) : nullptr;
}

} // namespace kg::test
