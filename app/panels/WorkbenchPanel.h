#pragma once
// The experimenter's workbench: every effect parameter of the request tunable live,
// one section per stage (far shore, vertical-surface brightening, blur, incidence, noise by
// radar mode, shadow smoothing and fidelity, IR materials), beside a preview of the last
// snapshot with the touched pixels marked and the re-run timings.
//
// Every edit builds a candidate request and goes through the RequestModel (sim_core's request
// validation, the one table of ranges): an accepted edit emits edited() and the window re-runs
// the snapshot, where SnapshotPipeline's stage cache re-runs only the stages after the edited
// one; a refused edit shows the validation's own message (field, value, allowed range) in the
// panel, the editor goes back to the request's value and the last good image stays. The spin,
// check and combo boxes are FieldEditors bound by path to sim_core's field table, so they offer
// only values the core accepts; the free-text tables (kernels, TLU) are where a bad entry can be typed, and refused.
#include "FieldEditors.h"
#include "sar/Snapshot.h"
#include "study/EffectPreset.h"

#include <QString>
#include <QWidget>

#include <functional>
#include <memory>
#include <vector>

class QAbstractSpinBox;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QListWidget;
class QStackedWidget;
class QTableWidget;

namespace sarsnap::ui {
class CurveEditor;
class KernelEditor;
class LinkedViews;
class NoiseHistogram;
class PsfPreview;
class SquintDial;
} // namespace sarsnap::ui

namespace sarsnap::app {

class RequestModel;
class ThermalEditor;

class WorkbenchPanel : public QWidget {
    Q_OBJECT
public:
    explicit WorkbenchPanel(RequestModel* model, QWidget* parent = nullptr);

    /// The snapshot to preview (the window's current one); nullptr clears.
    void showSnapshot(std::shared_ptr<const core::Snapshot> snapshot);
    std::shared_ptr<const core::Snapshot> snapshot() const { return shown_; }

    /// Offers `candidate` (the request with one edit) to the model: applied (edited() follows)
    /// or refused with the validation's message shown in the panel; returns whether applied.
    bool commit(const core::SnapshotRequest& candidate);
    /// `r` with its preset name as core::recordedPresetName() gives for the named preset.
    core::SnapshotRequest withRecordedPreset(core::SnapshotRequest r) const;

    // Presets (study/EffectPreset.h): the built-ins are read-only; files saved or loaded here are
    // added to the list for this session. Each returns whether it was done (a refusal is shown).
    /// Applies the listed preset of that name to the request (its effect sections and name).
    bool applyPresetNamed(const QString& name);
    /// Saves the request's effect sections as preset `name` to `path` (refuses built-in names).
    bool savePresetAs(const QString& name, const QString& path);
    /// Loads a preset file, lists it and applies it.
    bool loadPresetFile(const QString& path);
    /// Puts the sections edited on page `page` back to the base preset's values (the preset the
    /// request names, else "defaults"); resetAllSections() every section.
    bool resetPage(int page);
    bool resetAllSections();
    /// The preset the request came from and whether it has been edited since, with the hash of
    /// the effective parameters ("report 1989 (edited) · params 0123abcd...").
    QString presetLabel() const;
    const std::vector<core::EffectPreset>& presets() const { return presets_; }
    QComboBox* presetCombo() const { return presetCombo_; }

    /// The last refusal shown (empty after an accepted edit).
    QString lastRefusal() const { return lastRefusal_; }

    // The editors, for tests and the window. Spin boxes and check boxes are also named after
    // their request field (objectName "params.farShore.pixels"), so findChild finds them.
    QStackedWidget* sections() const { return sections_; }
    QListWidget* sectionList() const { return sectionList_; }
    QLabel* messageLabel() const { return message_; }
    QLabel* timingsLabel() const { return timings_; }
    ui::LinkedViews* preview() const { return preview_; }
    ui::KernelEditor* largeKernel() const { return large_; }
    ui::KernelEditor* smallKernel() const { return small_; }
    ui::KernelEditor* smoothKernel() const { return smooth_; }
    ui::CurveEditor* tluEditor() const { return tlu_; }
    ui::PsfPreview* psfPreview() const { return psf_; }
    ui::SquintDial* squintDial() const { return dial_; }
    ui::NoiseHistogram* noiseHistogram() const { return noiseHist_; }
    QTableWidget* modeTable() const { return modes_; }
    QTableWidget* thermalTable() const;
    ThermalEditor* thermalEditor() const { return thermalEditor_; }
    QCheckBox* shoreOverlay() const { return shoreOverlay_; }
    QCheckBox* brightOverlay() const { return brightOverlay_; }
    QComboBox* fidelityCombo() const { return fidelity_; }
    QComboBox* sweepCombo() const { return sweep_; }
    QComboBox* waterSourceCombo() const { return waterSource_; }
    QSpinBox* seedSpin() const { return seed_; }
    QPushButton* modeValuesButton() const { return modeValues_; }
    /// The image the preview shows (the snapshot, touched pixels marked when asked).
    QImage previewImage() const;

signals:
    /// An edit was applied to the request: re-run (only the later stages run).
    void edited();
    void refused(const QString& message);

private:
    QWidget* buildPresets();
    QWidget* buildFarShore();
    QWidget* buildBrightening();
    QWidget* buildBlur();
    QWidget* buildIncidence();
    QWidget* buildNoise();
    QWidget* buildShadow();
    QWidget* buildThermal();
    void sync();           ///< the request -> every editor
    void updatePreview();
    void updateDerived();  ///< dial, PSF, factor labels from the request
    void refuse(const QString& message);

    RequestModel* model_;
    std::shared_ptr<const core::Snapshot> shown_;
    QString lastRefusal_;
    QStackedWidget* sections_ = nullptr;
    QListWidget* sectionList_ = nullptr;
    QLabel *message_ = nullptr, *timings_ = nullptr, *caption_ = nullptr;
    ui::LinkedViews* preview_ = nullptr;
    ui::KernelEditor *large_ = nullptr, *small_ = nullptr, *smooth_ = nullptr;
    ui::CurveEditor* tlu_ = nullptr;
    ui::PsfPreview* psf_ = nullptr;
    ui::SquintDial* dial_ = nullptr;
    ui::NoiseHistogram* noiseHist_ = nullptr;
    QTableWidget* modes_ = nullptr;
    ThermalEditor* thermalEditor_ = nullptr;
    QCheckBox *shoreOverlay_ = nullptr, *brightOverlay_ = nullptr;
    QComboBox *fidelity_ = nullptr, *sweep_ = nullptr, *waterSource_ = nullptr;
    QSpinBox* seed_ = nullptr;
    QPushButton* modeValues_ = nullptr;
    FieldEditors fields_; ///< the spin, check and combo boxes bound to one request field each
    std::vector<core::EffectPreset> presets_;
    std::vector<std::vector<core::EffectSection>> pageSections_; ///< per page, the sections it edits
    const core::EffectPreset& basePreset() const;
    void fillPresetCombo();
    QComboBox* presetCombo_ = nullptr;
    QLabel* presetLabel_ = nullptr;
    QPushButton* resetPage_ = nullptr;
    QLabel *shoreFactor_ = nullptr, *brightFactor_ = nullptr, *blurNow_ = nullptr;
};

} // namespace sarsnap::app
