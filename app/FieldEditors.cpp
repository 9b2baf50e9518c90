#include "FieldEditors.h"

#include "RequestModel.h"
#include "sar/RequestFields.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QSignalBlocker>
#include <QSpinBox>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sarsnap::app {

namespace {

const core::RequestField& fieldOfType(const char* path, std::initializer_list<core::FieldType> types)
{
    const core::RequestField& f = core::requestField(path);
    if (std::find(types.begin(), types.end(), f.type) == types.end())
        throw std::logic_error(std::string("no editor of this kind for ") + path + " (" + core::fieldTypeName(f.type) + ")");
    return f;
}

/// The editor's lowest value: the special value where it lies below the range.
double lowest(const core::RequestField& f) { return f.special ? std::min(f.min, *f.special) : f.min; }

QString unitSuffix(const core::RequestField& f)
{
    // Grey levels are what every SAR value is in: no suffix for them.
    return f.unit.empty() || f.unit == "grey levels" ? QString() : " " + QString::fromStdString(f.unit);
}

} // namespace

FieldEditors::FieldEditors(RequestModel* model, Commit commit) : model_(model), commit_(std::move(commit)) {}

QString FieldEditors::rangeTip(const core::RequestField& f)
{
    return QString::fromStdString(f.description) + "\n" +
           QStringLiteral("%1: %2").arg(QString::fromStdString(f.path), QString::fromStdString(core::describeRange(f)));
}

void FieldEditors::tag(QWidget* editor, const char* path)
{
    core::requestField(path); // a misspelt path fails here, at construction
    editor->setProperty("requestField", QString::fromLatin1(path));
}

void FieldEditors::bind(QWidget* editor, const core::RequestField& f)
{
    editor->setObjectName(QString::fromStdString(f.path));
    tag(editor, f.path.c_str());
    editor->setToolTip(rangeTip(f));
    bound_.push_back({editor, &f});
}

void FieldEditors::edit(const core::RequestField& f, double value) const
{
    core::SnapshotRequest c = model_->request();
    f.setNumber(c, value);
    commit_(c);
}

QDoubleSpinBox* FieldEditors::number(const char* path)
{
    const core::RequestField& f = fieldOfType(path, {core::FieldType::Number});
    auto* s = new QDoubleSpinBox;
    // One decimal more than the step shows, so a typed finer value is seen (and kept).
    s->setDecimals(std::clamp(static_cast<int>(std::ceil(-std::log10(f.step))) + 1, 1, 6));
    s->setSingleStep(f.step);
    s->setRange(lowest(f), f.max);
    s->setKeyboardTracking(false); // one re-run when the value is entered, not per keystroke
    s->setSuffix(unitSuffix(f));
    QObject::connect(s, &QDoubleSpinBox::valueChanged, s, [this, &f](double v) { edit(f, v); });
    bind(s, f);
    return s;
}

QSpinBox* FieldEditors::integer(const char* path)
{
    const core::RequestField& f = fieldOfType(path, {core::FieldType::Integer});
    auto* s = new QSpinBox;
    s->setRange(static_cast<int>(std::max(lowest(f), -2e9)), static_cast<int>(std::min(f.max, 2e9)));
    s->setKeyboardTracking(false);
    s->setSuffix(unitSuffix(f));
    QObject::connect(s, &QSpinBox::valueChanged, s, [this, &f](int v) { edit(f, v); });
    bind(s, f);
    return s;
}

QCheckBox* FieldEditors::check(const char* path, const QString& text)
{
    const core::RequestField& f = fieldOfType(path, {core::FieldType::Boolean});
    auto* b = new QCheckBox(text);
    QObject::connect(b, &QCheckBox::toggled, b, [this, &f](bool on) { edit(f, on ? 1.0 : 0.0); });
    bind(b, f);
    return b;
}

QComboBox* FieldEditors::choice(const char* path, const QStringList& labels)
{
    const core::RequestField& f = fieldOfType(path, {core::FieldType::Choice});
    if (static_cast<std::size_t>(labels.size()) != f.choices.size())
        throw std::logic_error(std::string("labels for ") + path + " must match its " + std::to_string(f.choices.size()) + " choices");
    auto* c = new QComboBox;
    for (int i = 0; i < labels.size(); ++i) c->addItem(labels[i], i);
    QObject::connect(c, &QComboBox::activated, c, [this, &f, c](int i) { edit(f, c->itemData(i).toInt()); });
    bind(c, f);
    return c;
}

void FieldEditors::sync() const
{
    const core::SnapshotRequest& r = model_->request();
    for (const Bound& b : bound_) {
        QSignalBlocker block(b.widget);
        const double v = b.field->number(r);
        if (auto* d = qobject_cast<QDoubleSpinBox*>(b.widget)) d->setValue(v);
        else if (auto* i = qobject_cast<QSpinBox*>(b.widget)) i->setValue(static_cast<int>(std::clamp(v, -2e9, 2e9)));
        else if (auto* c = qobject_cast<QCheckBox*>(b.widget)) c->setChecked(v != 0);
        else if (auto* c = qobject_cast<QComboBox*>(b.widget)) c->setCurrentIndex(c->findData(static_cast<int>(v)));
    }
}

} // namespace sarsnap::app
