#pragma once
// The experimenter's workbench: every effect parameter of the request tunable live,
// one page per stage (far shore, vertical-surface brightening, blur, incidence, noise by
// radar mode, shadow smoothing and fidelity, IR materials) after the presets, beside a preview
// of the last snapshot with the touched pixels marked and the re-run timings.
//
// The panel composes: a list of sections beside the stacked pages (panels/workbench/, one file
// per page over WorkbenchPage; the IR materials page is ThermalEditor), the preview, the
// timings and the message. Every edit on a page builds a candidate request and comes here,
// to commit(), which goes through the RequestModel (sim_core's request validation, the one
// table of ranges): an accepted edit emits edited() and the window re-runs the snapshot, where
// SnapshotPipeline's stage cache re-runs only the stages after the edited one; a refused edit
// shows the validation's own message (field, value, allowed range) in the panel, every page
// goes back to the request's values and the last good image stays. The spin, check and combo
// boxes are FieldEditors bound by path to sim_core's field table, so they offer only values
// the core accepts; the free-text tables (kernels, TLU, mode table) are where a bad entry can
// be typed, and refused.
#include "sar/Snapshot.h"
#include "study/EffectPreset.h"

#include <QImage>
#include <QString>
#include <QWidget>

#include <memory>
#include <vector>

class QCheckBox;
class QComboBox;
class QLabel;
class QListWidget;
class QPushButton;
class QSpinBox;
class QStackedWidget;
class QTableView;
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

class BlurPage;
class BrighteningPage;
class FarShorePage;
class IncidencePage;
class NoisePage;
class PresetBar;
class RadarModeTableModel;
class RequestModel;
class ShadowPage;
class ThermalEditor;
class WorkbenchPage;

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

    // Presets (the preset bar, workbench/PresetBar.h): the built-ins are read-only; files saved
    // or loaded here are added to the list for this session. Each returns whether it was done
    // (a refusal is shown).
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
    const std::vector<core::EffectPreset>& presets() const;
    QComboBox* presetCombo() const;

    /// The last refusal shown (empty after an accepted edit).
    QString lastRefusal() const { return lastRefusal_; }

    // The editors, for tests and the window. Spin boxes and check boxes are also named after
    // their request field (objectName "params.farShore.pixels"), so findChild finds them.
    QStackedWidget* sections() const { return sections_; }
    QListWidget* sectionList() const { return sectionList_; }
    QLabel* messageLabel() const { return message_; }
    QLabel* timingsLabel() const { return timings_; }
    ui::LinkedViews* preview() const { return preview_; }
    ui::KernelEditor* largeKernel() const;
    ui::KernelEditor* smallKernel() const;
    ui::KernelEditor* smoothKernel() const;
    ui::CurveEditor* tluEditor() const;
    ui::PsfPreview* psfPreview() const;
    ui::SquintDial* squintDial() const;
    ui::NoiseHistogram* noiseHistogram() const;
    /// The radar modes: the view (objectName "modeTable") and its model, whose setData is an edit.
    QTableView* modeTable() const;
    RadarModeTableModel* modeModel() const;
    QTableWidget* thermalTable() const;
    ThermalEditor* thermalEditor() const { return thermalEditor_; }
    QCheckBox* shoreOverlay() const;
    QCheckBox* brightOverlay() const;
    QComboBox* fidelityCombo() const;
    QComboBox* sweepCombo() const;
    QComboBox* waterSourceCombo() const;
    QSpinBox* seedSpin() const;
    QPushButton* modeValuesButton() const;
    /// The image the preview shows (the snapshot, touched pixels marked when asked).
    QImage previewImage() const;

signals:
    /// An edit was applied to the request: re-run (only the later stages run).
    void edited();
    void refused(const QString& message);

private:
    void sync(); ///< the request -> every page
    void updatePreview();
    void refuse(const QString& message);
    void clearMessage();

    RequestModel* model_;
    std::shared_ptr<const core::Snapshot> shown_;
    QString lastRefusal_;
    QStackedWidget* sections_ = nullptr;
    QListWidget* sectionList_ = nullptr;
    QLabel *message_ = nullptr, *timings_ = nullptr, *caption_ = nullptr;
    ui::LinkedViews* preview_ = nullptr;
    QPushButton* resetPage_ = nullptr;
    /// The pages in the order of the section list; the IR materials page (ThermalEditor) is last.
    std::vector<WorkbenchPage*> pages_;
    PresetBar* presetBar_ = nullptr;
    FarShorePage* farShore_ = nullptr;
    BrighteningPage* brightening_ = nullptr;
    BlurPage* blur_ = nullptr;
    IncidencePage* incidence_ = nullptr;
    NoisePage* noise_ = nullptr;
    ShadowPage* shadow_ = nullptr;
    ThermalEditor* thermalEditor_ = nullptr;
};

} // namespace sarsnap::app
