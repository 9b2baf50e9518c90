#include "WorkbenchPanel.h"

#include "panels/ThermalEditor.h"

#include "base/Resources.h"
#include "CurveEditor.h"
#include "KernelEditor.h"
#include "LinkedViews.h"
#include "NoiseHistogram.h"
#include "PsfPreview.h"
#include "FieldEditors.h"
#include "FileDialogs.h"
#include "RequestModel.h"
#include "panels/SweepDialog.h"
#include "sar/RequestValidation.h"
#include "SquintDial.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLineEdit>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QSplitter>
#include <QStackedWidget>
#include <QListWidget>
#include <QStringList>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

namespace sarsnap::app {

namespace {

using core::SnapshotRequest;

QString rangeTip(const char* field)
{
    return WorkbenchPanel::tr("%1: %2").arg(QString::fromLatin1(field), QString::fromStdString(core::describeRange(core::requestField(field))));
}

QWidget* scrolled(QWidget* inner)
{
    auto* s = new QScrollArea;
    s->setWidget(inner);
    s->setWidgetResizable(true);
    s->setFrameShape(QFrame::NoFrame);
    return s;
}

QLabel* note(const QString& text)
{
    auto* l = new QLabel(text);
    l->setWordWrap(true);
    return l;
}

/// Separable Gaussian, rows x cols, sigmas in pixels, sum 1.
void gaussian(int rows, int cols, double sr, double sc, std::vector<double>& w)
{
    w.assign(static_cast<std::size_t>(rows) * cols, 0.0);
    double sum = 0;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const double y = r - (rows - 1) / 2.0, x = c - (cols - 1) / 2.0;
            const double v = std::exp(-0.5 * (y * y / (sr * sr) + x * x / (sc * sc)));
            w[static_cast<std::size_t>(r) * cols + c] = v;
            sum += v;
        }
    for (double& v : w) v /= sum;
}

std::vector<ui::KernelEditor::Preset> blurPresets()
{
    using P = ui::KernelEditor::Preset;
    return {
        P{WorkbenchPanel::tr("report 1 × 4 (squint 15..60°)"), [](int& r, int& c, std::vector<double>& w) { r = 1; c = 4; w.assign(4, 0.25); }},
        P{WorkbenchPanel::tr("report 4 × 8 (squint below 15°)"), [](int& r, int& c, std::vector<double>& w) { r = 4; c = 8; w.assign(32, 1.0 / 32); }},
        P{WorkbenchPanel::tr("Gaussian 5 × 9 (σ 1 × 2 px)"), [](int& r, int& c, std::vector<double>& w) { r = 5; c = 9; gaussian(5, 9, 1.0, 2.0, w); }},
        P{WorkbenchPanel::tr("Gaussian azimuth 1 × 7 (σ 1.5 px)"), [](int& r, int& c, std::vector<double>& w) { r = 1; c = 7; gaussian(1, 7, 1, 1.5, w); }},
        P{WorkbenchPanel::tr("sinc-like azimuth 1 × 9 (Hann-windowed, main lobe 4 px)"),
          [](int& r, int& c, std::vector<double>& w) {
              // An azimuth-compressed point target: sinc(x / 2) under a Hann window, side lobes negative.
              r = 1;
              c = 9;
              w.assign(9, 0.0);
              double sum = 0;
              for (int i = 0; i < 9; ++i) {
                  const double x = (i - 4) / 2.0;
                  // Exact zeros at the sinc's zero crossings (sin(k pi) is 1e-16, not 0).
                  const double sinc = x == 0 ? 1.0 : (std::fmod(x, 1.0) == 0 ? 0.0 : std::sin(std::numbers::pi * x) / (std::numbers::pi * x));
                  const double hann = 0.5 + 0.5 * std::cos(std::numbers::pi * (i - 4) / 5.0);
                  w[static_cast<std::size_t>(i)] = sinc * hann;
                  sum += w[static_cast<std::size_t>(i)];
              }
              for (double& v : w) v /= sum;
          }},
        P{WorkbenchPanel::tr("none (1 × 1)"), [](int& r, int& c, std::vector<double>& w) { r = 1; c = 1; w = {1.0}; }},
    };
}

std::vector<ui::KernelEditor::Preset> smoothPresets()
{
    using P = ui::KernelEditor::Preset;
    return {
        P{WorkbenchPanel::tr("report 3 × 3 box"), [](int& r, int& c, std::vector<double>& w) { r = 3; c = 3; w.assign(9, 1.0 / 9); }},
        P{WorkbenchPanel::tr("Gaussian 5 × 5 (σ 1 px)"), [](int& r, int& c, std::vector<double>& w) { r = 5; c = 5; gaussian(5, 5, 1, 1, w); }},
        P{WorkbenchPanel::tr("none (1 × 1: hard shadow edges)"), [](int& r, int& c, std::vector<double>& w) { r = 1; c = 1; w = {1.0}; }},
    };
}

} // namespace

WorkbenchPanel::WorkbenchPanel(RequestModel* model, QWidget* parent)
    : QWidget(parent), model_(model), fields_(model, [this](const SnapshotRequest& c) { return commit(c); })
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
    using S = core::EffectSection;
    presets_ = core::builtInPresets();
    add(buildPresets(), tr("Presets"));
    pageSections_.push_back({});
    add(buildFarShore(), tr("Far shore"));
    pageSections_.push_back({S::FarShore});
    add(buildBrightening(), tr("Brightening"));
    pageSections_.push_back({S::Brightening});
    add(buildBlur(), tr("Blur"));
    pageSections_.push_back({S::Blur});
    add(buildIncidence(), tr("Incidence"));
    pageSections_.push_back({S::Incidence});
    add(buildNoise(), tr("Noise"));
    pageSections_.push_back({S::Noise});
    add(buildShadow(), tr("Shadows, fidelity"));
    pageSections_.push_back({S::Shadow, S::PlanView});
    add(buildThermal(), tr("IR materials"));
    pageSections_.push_back({});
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
    connect(sections_, &QStackedWidget::currentChanged, this,
            [this](int i) { resetPage_->setEnabled(i >= 0 && i < static_cast<int>(pageSections_.size()) && !pageSections_[i].empty()); });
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

// ---- sections

QWidget* WorkbenchPanel::buildPresets()
{
    auto* w = new QWidget;
    auto* v = new QVBoxLayout(w);
    v->addWidget(note(tr("A preset is a named set of the request's effect sections (plan view, shadows, incidence, brightening, "
                         "far shore, blur, noise) as a JSON file. The built-in presets are read-only.")));
    auto* row = new QHBoxLayout;
    presetCombo_ = new QComboBox;
    presetCombo_->setObjectName("presetCombo");
    row->addWidget(presetCombo_, 1);
    auto* apply = new QPushButton(tr("Apply"));
    apply->setObjectName("applyPreset");
    connect(apply, &QPushButton::clicked, this, [this] { applyPresetNamed(presetCombo_->currentData().toString()); });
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
    connect(resetAll, &QPushButton::clicked, this, &WorkbenchPanel::resetAllSections);
    files->addWidget(load);
    files->addWidget(save);
    files->addStretch(1);
    files->addWidget(resetAll);
    v->addLayout(files);
    presetLabel_ = new QLabel;
    presetLabel_->setObjectName("presetLabel");
    presetLabel_->setWordWrap(true);
    presetLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    v->addWidget(presetLabel_);
    v->addWidget(note(tr("The preset's name and the hash of the effective parameters (noise resolved for the mode) are stored with "
                         "each snapshot (its JSON summary) and shown in the history's variant list; equal hashes mean equal "
                         "simulation parameters. A session saved with File > Save session reproduces the image byte for byte "
                         "with sarsnap-cli snapshot --params FILE.")));
    auto* sweep = new QPushButton(tr("Parameter sweep…"));
    sweep->setObjectName("sweepButton");
    connect(sweep, &QPushButton::clicked, this, [this] {
        auto* d = new SweepDialog(model_, this);
        d->setAttribute(Qt::WA_DeleteOnClose);
        d->show();
    });
    v->addWidget(sweep, 0, Qt::AlignLeft);
    v->addStretch(1);
    fillPresetCombo();
    return w;
}

void WorkbenchPanel::fillPresetCombo()
{
    QSignalBlocker b(presetCombo_);
    const QString keep = presetCombo_->currentText();
    presetCombo_->clear();
    for (const core::EffectPreset& p : presets_)
        presetCombo_->addItem(p.builtIn ? tr("%1 (built-in, read-only)").arg(QString::fromStdString(p.name)) : QString::fromStdString(p.name),
                              QString::fromStdString(p.name));
    const int i = presetCombo_->findData(keep);
    if (i >= 0) presetCombo_->setCurrentIndex(i);
}

const core::EffectPreset& WorkbenchPanel::basePreset() const
{
    const std::string name = core::presetBaseName(model_->request().preset);
    for (const core::EffectPreset& p : presets_)
        if (p.name == name) return p;
    return core::builtInPreset("defaults");
}

bool WorkbenchPanel::applyPresetNamed(const QString& name)
{
    for (const core::EffectPreset& p : presets_)
        if (QString::fromStdString(p.name) == name) {
            SnapshotRequest c = model_->request();
            core::applyPreset(p, c);
            return commit(c);
        }
    refuse(tr("no preset named %1").arg(name));
    return false;
}

bool WorkbenchPanel::savePresetAs(const QString& name, const QString& path)
{
    try {
        core::EffectPreset p = core::presetFromRequest(model_->request(), name.toStdString());
        core::savePreset(p, path.toStdString());
        rememberFolder(FileKind::Session, path);
        presets_.erase(std::remove_if(presets_.begin(), presets_.end(), [&](const core::EffectPreset& q) { return !q.builtIn && q.name == p.name; }),
                       presets_.end());
        presets_.push_back(p);
        fillPresetCombo();
        presetCombo_->setCurrentIndex(presetCombo_->findData(name));
        // The request now names the preset it equals.
        SnapshotRequest c = model_->request();
        c.preset = p.name;
        model_->setRequest(c);
        message_->hide();
        lastRefusal_.clear();
        return true;
    } catch (const std::exception& e) {
        refuse(QString::fromStdString(e.what()));
        return false;
    }
}

bool WorkbenchPanel::loadPresetFile(const QString& path)
{
    try {
        const core::EffectPreset p = core::loadPreset(path.toStdString());
        rememberFolder(FileKind::Session, path);
        presets_.erase(std::remove_if(presets_.begin(), presets_.end(), [&](const core::EffectPreset& q) { return !q.builtIn && q.name == p.name; }),
                       presets_.end());
        presets_.push_back(p);
        fillPresetCombo();
        presetCombo_->setCurrentIndex(presetCombo_->findData(QString::fromStdString(p.name)));
        SnapshotRequest c = model_->request();
        core::applyPreset(p, c);
        return commit(c);
    } catch (const std::exception& e) {
        refuse(QString::fromStdString(e.what()));
        return false;
    }
}

bool WorkbenchPanel::resetPage(int page)
{
    if (page < 0 || page >= static_cast<int>(pageSections_.size()) || pageSections_[page].empty()) return false;
    SnapshotRequest c = model_->request();
    for (core::EffectSection s : pageSections_[page]) core::resetSection(c.params, s, basePreset().params);
    return commit(c);
}

bool WorkbenchPanel::resetAllSections()
{
    SnapshotRequest c = model_->request();
    core::resetAll(c.params, basePreset().params);
    return commit(c);
}

QString WorkbenchPanel::presetLabel() const
{
    const SnapshotRequest& r = model_->request();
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

QWidget* WorkbenchPanel::buildFarShore()
{
    auto* w = new QWidget;
    auto* f = new QFormLayout(w);
    f->addRow(fields_.check("params.farShore.enabled", tr("Enhance land behind water-to-land transitions")));
    auto* shift = fields_.integer("params.farShore.shift");
    shoreFactor_ = new QLabel;
    auto* row = new QHBoxLayout;
    row->addWidget(new QLabel(tr("2^")));
    row->addWidget(shift);
    row->addWidget(shoreFactor_, 1);
    f->addRow(tr("Factor"), row);
    f->addRow(tr("Pixels behind the transition"),
              fields_.integer("params.farShore.pixels"));
    waterSource_ = fields_.choice("params.farShore.waterSource", {tr("water flag or reflectivity test"), tr("water flag only (features, sea rule)"),
                                                                  tr("pre-shadow reflectivity only (the report's test)")});
    f->addRow(tr("Water source"), waterSource_);
    f->addRow(tr("Water threshold (pre-shadow reflectivity)"),
              fields_.integer("params.farShore.waterThreshold"));
    shoreOverlay_ = new QCheckBox(tr("Mark the pixels it touched (cyan)"));
    shoreOverlay_->setObjectName("shoreOverlay");
    shoreOverlay_->setChecked(true);
    connect(shoreOverlay_, &QCheckBox::toggled, this, &WorkbenchPanel::updatePreview);
    f->addRow(shoreOverlay_);
    f->addRow(note(tr("Water is, by the source chosen, where the plan view's water flag is set (water features, the sea rule) "
                      "and/or where the pre-shadow reflectivity is at most the threshold (the report's 0..3: dark land such as "
                      "asphalt counts too); the land pixels behind a transition, away from the radar, are multiplied by the factor "
                      "and limited to 255.")));
    return w;
}

QWidget* WorkbenchPanel::buildBrightening()
{
    auto* w = new QWidget;
    auto* f = new QFormLayout(w);
    f->addRow(fields_.check("params.brightening.enabled", tr("Brighten beyond the leading edges of features")));
    f->addRow(tr("Height step"), fields_.number("params.brightening.stepM"));
    f->addRow(tr("Pixels"), fields_.integer("params.brightening.pixels"));
    auto* shift = fields_.integer("params.brightening.shift");
    brightFactor_ = new QLabel;
    auto* row = new QHBoxLayout;
    row->addWidget(new QLabel(tr("2^")));
    row->addWidget(shift);
    row->addWidget(brightFactor_, 1);
    f->addRow(tr("Factor"), row);
    brightOverlay_ = new QCheckBox(tr("Mark the pixels it touched (magenta)"));
    brightOverlay_->setObjectName("brightOverlay");
    brightOverlay_->setChecked(true);
    connect(brightOverlay_, &QCheckBox::toggled, this, &WorkbenchPanel::updatePreview);
    f->addRow(brightOverlay_);
    f->addRow(note(tr("A rise of the feature height of at least the step, seen from the radar, is a leading edge (a wall facing the "
                      "radar); the pixels beyond it are multiplied by the factor and limited to 255.")));
    return w;
}

QWidget* WorkbenchPanel::buildBlur()
{
    auto* w = new QWidget;
    auto* v = new QVBoxLayout(w);
    auto* f = new QFormLayout;
    f->addRow(tr("Large kernel below squint"),
              fields_.number("params.blur.narrowBelowDeg"));
    f->addRow(tr("No blur above squint"),
              fields_.number("params.blur.noneAboveDeg"));
    v->addLayout(f);
    auto* dialRow = new QHBoxLayout;
    dial_ = new ui::SquintDial;
    psf_ = new ui::PsfPreview;
    dialRow->addWidget(dial_, 2);
    dialRow->addWidget(psf_, 3);
    v->addLayout(dialRow);
    blurNow_ = new QLabel;
    blurNow_->setWordWrap(true);
    v->addWidget(blurNow_);
    const core::RequestField& lr = core::requestField("params.blur.largeRows");
    const core::RequestField& lc = core::requestField("params.blur.largeCols");
    v->addWidget(note(tr("<b>Large kernel</b> (squint below the first threshold; report 4 × 8)")));
    large_ = new ui::KernelEditor;
    large_->setObjectName("params.blur.largeKernel");
    large_->setSizeLimits(static_cast<int>(lr.max), static_cast<int>(lc.max));
    large_->setPresets(blurPresets());
    v->addWidget(large_);
    v->addSpacing(6);
    v->addWidget(note(tr("<b>Small kernel</b> (squint between the thresholds; report 1 × 4)")));
    const core::RequestField& sr = core::requestField("params.blur.smallRows");
    const core::RequestField& sc = core::requestField("params.blur.smallCols");
    small_ = new ui::KernelEditor;
    small_->setObjectName("params.blur.smallKernel");
    small_->setSizeLimits(static_cast<int>(sr.max), static_cast<int>(sc.max));
    small_->setPresets(blurPresets());
    v->addWidget(small_);
    v->addStretch(1);
    connect(large_, &ui::KernelEditor::kernelEdited, this, [this](int r, int c, const std::vector<double>& k) {
        SnapshotRequest q = model_->request();
        q.params.blur.largeRows = r;
        q.params.blur.largeCols = c;
        q.params.blur.largeKernel = k;
        commit(q);
    });
    connect(small_, &ui::KernelEditor::kernelEdited, this, [this](int r, int c, const std::vector<double>& k) {
        SnapshotRequest q = model_->request();
        q.params.blur.smallRows = r;
        q.params.blur.smallCols = c;
        q.params.blur.smallKernel = k;
        commit(q);
    });
    return w;
}

QWidget* WorkbenchPanel::buildIncidence()
{
    auto* w = new QWidget;
    auto* v = new QVBoxLayout(w);
    auto* f = new QFormLayout;
    f->addRow(tr("k1 (ambient)"), fields_.number("params.incidence.k1"));
    f->addRow(tr("k2 (multiplicative)"),
              fields_.number("params.incidence.k2"));
    f->addRow(fields_.check("params.incidence.collimated", tr("Collimated illumination (one direction for the patch, as gdaldem)")));
    v->addLayout(f);
    v->addWidget(note(tr("Ro = Ri (k1 + TLU(k2 I.N)); I.N is the cosine of the angle between the surface normal and the direction "
                         "to the antenna (on flat ground the sine of the grazing angle).")));
    tlu_ = new ui::CurveEditor;
    tlu_->setObjectName("params.incidence.tlu");
    tlu_->setMinimumHeight(420);
    v->addWidget(tlu_, 1);
    connect(tlu_, &ui::CurveEditor::curveEdited, this, [this](const std::vector<double>& t) {
        SnapshotRequest q = model_->request();
        q.params.incidence.tlu = t;
        commit(q);
    });
    return w;
}

QWidget* WorkbenchPanel::buildNoise()
{
    auto* w = new QWidget;
    auto* v = new QVBoxLayout(w);
    v->addWidget(note(tr("Rayleigh speckle by radar mode. Pick a mode by its row. Every row's sigma and threshold can be edited: "
                         "the current mode's become the request's own noise values (%1 and %2); another row's become the request's "
                         "copy of the mode table (radarModes, bold), used when that mode is chosen and saved with the session.")
                          .arg(rangeTip("params.noise.sigma"), rangeTip("params.noise.threshold"))));
    modes_ = new QTableWidget(0, 4);
    modes_->setObjectName("modeTable");
    modes_->setHorizontalHeaderLabels({tr("mode"), tr("sigma"), tr("threshold"), tr("description")});
    modes_->horizontalHeader()->setStretchLastSection(true);
    modes_->verticalHeader()->setVisible(false);
    modes_->setSelectionBehavior(QAbstractItemView::SelectRows);
    modes_->setSelectionMode(QAbstractItemView::SingleSelection);
    modes_->setMinimumHeight(150);
    v->addWidget(modes_);
    connect(modes_, &QTableWidget::cellClicked, this, [this](int row, int) {
        const QString name = modes_->item(row, 0)->text();
        if (name.toStdString() == model_->request().mode) return;
        SnapshotRequest c = model_->request();
        c.mode = name.toStdString();
        commit(c);
    });
    connect(modes_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
        if (item->column() != 1 && item->column() != 2) return;
        SnapshotRequest c = model_->request();
        const double x = ui::KernelEditor::parseWeight(item->text());
        const std::string name = modes_->item(item->row(), 0)->text().toStdString();
        if (name == c.mode) {
            (item->column() == 1 ? c.params.noise.sigma : c.params.noise.threshold) = x;
        } else {
            // Another mode's row: the request's copy of the table (radarModes), used once that
            // mode is chosen; back to the file's values, the entry goes.
            core::RadarModeValues v;
            const core::RadarModeTable* t = model_->modeTable();
            if (!t || !t->modes().count(name)) return;
            const core::RadarMode file = t->mode(name);
            v.sigma = c.radarModes.count(name) ? c.radarModes[name].sigma : file.sigma;
            v.threshold = c.radarModes.count(name) ? c.radarModes[name].threshold : file.threshold;
            // The default threshold is shown for "the mode has none".
            const double thr = item->column() == 2 && x == core::kDefaultNoiseThreshold && file.threshold < 0 ? -1.0 : x;
            (item->column() == 1 ? v.sigma : v.threshold) = item->column() == 1 ? x : thr;
            if (v.sigma == file.sigma && v.threshold == file.threshold) c.radarModes.erase(name);
            else c.radarModes[name] = v;
        }
        commit(c);
    });
    auto* row = new QHBoxLayout;
    modeValues_ = new QPushButton(tr("Use the mode's values"));
    modeValues_->setToolTip(tr("Sigma and threshold back to the radar mode's (-1 in the request)"));
    connect(modeValues_, &QPushButton::clicked, this, [this] {
        SnapshotRequest c = model_->request();
        c.params.noise.sigma = -1;
        c.params.noise.threshold = -1;
        commit(c);
    });
    row->addWidget(modeValues_);
    auto* tableValues = new QPushButton(tr("Reset the other modes"));
    tableValues->setObjectName("resetRadarModes");
    tableValues->setToolTip(tr("The other rows back to the radar-mode file's values (no radarModes in the request)"));
    connect(tableValues, &QPushButton::clicked, this, [this] {
        SnapshotRequest c = model_->request();
        c.radarModes.clear();
        commit(c);
    });
    row->addWidget(tableValues);
    row->addStretch(1);
    row->addWidget(new QLabel(tr("Seed")));
    seed_ = new QSpinBox;
    seed_->setObjectName("seed");
    seed_->setRange(0, std::numeric_limits<int>::max());
    seed_->setKeyboardTracking(false);
    connect(seed_, &QSpinBox::valueChanged, this, [this](int s) {
        SnapshotRequest c = model_->request();
        c.seed = static_cast<std::uint64_t>(s);
        commit(c);
    });
    row->addWidget(seed_);
    v->addLayout(row);
    v->addWidget(new QLabel(tr("Noise added (last snapshot) against the Rayleigh density")));
    noiseHist_ = new ui::NoiseHistogram;
    noiseHist_->setMinimumHeight(150);
    v->addWidget(noiseHist_, 1);
    return w;
}

QWidget* WorkbenchPanel::buildShadow()
{
    auto* w = new QWidget;
    auto* v = new QVBoxLayout(w);
    auto* f = new QFormLayout;
    fidelity_ = new QComboBox;
    fidelity_->setObjectName("fidelity");
    for (auto fi : {core::Fidelity::Report1989, core::Fidelity::Fast, core::Fidelity::Default, core::Fidelity::Reference})
        fidelity_->addItem(QString::fromStdString(core::fidelityName(fi)), static_cast<int>(fi));
    fidelity_->setToolTip(tr("A preset of the accuracy knobs below, as a starting point"));
    connect(fidelity_, &QComboBox::activated, this, [this](int i) {
        SnapshotRequest c = model_->request();
        c.fidelity = static_cast<core::Fidelity>(fidelity_->itemData(i).toInt());
        core::applyFidelity(c.fidelity, c.params);
        commit(c);
    });
    f->addRow(tr("Start from preset"), fidelity_);
    f->addRow(tr("Intervening rays"), fields_.integer("params.shadow.rays"));
    f->addRow(tr("Intrapatch grid"),
              fields_.integer("params.shadow.intrapatchGrid"));
    sweep_ = fields_.choice("params.shadow.sweep", {tr("parallel (the report's columns)"), tr("radial (rays from the radar)"),
                                                     tr("radial in row order (fast, the default)")});
    f->addRow(tr("Sweep"), sweep_);
    f->addRow(fields_.check("params.shadow.reportDistance", tr("The report's range-only distance in the sweep's tangent")));
    f->addRow(fields_.check("params.shadow.curvature", tr("Earth curvature with refraction")));
    f->addRow(tr("k-factor"), fields_.number("params.shadow.kFactor"));
    f->addRow(tr("Ray samples per DEM post"),
              fields_.number("params.shadow.raySamplesPerPost"));
    f->addRow(tr("Plan-view supersampling"),
              fields_.integer("params.planView.supersample"));
    f->addRow(fields_.check("params.planView.texture", tr("Material texture (SAR only)")));
    f->addRow(fields_.check("params.planView.smoothNormals", tr("Terrain normals continuous across DEM post lines")));
    v->addLayout(f);
    v->addWidget(note(tr("<b>Shadow smoothing kernel</b> (low-pass on the shadow mask before it is merged)")));
    smooth_ = new ui::KernelEditor;
    smooth_->setObjectName("params.shadow.smoothKernel");
    smooth_->setSizeLimits(static_cast<int>(core::requestField("params.shadow.smoothRows").max),
                           static_cast<int>(core::requestField("params.shadow.smoothCols").max));
    smooth_->setPresets(smoothPresets());
    v->addWidget(smooth_);
    v->addStretch(1);
    connect(smooth_, &ui::KernelEditor::kernelEdited, this, [this](int r, int c, const std::vector<double>& k) {
        SnapshotRequest q = model_->request();
        q.params.shadow.smoothRows = r;
        q.params.shadow.smoothCols = c;
        q.params.shadow.smoothKernel = k;
        commit(q);
    });
    return w;
}

QTableWidget* WorkbenchPanel::thermalTable() const { return thermalEditor_->table(); }

QWidget* WorkbenchPanel::buildThermal()
{
    thermalEditor_ = new ThermalEditor(model_, [this](const SnapshotRequest& c) { return commit(c); });
    connect(thermalEditor_, &ThermalEditor::previewUpdated, this, &WorkbenchPanel::updatePreview);
    return thermalEditor_;
}

// ---- model <-> editors

core::SnapshotRequest WorkbenchPanel::withRecordedPreset(core::SnapshotRequest r) const
{
    // The preset the request names follows its effect sections: "NAME (edited)" once they differ.
    if (!r.preset.empty()) {
        const std::string base = core::presetBaseName(r.preset);
        for (const core::EffectPreset& p : presets_)
            if (p.name == base) r.preset = core::recordedPresetName(p, r.params);
    }
    return r;
}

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
    lastRefusal_.clear();
    message_->hide();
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

void WorkbenchPanel::sync()
{
    // Edits made elsewhere (the SAR view's noise, a recalled history entry) update the preset
    // name too; setRequest calls sync again, which then finds nothing to change.
    if (const core::SnapshotRequest r = withRecordedPreset(model_->request()); r.preset != model_->request().preset) {
        model_->setRequest(r);
        return;
    }
    const SnapshotRequest& r = model_->request();
    thermalEditor_->sync();
    fields_.sync();
    const core::BlurParams& bl = r.params.blur;
    large_->setKernel(bl.largeRows, bl.largeCols, bl.largeKernel);
    small_->setKernel(bl.smallRows, bl.smallCols, bl.smallKernel);
    smooth_->setKernel(r.params.shadow.smoothRows, r.params.shadow.smoothCols, r.params.shadow.smoothKernel);
    tlu_->setCurve(r.params.incidence.tlu);
    tlu_->setIllumination(r.params.incidence.k1, r.params.incidence.k2);
    {
        QSignalBlocker a(fidelity_), c(seed_);
        fidelity_->setCurrentIndex(fidelity_->findData(static_cast<int>(r.fidelity)));
        seed_->setValue(static_cast<int>(std::min<std::uint64_t>(r.seed, static_cast<std::uint64_t>(std::numeric_limits<int>::max()))));
    }
    {
        QSignalBlocker b(modes_);
        modes_->setRowCount(0);
        std::vector<core::RadarMode> list;
        if (const core::RadarModeTable* t = model_->modeTable()) {
            core::RadarModeTable withRequest = *t;
            try {
                withRequest = t->withValues(r.radarModes);
            } catch (const std::exception&) { // a mode the table lacks: refused by the validation already
            }
            for (const auto& [name, m] : withRequest.modes()) list.push_back(m);
        }
        if (std::none_of(list.begin(), list.end(), [&](const core::RadarMode& m) { return m.name == r.mode; }))
            list.push_back(core::RadarMode{r.mode, model_->sigmaInUse(), -1, tr("(not in the mode table)").toStdString()});
        for (const core::RadarMode& m : list) {
            const int row = modes_->rowCount();
            modes_->insertRow(row);
            const bool current = m.name == r.mode;
            const double sigma = current ? model_->sigmaInUse() : m.sigma;
            const double thr = current ? model_->thresholdInUse() : core::noiseInUse(-1, -1, m).threshold;
            QString sigmaText = QString::number(sigma, 'g', 6), thrText = QString::number(thr, 'g', 6);
            auto* name = new QTableWidgetItem(QString::fromStdString(m.name));
            name->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
            auto* s = new QTableWidgetItem(sigmaText);
            auto* t = new QTableWidgetItem(thrText);
            auto* d = new QTableWidgetItem(QString::fromStdString(m.description));
            d->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
            for (QTableWidgetItem* it : {s, t}) {
                it->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
                // The current mode's values are the request's noise; the other rows, its copy of the table.
                it->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsEditable);
            }
            if (!current && r.radarModes.count(m.name)) {
                QFont bold = s->font();
                bold.setBold(true);
                s->setFont(bold);
                t->setFont(bold);
                s->setToolTip(tr("the request's value for this mode (radarModes)"));
                t->setToolTip(s->toolTip());
            }
            if (current) {
                QFont bold = name->font();
                bold.setBold(true);
                name->setFont(bold);
                s->setToolTip(model_->sigmaFromMode() ? tr("the mode's value") : tr("the request's own value (the mode's is %1)").arg(m.sigma));
                t->setToolTip(model_->thresholdFromMode() ? tr("the mode's value") : tr("the request's own value"));
                if (!model_->sigmaFromMode()) s->setFont(bold);
                if (!model_->thresholdFromMode()) t->setFont(bold);
            }
            modes_->setItem(row, 0, name);
            modes_->setItem(row, 1, s);
            modes_->setItem(row, 2, t);
            modes_->setItem(row, 3, d);
            if (current) modes_->selectRow(row);
        }
        modes_->resizeColumnsToContents();
        modes_->horizontalHeader()->setStretchLastSection(true);
        modeValues_->setEnabled(!model_->sigmaFromMode() || !model_->thresholdFromMode());
    }
    updateDerived();
    presetLabel_->setText(presetLabel());
}

void WorkbenchPanel::updateDerived()
{
    const SnapshotRequest& r = model_->request();
    shoreFactor_->setText(tr("= × %1").arg(1 << std::clamp(r.params.farShore.shift, 0, 30)));
    brightFactor_->setText(tr("= × %1").arg(1 << std::clamp(r.params.brightening.shift, 0, 30)));
    const core::BlurParams& b = r.params.blur;
    dial_->setThresholds(b.narrowBelowDeg, b.noneAboveDeg);
    double squint = std::numeric_limits<double>::quiet_NaN();
    if (model_->hasScene()) squint = core::foldSquintDeg(model_->bearingDeg(), r.patch.ownship.headingDeg);
    dial_->setSquint(squint);
    psf_->setKernel(0, b.largeRows, b.largeCols, b.largeKernel, tr("large"));
    psf_->setKernel(1, b.smallRows, b.smallCols, b.smallKernel, tr("small"));
    const int regime = dial_->regime();
    psf_->setActive(regime == 0 ? 0 : regime == 1 ? 1 : -1);
    blurNow_->setText(regime == -2 ? QString()
                      : regime == -1 ? tr("At the current geometry (squint %1°) no blur applies.").arg(dial_->foldedSquintDeg(), 0, 'f', 1)
                                     : tr("At the current geometry (squint %1°) the %2 kernel applies.")
                                           .arg(dial_->foldedSquintDeg(), 0, 'f', 1)
                                           .arg(regime == 0 ? tr("large") : tr("small")));
}

void WorkbenchPanel::showSnapshot(std::shared_ptr<const core::Snapshot> snapshot)
{
    shown_ = std::move(snapshot);
    thermalEditor_->showSnapshot(shown_);
    if (!shown_) {
        preview_->setImages({}, {});
        noiseHist_->setNoise({}, {}, 0, 0);
        timings_->clear();
        return;
    }
    noiseHist_->setNoise(shown_->prenoise, shown_->noisy, shown_->noiseThreshold, shown_->sigma);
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
    const bool shore = shoreOverlay_->isChecked() && shown_->incidence && !shown_->incidence->shoreMask.empty();
    const bool bright = brightOverlay_->isChecked() && shown_->incidence && !shown_->incidence->brightMask.empty();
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
