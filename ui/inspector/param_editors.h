// The inspector's per-type parameter editors, made from a ParamSpec by one factory
// (createParamEditor). An editor only shows a value and reports what the user did;
// it never touches the document: the Inspector commits what it reports (one
// GraphDocument::setParam per edit) and writes the document's value back with
// setValue(), which emits nothing, so the two cannot loop.
//
//   Scalar  QDoubleSpinBox ("value"); range from min/max where finite, decimals from
//           the range and the default; plus a QSlider ("slider", 1000 ticks) when both
//           bounds are finite.
//   Int     QSpinBox ("value"); plus a QSlider ("slider", one tick per integer) when
//           both bounds are finite.
//   Bool    QCheckBox ("value").
//   Enum    QComboBox ("value") of enumValues, in declaration order.
//   Vec3    three QDoubleSpinBox ("x", "y", "z"); an edit of one commits the vector.
//   String  QLineEdit ("value"), committed on editingFinished; a file path
//           (isFilePath) adds a "..." QToolButton ("browse") that asks the Inspector
//           for a file (browseRequested); a device URI (editorHint kDeviceUriHint)
//           adds a DevicePicker ("devices", device_picker.h) whose choice is one edit.
//
// Spin boxes have keyboardTracking off: typing commits once, on Enter or focus-out;
// an arrow key, arrow click or wheel notch commits at once. The wheel edits a spin
// box, slider or combo only while it has the focus (scrolling the panel edits nothing). A unit is each spin
// box's suffix; the description (and range) is every child's tooltip.
//
// Thread: GUI thread. Ownership: an editor is a QWidget owned by its parent.
#pragma once

#include "graph/params.h"

#include <QWidget>

class QDoubleSpinBox;

namespace kg::ui {

class ParamEditor : public QWidget {
    Q_OBJECT
public:
    explicit ParamEditor(ParamSpec spec, QWidget* parent = nullptr);

    const ParamSpec& spec() const { return spec_; }
    // Shows `canonical` (checkParamValue's form). Emits nothing.
    virtual void setValue(const QVariant& canonical) = 0;
    // The value shown, in a form checkParamValue takes.
    virtual QVariant value() const = 0;
    // Read-only: shown, not editable (nothing is emitted).
    virtual void setReadOnly(bool readOnly) = 0;

signals:
    // The user changed the value: one discrete edit, or one step of a gesture.
    void edited(const QVariant& value);
    // A mouse gesture (slider drag, a held spin-box arrow) begins / ends. The edits
    // reported between the two are meant as one undo step.
    void gestureStarted();
    void gestureFinished();
    // The file editor's "..." button (isFilePath only).
    void browseRequested();

protected:
    // Tooltip for the editor's children: description, range and unit.
    QString toolTipText() const;
    // Spin boxes, sliders, combos: the wheel edits only a focused one; a spin box's
    // mouse press and release (on its arrows) are gestureStarted / gestureFinished.
    bool eventFilter(QObject* watched, QEvent* event) override;
    void watch(QWidget* w);

    ParamSpec spec_;
};

// The editor for spec.type (a file editor for a String with isFilePath). Never null.
ParamEditor* createParamEditor(const ParamSpec& spec, QWidget* parent = nullptr);

// Decimals a Scalar editor shows: from the span of a finite range (about three
// significant digits of it), at least enough to show the default exactly; 1..6.
int scalarDecimals(const ParamSpec& spec);

// A value as short read-only text ("0.5", "true", "1, 2, 3"), for unknown types.
QString paramValueText(const QVariant& value);

} // namespace kg::ui
