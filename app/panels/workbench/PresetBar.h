#pragma once
// The workbench's presets (study/EffectPreset.h): a named set of the request's effect sections.
// The bar lists them (the built-ins read-only; files saved or loaded here are added for this
// session), applies one, loads and saves files, resets every section to the base preset (the one
// the request names, else "defaults"), and shows which preset the request came from, whether it
// has been edited since, and the hash of the effective parameters. Edits go through the
// workbench's commit; a refusal (a bad file, a built-in name) is reported through refused().
#include "FieldEditors.h"
#include "study/EffectPreset.h"

#include <QWidget>

#include <vector>

class QComboBox;
class QLabel;

namespace sarsnap::app {

class RequestModel;

class PresetBar : public QWidget {
    Q_OBJECT
public:
    PresetBar(RequestModel* model, FieldEditors::Commit commit, QWidget* parent = nullptr);

    // Each returns whether it was done (a refusal is reported through refused()).
    /// Applies the listed preset of that name to the request (its effect sections and name).
    bool applyPresetNamed(const QString& name);
    /// Saves the request's effect sections as preset `name` to `path` (refuses built-in names).
    bool savePresetAs(const QString& name, const QString& path);
    /// Loads a preset file, lists it and applies it.
    bool loadPresetFile(const QString& path);
    /// Every effect section back to the base preset's values.
    bool resetAllSections();

    /// The preset the request names (without " (edited)"), else "defaults".
    const core::EffectPreset& basePreset() const;
    /// `r` with its preset name as core::recordedPresetName() gives for the named preset.
    core::SnapshotRequest withRecordedPreset(core::SnapshotRequest r) const;
    /// "Preset: report 1989 (edited) · params 0123abcd...".
    QString presetLabel() const;
    const std::vector<core::EffectPreset>& presets() const { return presets_; }
    QComboBox* combo() const { return combo_; }

    /// The label follows the request.
    void sync();

signals:
    void refused(const QString& message);
    /// The request was changed directly, not by a commit (named after the preset just saved).
    void renamed();

private:
    void fillCombo();
    void list(const core::EffectPreset& p); ///< adds or replaces a preset that is not built in

    RequestModel* model_;
    FieldEditors::Commit commit_;
    std::vector<core::EffectPreset> presets_;
    QComboBox* combo_ = nullptr;
    QLabel* label_ = nullptr;
};

} // namespace sarsnap::app
