#pragma once
// The workbench's IR materials page: the thermal table of resources/thermal.json per
// material, editable. An edit becomes the request's environment.thermal override for that
// material (the file's format, validated by the same ranges as the file), so a session saved
// from the GUI carries it and `sarsnap-cli` reproduces the IR view. Overridden cells are bold;
// "Reset" drops the overrides. The IR view of the last snapshot's patch under the request's
// environment is recomputed in the background after each edit, for the workbench's preview.
#include "sar/Snapshot.h"
#include "sensors/SensorPipeline.h"
#include "sensors/ThermalMaterials.h"

#include <QFutureWatcher>
#include <QImage>
#include <QWidget>

#include <functional>
#include <memory>

class QLabel;
class QTableWidget;

namespace sarsnap::app {

class RequestModel;

class ThermalEditor : public QWidget {
    Q_OBJECT
public:
    /// `commit` offers a candidate request (the workbench's, which shows a refusal).
    ThermalEditor(RequestModel* model, std::function<bool(const core::SnapshotRequest&)> commit, QWidget* parent = nullptr);
    ~ThermalEditor() override;

    /// Columns of the table.
    enum Column { Material, Albedo, Emissivity, Conductivity, HeatCapacity, Evaporative, WaterSwing, Columns };
    QTableWidget* table() const { return table_; }
    /// The table back to the request's values (after a refusal or an edit elsewhere).
    void sync();
    /// The patch whose IR view is previewed.
    void showSnapshot(std::shared_ptr<const core::Snapshot> snapshot);
    /// The last IR preview (white hot, automatic level and gain), null before the first.
    const QImage& preview() const { return preview_; }
    /// The surface temperature (K, CV_32F) behind it.
    const cv::Mat& previewSurfaceK() const { return previewSurfaceK_; }
    /// Drops every override.
    bool resetOverrides();

signals:
    void previewUpdated();

protected:
    void showEvent(QShowEvent* e) override;

private:
    void onCellChanged(int row, int column);
    void computePreview();
    void onComputed();

    RequestModel* model_;
    std::function<bool(const core::SnapshotRequest&)> commit_;
    core::ThermalTable base_;
    QTableWidget* table_ = nullptr;
    QLabel* status_ = nullptr;
    std::shared_ptr<const core::Snapshot> snapshot_;
    std::shared_ptr<core::SensorPipeline> pipeline_;
    const void* pipelineScene_ = nullptr;
    struct Result {
        cv::Mat radiance, surfaceK;
        std::string key, error;
        double ms = 0;
    };
    QFutureWatcher<std::shared_ptr<Result>> watcher_;
    std::string shownKey_;
    bool again_ = false;
    QImage preview_;
    cv::Mat previewSurfaceK_;
};

} // namespace sarsnap::app
