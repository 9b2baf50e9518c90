#include "WorkbenchPanel.h"

#include "LinkedViews.h"
#include "RequestModel.h"
#include "panels/ThermalEditor.h"
#include "panels/workbench/BlurPage.h"
#include "panels/workbench/BrighteningPage.h"
#include "panels/workbench/FarShorePage.h"
#include "panels/workbench/IncidencePage.h"
#include "panels/workbench/NoisePage.h"
#include "panels/workbench/PresetBar.h"
#include "panels/workbench/PresetsPage.h"
#include "panels/workbench/ShadowPage.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QStackedWidget>
#include <QStringList>
#include <QVBoxLayout>

#include <algorithm>

namespace sarsnap::app {

namespace {

QWidget* scrolled(QWidget* inner)
{
    auto* s = new QScrollArea;
    s->setWidget(inner);
    s->setWidgetResizable(true);
    s->setFrameShape(QFrame::NoFrame);
    return s;
}

} // namespace

WorkbenchPanel::WorkbenchPanel(RequestModel* model, QWidget* parent) : QWidget(parent), model_(model)
{
    auto* split = new QSplitter(Qt::Horizontal, this);
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(4, 4, 4, 4);
    outer->addWidget(split);

    auto* left = new QWidget(split);
    auto* lv = new QVBoxLayout(left);
    lv->setContentsMargins(0, 0, 0, 0);
    // A list of sections beside one page (a tab bar would not hold them all in the width).
    auto* pick = new QHBoxLayout;
    sectionList_ = new QListWidget(left);
    sectionList_->setObjectName("workbenchSectionList");
    sectionList_->setFixedWidth(120);
    sections_ = new QStackedWidget(left);
    sections_->setObjectName("workbenchSections");
    auto add = [this](QWidget* page, const QString& title) {
        sections_->addWidget(scrolled(page));
        sectionList_->addItem(title);
    };
    const WorkbenchPage::Commit commit = [this](const core::SnapshotRequest& c) { return this->commit(c); };
    auto* presets = new PresetsPage(model_, commit);
    presetBar_ = presets->bar();
    farShore_ = new FarShorePage(model_, commit);
    brightening_ = new BrighteningPage(model_, commit);
    blur_ = new BlurPage(model_, commit);
    incidence_ = new IncidencePage(model_, commit);
    noise_ = new NoisePage(model_, commit);
    shadow_ = new ShadowPage(model_, commit);
    const std::pair<WorkbenchPage*, QString> pages[] = {
        {presets, tr("Presets")},      {farShore_, tr("Far shore")}, {brightening_, tr("Brightening")},  {blur_, tr("Blur")},
        {incidence_, tr("Incidence")}, {noise_, tr("Noise")},        {shadow_, tr("Shadows, fidelity")},
    };
    for (const auto& [page, title] : pages) {
        add(page, title);
        pages_.push_back(page);
        connect(page, &WorkbenchPage::previewChanged, this, &WorkbenchPanel::updatePreview);
    }
    thermalEditor_ = new ThermalEditor(model_, commit);
    connect(thermalEditor_, &ThermalEditor::previewUpdated, this, &WorkbenchPanel::updatePreview);
    add(thermalEditor_, tr("IR materials"));
    connect(presetBar_, &PresetBar::refused, this, &WorkbenchPanel::refuse);
    connect(presetBar_, &PresetBar::renamed, this, &WorkbenchPanel::clearMessage);

    connect(sectionList_, &QListWidget::currentRowChanged, sections_, &QStackedWidget::setCurrentIndex);
    connect(sections_, &QStackedWidget::currentChanged, this, &WorkbenchPanel::updatePreview);
    connect(sections_, &QStackedWidget::currentChanged, sectionList_, [this](int i) { sectionList_->setCurrentRow(i); });
    sectionList_->setCurrentRow(0);
    auto* listCol = new QVBoxLayout;
    listCol->addWidget(sectionList_, 1);
    resetPage_ = new QPushButton(tr("Reset section"), left);
    resetPage_->setObjectName("resetSection");
    resetPage_->setToolTip(tr("This section's parameters back to the base preset's values"));
    connect(resetPage_, &QPushButton::clicked, this, [this] { resetPage(sections_->currentIndex()); });
    connect(sections_, &QStackedWidget::currentChanged, this, [this](int i) {
        resetPage_->setEnabled(i >= 0 && i < static_cast<int>(pages_.size()) && !pages_[static_cast<std::size_t>(i)]->sections().empty());
    });
    resetPage_->setEnabled(false);
    listCol->addWidget(resetPage_);
    pick->addLayout(listCol);
    pick->addWidget(sections_, 1);
    lv->addLayout(pick, 1);
    message_ = new QLabel(left);
    message_->setObjectName("workbenchMessage");
    message_->setWordWrap(true);
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    message_->setStyleSheet("QLabel { color: #f0a090; }");
    message_->hide();
    lv->addWidget(message_);

    auto* right = new QWidget(split);
    auto* rv = new QVBoxLayout(right);
    rv->setContentsMargins(0, 0, 0, 0);
    caption_ = new QLabel(tr("No snapshot yet: request one (F5); every edit here re-runs it."), right);
    caption_->setWordWrap(true);
    rv->addWidget(caption_);
    preview_ = new ui::LinkedViews(right);
    preview_->setMode(ui::LinkedViews::Mode::Single);
    rv->addWidget(preview_, 1);
    timings_ = new QLabel(right);
    timings_->setWordWrap(true);
    timings_->setObjectName("workbenchTimings");
    rv->addWidget(timings_);
    split->addWidget(left);
    split->addWidget(right);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);
    split->setChildrenCollapsible(false);
    split->setSizes({620, 420});

    connect(model_, &RequestModel::changed, this, &WorkbenchPanel::sync);
    sync();
}

// ---- the pages' editors, for tests and the window

const std::vector<core::EffectPreset>& WorkbenchPanel::presets() const { return presetBar_->presets(); }
QComboBox* WorkbenchPanel::presetCombo() const { return presetBar_->combo(); }
ui::KernelEditor* WorkbenchPanel::largeKernel() const { return blur_->largeKernel(); }
ui::KernelEditor* WorkbenchPanel::smallKernel() const { return blur_->smallKernel(); }
ui::KernelEditor* WorkbenchPanel::smoothKernel() const { return shadow_->smoothKernel(); }
ui::CurveEditor* WorkbenchPanel::tluEditor() const { return incidence_->tluEditor(); }
ui::PsfPreview* WorkbenchPanel::psfPreview() const { return blur_->psfPreview(); }
ui::SquintDial* WorkbenchPanel::squintDial() const { return blur_->squintDial(); }
ui::NoiseHistogram* WorkbenchPanel::noiseHistogram() const { return noise_->noiseHistogram(); }
QTableView* WorkbenchPanel::modeTable() const { return noise_->modeView(); }
RadarModeTableModel* WorkbenchPanel::modeModel() const { return noise_->modeModel(); }
QTableWidget* WorkbenchPanel::thermalTable() const { return thermalEditor_->table(); }
QCheckBox* WorkbenchPanel::shoreOverlay() const { return farShore_->overlay(); }
QCheckBox* WorkbenchPanel::brightOverlay() const { return brightening_->overlay(); }
QComboBox* WorkbenchPanel::fidelityCombo() const { return shadow_->fidelityCombo(); }
QComboBox* WorkbenchPanel::sweepCombo() const { return shadow_->sweepCombo(); }
QComboBox* WorkbenchPanel::waterSourceCombo() const { return farShore_->waterSourceCombo(); }
QSpinBox* WorkbenchPanel::seedSpin() const { return noise_->seedSpin(); }
QPushButton* WorkbenchPanel::modeValuesButton() const { return noise_->modeValuesButton(); }

// ---- presets

core::SnapshotRequest WorkbenchPanel::withRecordedPreset(core::SnapshotRequest r) const
{
    return presetBar_->withRecordedPreset(std::move(r));
}
bool WorkbenchPanel::applyPresetNamed(const QString& name) { return presetBar_->applyPresetNamed(name); }
bool WorkbenchPanel::savePresetAs(const QString& name, const QString& path) { return presetBar_->savePresetAs(name, path); }
bool WorkbenchPanel::loadPresetFile(const QString& path) { return presetBar_->loadPresetFile(path); }
bool WorkbenchPanel::resetAllSections() { return presetBar_->resetAllSections(); }
QString WorkbenchPanel::presetLabel() const { return presetBar_->presetLabel(); }

bool WorkbenchPanel::resetPage(int page)
{
    if (page < 0 || page >= static_cast<int>(pages_.size())) return false;
    const std::vector<core::EffectSection>& sections = pages_[static_cast<std::size_t>(page)]->sections();
    if (sections.empty()) return false;
    core::SnapshotRequest c = model_->request();
    for (core::EffectSection s : sections) core::resetSection(c.params, s, presetBar_->basePreset().params);
    return commit(c);
}

// ---- model <-> pages

bool WorkbenchPanel::commit(const core::SnapshotRequest& edit)
{
    const core::SnapshotRequest candidate = withRecordedPreset(edit);
    // The problems this edit adds, in the validation's own words (the model applies the same
    // rule: a change may not add a problem).
    const std::vector<std::string> before = model_->problems(model_->request());
    QStringList added;
    for (const std::string& p : model_->problems(candidate))
        if (std::find(before.begin(), before.end(), p) == before.end()) added << QString::fromStdString(p);
    if (!added.isEmpty()) {
        refuse(added.join('\n'));
        sync(); // the editor goes back to the request's value
        return false;
    }
    if (core::requestToJson(candidate) == core::requestToJson(model_->request())) return true;
    if (!model_->setRequest(candidate)) return false;
    clearMessage();
    emit edited();
    return true;
}

void WorkbenchPanel::refuse(const QString& message)
{
    lastRefusal_ = message;
    message_->setText(tr("Not applied (the last good image stays): %1").arg(message));
    message_->show();
    emit refused(message);
}

void WorkbenchPanel::clearMessage()
{
    lastRefusal_.clear();
    message_->hide();
}

void WorkbenchPanel::sync()
{
    // Edits made elsewhere (the SAR view's noise, a recalled history entry) update the preset
    // name too; setRequest calls sync again, which then finds nothing to change.
    if (const core::SnapshotRequest r = withRecordedPreset(model_->request()); r.preset != model_->request().preset) {
        model_->setRequest(r);
        return;
    }
    thermalEditor_->sync();
    for (WorkbenchPage* p : pages_) p->sync();
}

// ---- preview

void WorkbenchPanel::showSnapshot(std::shared_ptr<const core::Snapshot> snapshot)
{
    shown_ = std::move(snapshot);
    thermalEditor_->showSnapshot(shown_);
    for (WorkbenchPage* p : pages_) p->showSnapshot(shown_);
    if (!shown_) {
        preview_->setImages({}, {});
        timings_->clear();
        return;
    }
    QStringList ran, reused;
    for (const core::StageTiming& t : shown_->timings) {
        if (t.stage == "brightening" || t.stage == "farShore") continue; // inside incidence
        if (t.cached) reused << QString::fromStdString(t.stage);
        else ran << tr("%1 %2 ms").arg(QString::fromStdString(t.stage)).arg(t.ms, 0, 'f', 1);
    }
    timings_->setText(tr("Re-ran: %1. Reused: %2. Total %3 ms.")
                          .arg(ran.isEmpty() ? tr("nothing") : ran.join(", "), reused.isEmpty() ? tr("nothing") : reused.join(", "))
                          .arg(shown_->totalMs, 0, 'f', 1));
    const auto& q = shown_->request;
    caption_->setText(tr("Preset %6 · params %7\nMode %1, seed %2, %3 px, blur kernel %4, sigma %5")
                          .arg(QString::fromStdString(q.mode))
                          .arg(q.seed)
                          .arg(q.patch.grid)
                          .arg(QString::fromLatin1(core::blurName(shown_->blur)))
                          .arg(shown_->sigma)
                          .arg(q.preset.empty() ? tr("none") : QString::fromStdString(q.preset))
                          .arg(QString::fromStdString(core::snapshotParamsHash(*shown_))));
    updatePreview();
}

QImage WorkbenchPanel::previewImage() const
{
    if (!shown_ || shown_->image.empty()) return {};
    const cv::Mat& im = shown_->image;
    QImage out(im.cols, im.rows, QImage::Format_RGB32);
    const bool shore = shoreOverlay()->isChecked() && shown_->incidence && !shown_->incidence->shoreMask.empty();
    const bool bright = brightOverlay()->isChecked() && shown_->incidence && !shown_->incidence->brightMask.empty();
    for (int r = 0; r < im.rows; ++r) {
        const std::uint8_t* g = im.ptr<std::uint8_t>(r);
        const std::uint8_t* sm = shore ? shown_->incidence->shoreMask.ptr<std::uint8_t>(r) : nullptr;
        const std::uint8_t* bm = bright ? shown_->incidence->brightMask.ptr<std::uint8_t>(r) : nullptr;
        auto* o = reinterpret_cast<QRgb*>(out.scanLine(r));
        for (int c = 0; c < im.cols; ++c) {
            const int v = g[c];
            // Marked pixels keep their brightness in one channel pair, so the image stays readable.
            if (sm && sm[c]) o[c] = qRgb(v / 3, std::max(v, 140), std::max(v, 200));
            else if (bm && bm[c]) o[c] = qRgb(std::max(v, 200), v / 3, std::max(v, 200));
            else o[c] = qRgb(v, v, v);
        }
    }
    return out;
}

void WorkbenchPanel::updatePreview()
{
    if (!shown_) return;
    // On the IR materials page the preview is the IR view the edits act on.
    if (thermalEditor_ && thermalEditor_->isVisible() && !thermalEditor_->preview().isNull()) {
        preview_->setImages({thermalEditor_->preview()}, {tr("IR (white hot, automatic gain)")});
        return;
    }
    preview_->setImages({previewImage()}, {tr("current")});
}

} // namespace sarsnap::app
