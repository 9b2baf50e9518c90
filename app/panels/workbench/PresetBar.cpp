#include "PresetBar.h"

#include "FileDialogs.h"
#include "RequestModel.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <algorithm>

namespace sarsnap::app {

PresetBar::PresetBar(RequestModel* model, FieldEditors::Commit commit, QWidget* parent)
    : QWidget(parent), model_(model), commit_(std::move(commit)), presets_(core::builtInPresets())
{
    auto* v = new QVBoxLayout(this);
    v->setContentsMargins(0, 0, 0, 0);
    auto* row = new QHBoxLayout;
    combo_ = new QComboBox;
    combo_->setObjectName("presetCombo");
    row->addWidget(combo_, 1);
    auto* apply = new QPushButton(tr("Apply"));
    apply->setObjectName("applyPreset");
    connect(apply, &QPushButton::clicked, this, [this] { applyPresetNamed(combo_->currentData().toString()); });
    row->addWidget(apply);
    v->addLayout(row);
    auto* files = new QHBoxLayout;
    auto* load = new QPushButton(tr("Load…"));
    connect(load, &QPushButton::clicked, this, [this] {
        const QString p = openFileDialog(this, FileKind::Session, tr("Load preset"), tr("Preset JSON (*.json)"));
        if (!p.isEmpty()) loadPresetFile(p);
    });
    auto* save = new QPushButton(tr("Save as…"));
    connect(save, &QPushButton::clicked, this, [this] {
        bool ok = false;
        const QString name = QInputDialog::getText(this, tr("Save preset"), tr("Preset name:"), QLineEdit::Normal, QString(), &ok);
        if (!ok || name.trimmed().isEmpty()) return;
        const QString p = saveFileDialog(this, FileKind::Session, tr("Save preset"), tr("Preset JSON (*.json)"));
        if (!p.isEmpty()) savePresetAs(name.trimmed(), p.endsWith(".json") ? p : p + ".json");
    });
    auto* resetAll = new QPushButton(tr("Reset all sections"));
    resetAll->setObjectName("resetAll");
    connect(resetAll, &QPushButton::clicked, this, &PresetBar::resetAllSections);
    files->addWidget(load);
    files->addWidget(save);
    files->addStretch(1);
    files->addWidget(resetAll);
    v->addLayout(files);
    label_ = new QLabel;
    label_->setObjectName("presetLabel");
    label_->setWordWrap(true);
    label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    v->addWidget(label_);
    fillCombo();
}

void PresetBar::fillCombo()
{
    QSignalBlocker b(combo_);
    const QString keep = combo_->currentText();
    combo_->clear();
    for (const core::EffectPreset& p : presets_)
        combo_->addItem(p.builtIn ? tr("%1 (built-in, read-only)").arg(QString::fromStdString(p.name)) : QString::fromStdString(p.name),
                        QString::fromStdString(p.name));
    const int i = combo_->findData(keep);
    if (i >= 0) combo_->setCurrentIndex(i);
}

void PresetBar::list(const core::EffectPreset& p)
{
    presets_.erase(
        std::remove_if(presets_.begin(), presets_.end(), [&](const core::EffectPreset& q) { return !q.builtIn && q.name == p.name; }),
        presets_.end());
    presets_.push_back(p);
    fillCombo();
    combo_->setCurrentIndex(combo_->findData(QString::fromStdString(p.name)));
}

const core::EffectPreset& PresetBar::basePreset() const
{
    const std::string name = core::presetBaseName(model_->request().preset);
    for (const core::EffectPreset& p : presets_)
        if (p.name == name) return p;
    return core::builtInPreset("defaults");
}

core::SnapshotRequest PresetBar::withRecordedPreset(core::SnapshotRequest r) const
{
    // The preset the request names follows its effect sections: "NAME (edited)" once they differ.
    if (!r.preset.empty()) {
        const std::string base = core::presetBaseName(r.preset);
        for (const core::EffectPreset& p : presets_)
            if (p.name == base) r.preset = core::recordedPresetName(p, r.params);
    }
    return r;
}

bool PresetBar::applyPresetNamed(const QString& name)
{
    for (const core::EffectPreset& p : presets_)
        if (QString::fromStdString(p.name) == name) {
            core::SnapshotRequest c = model_->request();
            core::applyPreset(p, c);
            return commit_(c);
        }
    emit refused(tr("no preset named %1").arg(name));
    return false;
}

bool PresetBar::savePresetAs(const QString& name, const QString& path)
{
    try {
        const core::EffectPreset p = core::presetFromRequest(model_->request(), name.toStdString());
        core::savePreset(p, path.toStdString());
        rememberFolder(FileKind::Session, path);
        list(p);
        // The request now names the preset it equals.
        core::SnapshotRequest c = model_->request();
        c.preset = p.name;
        model_->setRequest(c);
        emit renamed();
        return true;
    } catch (const std::exception& e) {
        emit refused(QString::fromStdString(e.what()));
        return false;
    }
}

bool PresetBar::loadPresetFile(const QString& path)
{
    try {
        const core::EffectPreset p = core::loadPreset(path.toStdString());
        rememberFolder(FileKind::Session, path);
        list(p);
        core::SnapshotRequest c = model_->request();
        core::applyPreset(p, c);
        return commit_(c);
    } catch (const std::exception& e) {
        emit refused(QString::fromStdString(e.what()));
        return false;
    }
}

bool PresetBar::resetAllSections()
{
    core::SnapshotRequest c = model_->request();
    core::resetAll(c.params, basePreset().params);
    return commit_(c);
}

QString PresetBar::presetLabel() const
{
    const core::SnapshotRequest& r = model_->request();
    const core::EffectPreset& base = basePreset();
    const bool edited = !core::parameterDifferences(base.params, r.params).empty();
    core::SnapshotParams q = r.params;
    if (const core::RadarModeTable* t = model_->modeTable()) {
        try {
            q = core::resolveNoise(r.params, core::modeOf(*t, r));
        } catch (const std::exception&) {
        }
    }
    const QString name = r.preset.empty() ? tr("no preset (based on %1)").arg(QString::fromStdString(base.name))
                                          : QString::fromStdString(core::presetBaseName(r.preset));
    return tr("Preset: %1%2 · params %3")
        .arg(name, edited ? tr(" (edited)") : QString())
        .arg(QString::fromStdString(core::effectiveParamsHash(q)));
}

void PresetBar::sync() { label_->setText(presetLabel()); }

} // namespace sarsnap::app
