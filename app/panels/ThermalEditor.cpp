#include "panels/ThermalEditor.h"

#include "BackgroundJobs.h"
#include "RequestModel.h"
#include "sensors/IrView.h"

#include <QFont>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>

#include <chrono>
#include <cmath>
#include <limits>

namespace sarsnap::app {

namespace {

/// What the preview depends on: the patch (its plan view) and the environment's JSON.
std::string previewKey(const core::Snapshot& s, const core::Environment& env)
{
    core::SnapshotRequest r;
    r.environment = env;
    return std::to_string(reinterpret_cast<std::uintptr_t>(s.planView.get())) + core::requestToJson(r)["environment"].dump();
}

double cellValue(const core::ThermalMaterial& m, int column)
{
    switch (column) {
    case ThermalEditor::Albedo: return m.albedo;
    case ThermalEditor::Emissivity: return m.emissivity;
    case ThermalEditor::Conductivity: return m.conductivityWmK;
    case ThermalEditor::HeatCapacity: return m.heatCapacityJm3K / 1e6;
    case ThermalEditor::Evaporative: return m.evaporativeFraction;
    case ThermalEditor::WaterSwing: return m.waterSwingK;
    default: return 0;
    }
}

void setCell(core::ThermalMaterial& m, int column, double v)
{
    switch (column) {
    case ThermalEditor::Albedo: m.albedo = v; break;
    case ThermalEditor::Emissivity: m.emissivity = v; break;
    case ThermalEditor::Conductivity: m.conductivityWmK = v; break;
    case ThermalEditor::HeatCapacity: m.heatCapacityJm3K = v * 1e6; break;
    case ThermalEditor::Evaporative: m.evaporativeFraction = v; break;
    case ThermalEditor::WaterSwing: m.waterSwingK = v; break;
    default: break;
    }
}

/// Solids have no water swing; water has no conduction, heat capacity or evaporation (it is
/// held near the air temperature).
bool applies(const core::ThermalMaterial& m, int column)
{
    if (column == ThermalEditor::WaterSwing) return m.water;
    if (column == ThermalEditor::Conductivity || column == ThermalEditor::HeatCapacity || column == ThermalEditor::Evaporative)
        return !m.water;
    return column == ThermalEditor::Albedo || column == ThermalEditor::Emissivity;
}

} // namespace

ThermalEditor::ThermalEditor(RequestModel* model, std::function<bool(const core::SnapshotRequest&)> commit, QWidget* parent)
    : QWidget(parent), model_(model), commit_(std::move(commit))
{
    auto* v = new QVBoxLayout(this);
    table_ = new QTableWidget(0, Columns);
    table_->setObjectName("thermalTable");
    table_->setHorizontalHeaderLabels(
        {tr("material"), tr("albedo"), tr("emissivity"), tr("k W/(m K)"), tr("ρc MJ/(m³ K)"), tr("evaporative"), tr("water swing K")});
    table_->verticalHeader()->setVisible(false);
    table_->horizontalHeader()->setStretchLastSection(true);
    v->addWidget(table_, 1);
    auto* reset = new QPushButton(tr("Reset to the file's values"));
    reset->setObjectName("resetThermal");
    connect(reset, &QPushButton::clicked, this, &ThermalEditor::resetOverrides);
    v->addWidget(reset, 0, Qt::AlignLeft);
    status_ = new QLabel;
    status_->setWordWrap(true);
    status_->setObjectName("thermalStatus");
    v->addWidget(status_);
    QString where;
    try {
        base_ = core::ThermalTable::loadDefault();
        where = QString::fromStdString(base_.path());
    } catch (const std::exception& e) {
        status_->setText(tr("The thermal table could not be read: %1").arg(QString::fromStdString(e.what())));
    }
    auto* note = new QLabel(tr("The IR sensor's thermal table per material (%1). An edit overrides that material in the request "
                               "(environment.thermal), checked against the same ranges as the file: it is saved with the session and "
                               "sarsnap-cli reproduces it. Bold cells are overridden. The preview shows the IR view of the last "
                               "snapshot's patch at the request's time and weather (white hot, automatic level and gain); the Sensors "
                               "tab shows it beside the SAR and visual views.")
                                .arg(where));
    note->setWordWrap(true);
    v->addWidget(note);
    connect(table_, &QTableWidget::cellChanged, this, &ThermalEditor::onCellChanged);
    connect(&watcher_, &QFutureWatcherBase::finished, this, &ThermalEditor::onComputed);
    sync();
}

ThermalEditor::~ThermalEditor() { watcher_.waitForFinished(); }

void ThermalEditor::showEvent(QShowEvent* e)
{
    QWidget::showEvent(e);
    computePreview(); // a hidden page computes nothing
}

void ThermalEditor::sync()
{
    const QSignalBlocker block(table_);
    const auto& overrides = model_->request().environment.thermal;
    const core::ThermalTable shown = base_.withOverrides(overrides);
    table_->setRowCount(0);
    for (const auto& [name, m] : shown.entries()) {
        const int r = table_->rowCount();
        table_->insertRow(r);
        auto* nameItem = new QTableWidgetItem(QString::fromStdString(name));
        nameItem->setFlags(nameItem->flags() & ~Qt::ItemIsEditable);
        table_->setItem(r, Material, nameItem);
        const auto o = overrides.find(name);
        const auto b = base_.entries().find(name);
        for (int c = Albedo; c < Columns; ++c) {
            auto* item = new QTableWidgetItem(applies(m, c) ? QString::number(cellValue(m, c), 'g', 4) : QString("–"));
            if (!applies(m, c)) item->setFlags(item->flags() & ~Qt::ItemIsEditable);
            const bool changed = o != overrides.end() && (b == base_.entries().end() || cellValue(o->second, c) != cellValue(b->second, c));
            if (changed && applies(m, c)) {
                QFont f = item->font();
                f.setBold(true);
                item->setFont(f);
            }
            table_->setItem(r, c, item);
        }
    }
    table_->resizeColumnsToContents();
    if (isVisible()) computePreview();
}

void ThermalEditor::onCellChanged(int row, int column)
{
    const std::string name = table_->item(row, Material)->text().toStdString();
    core::SnapshotRequest c = model_->request();
    core::ThermalMaterial m = base_.withOverrides(c.environment.thermal).forMaterial(name);
    bool ok = false;
    const double v = table_->item(row, column)->text().trimmed().toDouble(&ok);
    // Text that is not a number goes to the validation as NaN, which refuses it in its words.
    setCell(m, column, ok ? v : std::numeric_limits<double>::quiet_NaN());
    const auto b = base_.entries().find(name);
    if (b != base_.entries().end() && core::thermalMaterialJson(b->second) == core::thermalMaterialJson(m))
        c.environment.thermal.erase(name);
    else c.environment.thermal[name] = m;
    if (!commit_(c)) sync();
}

bool ThermalEditor::resetOverrides()
{
    core::SnapshotRequest c = model_->request();
    if (c.environment.thermal.empty()) return true;
    c.environment.thermal.clear();
    return commit_(c);
}

void ThermalEditor::showSnapshot(std::shared_ptr<const core::Snapshot> snapshot)
{
    snapshot_ = std::move(snapshot);
    if (isVisible()) computePreview();
}

void ThermalEditor::computePreview()
{
    if (!snapshot_ || !model_->scene()) return;
    const core::Environment env = model_->request().environment;
    const std::string key = previewKey(*snapshot_, env);
    if (key == shownKey_) return;
    if (watcher_.isRunning()) {
        again_ = true;
        return;
    }
    again_ = false;
    if (pipelineScene_ != model_->scene().get()) {
        try {
            pipeline_ = std::make_shared<core::SensorPipeline>(model_->scene());
            pipelineScene_ = model_->scene().get();
        } catch (const std::exception& e) {
            status_->setText(tr("No IR preview: %1").arg(QString::fromStdString(e.what())));
            return;
        }
    }
    status_->setText(tr("Computing the IR view…"));
    auto pipe = pipeline_;
    auto snap = snapshot_;
    watcher_.setFuture(runInBackground([pipe, snap, env, key] {
        auto out = std::make_shared<Result>();
        out->key = key;
        const auto t0 = std::chrono::steady_clock::now();
        try {
            const core::SensorViews v =
                pipe->run(snap->geometry, snap->planView, env, core::SensorSet{false, false, true}, snap->request.params.shadow);
            out->radiance = v.radiance;
            out->surfaceK = v.surfaceK;
        } catch (const std::exception& e) {
            out->error = e.what();
        }
        out->ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        return out;
    }));
}

void ThermalEditor::onComputed()
{
    const std::shared_ptr<Result> r = watcher_.result();
    shownKey_ = r->key;
    if (!r->error.empty()) {
        status_->setText(tr("No IR preview: %1").arg(QString::fromStdString(r->error)));
    } else if (!r->radiance.empty()) {
        double level = 0, gain = 1;
        core::autoLevelGain(r->radiance, level, gain);
        const cv::Mat grey = core::irDisplay(r->radiance, core::IrPalette::WhiteHot, level, gain);
        previewSurfaceK_ = r->surfaceK;
        preview_ = QImage(grey.data, grey.cols, grey.rows, static_cast<int>(grey.step), QImage::Format_Grayscale8).copy();
        double lo = 0, hi = 0;
        cv::minMaxLoc(r->surfaceK, &lo, &hi);
        status_->setText(tr("IR view in %1 ms: surface %2 to %3 K").arg(r->ms, 0, 'f', 0).arg(lo, 0, 'f', 1).arg(hi, 0, 'f', 1));
        emit previewUpdated();
    }
    if (again_) computePreview();
    else if (isVisible() && snapshot_ && previewKey(*snapshot_, model_->request().environment) != shownKey_) computePreview();
}

} // namespace sarsnap::app
