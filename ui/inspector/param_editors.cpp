#include "param_editors.h"

#include "device_picker.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QMouseEvent>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QToolButton>

#include <algorithm>
#include <climits>
#include <cmath>
#include <utility>

namespace kg::ui {
namespace {

// Spin-box limits where the declared range is open: wide enough for any value a
// motion graph uses, narrow enough that the box is not absurdly wide. A value
// outside is still shown (setValue widens the box's range to include it).
constexpr double kOpenLimit = 1e9;
// A Scalar slider's resolution.
constexpr int kSliderTicks = 1000;

bool bounded(const ParamSpec& s)
{
    return std::isfinite(s.min) && std::isfinite(s.max) && s.max > s.min;
}

int decimalsOf(double x)
{
    for (int k = 0; k < 6; ++k) {
        const double scaled = x * std::pow(10.0, k);
        if (std::abs(scaled - std::round(scaled)) < 1e-9 * std::max(1.0, std::abs(scaled)))
            return k;
    }
    return 6;
}

QHBoxLayout* row(QWidget* w)
{
    auto* l = new QHBoxLayout(w);
    l->setContentsMargins(0, 0, 0, 0);
    l->setSpacing(4);
    return l;
}

void setupDoubleSpin(QDoubleSpinBox* spin, double min, double max, int decimals, double step, const QString& unit)
{
    spin->setKeyboardTracking(false);
    spin->setDecimals(decimals);
    spin->setRange(min, max);
    spin->setSingleStep(step);
    if (!unit.isEmpty())
        spin->setSuffix(QStringLiteral(" ") + unit);
    spin->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    // Room for a usual value and its unit beside a slider (the unit was cut off).
    spin->setMinimumWidth(spin->fontMetrics().horizontalAdvance(QStringLiteral("-0000.00") + spin->suffix()) + 34);
}

// Shows x in a spin box, widening an open range to hold it. No signals.
void showDouble(QDoubleSpinBox* spin, double x, bool open)
{
    const QSignalBlocker block(spin);
    if (open && std::isfinite(x) && (x < spin->minimum() || x > spin->maximum()))
        spin->setRange(std::min(spin->minimum(), x), std::max(spin->maximum(), x));
    spin->setValue(x);
}

class ScalarEditor final : public ParamEditor {
public:
    explicit ScalarEditor(ParamSpec s, QWidget* parent) : ParamEditor(std::move(s), parent)
    {
        auto* l = row(this);
        spin_ = new QDoubleSpinBox(this);
        spin_->setObjectName(QStringLiteral("value"));
        const int decimals = scalarDecimals(spec_);
        double step = 0.1;
        if (bounded(spec_)) {
            step = std::pow(10.0, std::floor(std::log10((spec_.max - spec_.min) / 100.0)));
            step = std::max(step, std::pow(10.0, -decimals));
        }
        setupDoubleSpin(spin_, std::isfinite(spec_.min) ? spec_.min : -kOpenLimit,
                        std::isfinite(spec_.max) ? spec_.max : kOpenLimit, decimals, step, spec_.unit);
        spin_->setToolTip(toolTipText());
        l->addWidget(spin_, 2);
        watch(spin_);
        connect(spin_, &QDoubleSpinBox::valueChanged, this, [this](double x) {
            showOnSlider(x);
            emit edited(x);
        });
        if (bounded(spec_)) {
            slider_ = new QSlider(Qt::Horizontal, this);
            slider_->setObjectName(QStringLiteral("slider"));
            slider_->setRange(0, kSliderTicks);
            slider_->setSingleStep(kSliderTicks / 100);
            slider_->setPageStep(kSliderTicks / 10);
            slider_->setToolTip(toolTipText());
            watch(slider_);
            l->addWidget(slider_, 3);
            connect(slider_, &QSlider::valueChanged, this, [this](int tick) {
                {
                    const QSignalBlocker block(spin_);
                    spin_->setValue(spec_.min + (spec_.max - spec_.min) * tick / kSliderTicks);
                }
                emit edited(spin_->value());   // rounded to the decimals shown
            });
            connect(slider_, &QSlider::sliderPressed, this, &ParamEditor::gestureStarted);
            connect(slider_, &QSlider::sliderReleased, this, &ParamEditor::gestureFinished);
        }
    }
    void setValue(const QVariant& v) override
    {
        showDouble(spin_, v.toDouble(), !bounded(spec_));
        showOnSlider(v.toDouble());
    }
    QVariant value() const override { return spin_->value(); }
    void setReadOnly(bool ro) override
    {
        spin_->setReadOnly(ro);
        if (slider_)
            slider_->setEnabled(!ro);
    }

private:
    void showOnSlider(double x)
    {
        if (!slider_)
            return;
        const QSignalBlocker block(slider_);
        slider_->setValue(int(std::lround((x - spec_.min) / (spec_.max - spec_.min) * kSliderTicks)));
    }
    QDoubleSpinBox* spin_ = nullptr;
    QSlider* slider_ = nullptr;
};

class IntEditor final : public ParamEditor {
public:
    explicit IntEditor(ParamSpec s, QWidget* parent) : ParamEditor(std::move(s), parent)
    {
        auto* l = row(this);
        spin_ = new QSpinBox(this);
        spin_->setObjectName(QStringLiteral("value"));
        spin_->setKeyboardTracking(false);
        const int lo = std::isfinite(spec_.min) ? int(std::clamp(spec_.min, double(INT_MIN), double(INT_MAX))) : INT_MIN;
        const int hi = std::isfinite(spec_.max) ? int(std::clamp(spec_.max, double(INT_MIN), double(INT_MAX))) : INT_MAX;
        spin_->setRange(lo, hi);
        if (!spec_.unit.isEmpty())
            spin_->setSuffix(QStringLiteral(" ") + spec_.unit);
        spin_->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
        spin_->setToolTip(toolTipText());
        l->addWidget(spin_, 2);
        watch(spin_);
        connect(spin_, &QSpinBox::valueChanged, this, [this](int x) {
            showOnSlider(x);
            emit edited(qlonglong(x));
        });
        if (bounded(spec_)) {
            slider_ = new QSlider(Qt::Horizontal, this);
            slider_->setObjectName(QStringLiteral("slider"));
            slider_->setRange(lo, hi);
            slider_->setPageStep(std::max(1, (hi - lo) / 10));
            slider_->setToolTip(toolTipText());
            watch(slider_);
            l->addWidget(slider_, 3);
            connect(slider_, &QSlider::valueChanged, this, [this](int x) {
                {
                    const QSignalBlocker block(spin_);
                    spin_->setValue(x);
                }
                emit edited(qlonglong(x));
            });
            connect(slider_, &QSlider::sliderPressed, this, &ParamEditor::gestureStarted);
            connect(slider_, &QSlider::sliderReleased, this, &ParamEditor::gestureFinished);
        }
    }
    void setValue(const QVariant& v) override
    {
        const int x = int(std::clamp(v.toLongLong(), qlonglong(INT_MIN), qlonglong(INT_MAX)));
        {
            const QSignalBlocker block(spin_);
            spin_->setValue(x);
        }
        showOnSlider(x);
    }
    QVariant value() const override { return qlonglong(spin_->value()); }
    void setReadOnly(bool ro) override
    {
        spin_->setReadOnly(ro);
        if (slider_)
            slider_->setEnabled(!ro);
    }

private:
    void showOnSlider(int x)
    {
        if (!slider_)
            return;
        const QSignalBlocker block(slider_);
        slider_->setValue(x);
    }
    QSpinBox* spin_ = nullptr;
    QSlider* slider_ = nullptr;
};

class BoolEditor final : public ParamEditor {
public:
    explicit BoolEditor(ParamSpec s, QWidget* parent) : ParamEditor(std::move(s), parent)
    {
        box_ = new QCheckBox(this);
        box_->setObjectName(QStringLiteral("value"));
        box_->setToolTip(toolTipText());
        auto* l = row(this);
        l->addWidget(box_);
        l->addStretch(1);   // the box is as wide as its indicator: a click beside it does nothing
        connect(box_, &QCheckBox::toggled, this, [this](bool on) { emit edited(on); });
    }
    void setValue(const QVariant& v) override
    {
        const QSignalBlocker block(box_);
        box_->setChecked(v.toBool());
    }
    QVariant value() const override { return box_->isChecked(); }
    void setReadOnly(bool ro) override { box_->setEnabled(!ro); }

private:
    QCheckBox* box_ = nullptr;
};

class EnumEditor final : public ParamEditor {
public:
    explicit EnumEditor(ParamSpec s, QWidget* parent) : ParamEditor(std::move(s), parent)
    {
        combo_ = new QComboBox(this);
        combo_->setObjectName(QStringLiteral("value"));
        combo_->addItems(spec_.enumValues);
        combo_->setToolTip(toolTipText());
        combo_->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
        watch(combo_);
        row(this)->addWidget(combo_);
        connect(combo_, &QComboBox::currentIndexChanged, this, [this](int i) {
            if (i >= 0)
                emit edited(combo_->itemText(i));
        });
    }
    void setValue(const QVariant& v) override
    {
        const QSignalBlocker block(combo_);
        combo_->setCurrentIndex(combo_->findText(v.toString()));
    }
    QVariant value() const override { return combo_->currentText(); }
    void setReadOnly(bool ro) override { combo_->setEnabled(!ro); }

private:
    QComboBox* combo_ = nullptr;
};

class Vec3Editor final : public ParamEditor {
public:
    explicit Vec3Editor(ParamSpec s, QWidget* parent) : ParamEditor(std::move(s), parent)
    {
        auto* l = row(this);
        const QVariantList def = spec_.defaultValue.toList();
        int decimals = 3;
        for (const QVariant& c : def)
            decimals = std::max(decimals, decimalsOf(c.toDouble()));
        const double step = spec_.unit == QLatin1String("deg") ? 1.0 : spec_.unit == QLatin1String("m") ? 0.01 : 0.1;
        const char* names[] = {"x", "y", "z"};
        for (int i = 0; i < 3; ++i) {
            auto* spin = new QDoubleSpinBox(this);
            spin->setObjectName(QLatin1String(names[i]));
            setupDoubleSpin(spin, std::isfinite(spec_.min) ? spec_.min : -kOpenLimit,
                            std::isfinite(spec_.max) ? spec_.max : kOpenLimit, decimals, step, spec_.unit);
            spin->setToolTip(QStringLiteral("%1 (%2)").arg(toolTipText(), QLatin1String(names[i])));
            l->addWidget(spin);
            watch(spin);
            connect(spin, &QDoubleSpinBox::valueChanged, this, [this] { emit edited(value()); });
            spins_[i] = spin;
        }
    }
    void setValue(const QVariant& v) override
    {
        const QVariantList parts = v.toList();
        for (int i = 0; i < 3; ++i)
            showDouble(spins_[i], i < parts.size() ? parts[i].toDouble() : 0.0, true);
    }
    QVariant value() const override
    {
        return QVariantList{spins_[0]->value(), spins_[1]->value(), spins_[2]->value()};
    }
    void setReadOnly(bool ro) override
    {
        for (QDoubleSpinBox* s : spins_)
            s->setReadOnly(ro);
    }

private:
    QDoubleSpinBox* spins_[3] = {};
};

class StringEditor final : public ParamEditor {
public:
    explicit StringEditor(ParamSpec s, QWidget* parent) : ParamEditor(std::move(s), parent)
    {
        auto* l = row(this);
        edit_ = new QLineEdit(this);
        edit_->setObjectName(QStringLiteral("value"));
        edit_->setToolTip(toolTipText());
        l->addWidget(edit_);
        // editingFinished comes on Enter and again on focus-out: commit only a change.
        connect(edit_, &QLineEdit::editingFinished, this, [this] {
            if (edit_->text() != shown_)
                emit edited(edit_->text());
        });
        if (spec_.isFilePath) {
            browse_ = new QToolButton(this);
            browse_->setObjectName(QStringLiteral("browse"));
            browse_->setText(QStringLiteral("\u2026"));
            browse_->setToolTip(tr("Choose a file"));
            l->addWidget(browse_);
            connect(browse_, &QToolButton::clicked, this, &ParamEditor::browseRequested);
        }
        if (spec_.editorHint == QLatin1String(kDeviceUriHint)) {
            picker_ = new DevicePicker(this);
            l->addWidget(picker_);
            // A choice is one edit, as a typed value is (nothing when already set).
            connect(picker_, &DevicePicker::chosen, this, [this](const QString& source) {
                if (source != shown_)
                    emit edited(source);
            });
        }
    }
    void setValue(const QVariant& v) override
    {
        shown_ = v.toString();
        const QSignalBlocker block(edit_);
        edit_->setText(shown_);
        if (picker_)
            picker_->setCurrent(shown_);
    }
    QVariant value() const override { return edit_->text(); }
    void setReadOnly(bool ro) override
    {
        edit_->setReadOnly(ro);
        if (browse_)
            browse_->setEnabled(!ro);
        if (picker_)
            picker_->setEnabled(!ro);
    }

private:
    QLineEdit* edit_ = nullptr;
    QToolButton* browse_ = nullptr;
    DevicePicker* picker_ = nullptr;
    QString shown_;
};

} // namespace

ParamEditor::ParamEditor(ParamSpec spec, QWidget* parent) : QWidget(parent), spec_(std::move(spec))
{
    // Committed: the fields hold the value, not typing in progress, so Ctrl+Z goes to
    // the document (ui/shell/undo_routing.h) instead of the field's own undo.
    connect(this, &ParamEditor::edited, this, [this] {
        for (QLineEdit* field : findChildren<QLineEdit*>())
            field->setModified(false);
    });
}

QString ParamEditor::toolTipText() const
{
    QString tip = spec_.description;
    if ((spec_.type == ParamType::Scalar || spec_.type == ParamType::Int)
        && (std::isfinite(spec_.min) || std::isfinite(spec_.max))) {
        const QString lo = std::isfinite(spec_.min) ? QString::number(spec_.min) : QStringLiteral("-\u221e");
        const QString hi = std::isfinite(spec_.max) ? QString::number(spec_.max) : QStringLiteral("\u221e");
        tip += QStringLiteral("\nRange: %1 \u2013 %2%3")
                   .arg(lo, hi, spec_.unit.isEmpty() ? QString() : QStringLiteral(" ") + spec_.unit);
    } else if (!spec_.unit.isEmpty()) {
        tip += QStringLiteral("\nUnit: %1").arg(spec_.unit);
    }
    return tip.trimmed();
}

void ParamEditor::watch(QWidget* w)
{
    // Wheel only when focused (StrongFocus: a wheel does not give the focus either),
    // so scrolling the inspector over an editor scrolls and edits nothing.
    w->setFocusPolicy(Qt::StrongFocus);
    w->installEventFilter(this);
}

bool ParamEditor::eventFilter(QObject* watched, QEvent* event)
{
    auto* w = qobject_cast<QWidget*>(watched);
    if (event->type() == QEvent::Wheel && w && !w->hasFocus()) {
        event->ignore();   // on to the scroll area
        return true;
    }
    // A press on a spin box itself (its arrows; the text area is its line edit's)
    // starts a gesture: holding an arrow auto-repeats, and that is one edit.
    if (qobject_cast<QAbstractSpinBox*>(watched)) {
        if (event->type() == QEvent::MouseButtonPress && static_cast<QMouseEvent*>(event)->button() == Qt::LeftButton)
            emit gestureStarted();
        else if (event->type() == QEvent::MouseButtonRelease
                 && static_cast<QMouseEvent*>(event)->button() == Qt::LeftButton)
            emit gestureFinished();
    }
    return QWidget::eventFilter(watched, event);
}

ParamEditor* createParamEditor(const ParamSpec& spec, QWidget* parent)
{
    ParamEditor* e = nullptr;
    switch (spec.type) {
    case ParamType::Scalar: e = new ScalarEditor(spec, parent); break;
    case ParamType::Int: e = new IntEditor(spec, parent); break;
    case ParamType::Bool: e = new BoolEditor(spec, parent); break;
    case ParamType::Enum: e = new EnumEditor(spec, parent); break;
    case ParamType::Vec3: e = new Vec3Editor(spec, parent); break;
    case ParamType::String: e = new StringEditor(spec, parent); break;
    }
    if (!e)   // a ParamType added later: edit it as text, checkParamValue judges
        e = new StringEditor(spec, parent);
    e->setObjectName(QStringLiteral("param:") + spec.name);
    return e;
}

int scalarDecimals(const ParamSpec& spec)
{
    int d = 3;
    if (bounded(spec))
        d = std::clamp(3 - int(std::floor(std::log10(spec.max - spec.min))), 1, 6);
    return std::clamp(std::max(d, decimalsOf(spec.defaultValue.toDouble())), 1, 6);
}

QString paramValueText(const QVariant& value)
{
    if (value.typeId() == QMetaType::QVariantList) {
        QStringList parts;
        for (const QVariant& v : value.toList())
            parts << paramValueText(v);
        return parts.join(QStringLiteral(", "));
    }
    if (value.typeId() == QMetaType::Bool)
        return value.toBool() ? QStringLiteral("true") : QStringLiteral("false");
    if (value.typeId() == QMetaType::Double)
        return QString::number(value.toDouble(), 'g', 12);
    return value.toString();
}

} // namespace kg::ui
