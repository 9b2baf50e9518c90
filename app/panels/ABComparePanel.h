#pragma once
// A/B comparison of two parameter sets: both run on the current request's patch,
// mode and seed (only the effect sections differ), off the GUI thread on one pipeline (B reuses
// A's stages up to the first that differs). Shown side by side with a linked cursor (widgets/
// LinkedViews), flipped between A and B with a key (F), or as the difference B - A in a diverging
// colour map (study/ImageStats: red brighter in B, blue darker, white equal); the parameters that
// differ are listed, and each image's statistics (mean, std, shadow and saturated fractions,
// histogram) with the difference's RMSE, maximum and fraction changed.
#include "BackgroundJobs.h"
#include "sar/Snapshot.h"
#include "study/EffectPreset.h"
#include "study/ImageStats.h"

#include <QFutureWatcher>
#include <QWidget>

#include <memory>

class QComboBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace sarsnap::ui {
class GainHistogram;
class LinkedViews;
} // namespace sarsnap::ui

namespace sarsnap::app {

class RequestModel;

class ABComparePanel : public QWidget {
    Q_OBJECT
public:
    explicit ABComparePanel(RequestModel* model, QWidget* parent = nullptr);
    ~ABComparePanel() override;

    /// Parameter set A or B (a preset, or the request's as captured); name for the titles.
    void setA(const core::EffectPreset& p);
    void setB(const core::EffectPreset& p);
    const core::EffectPreset& a() const { return a_; }
    const core::EffectPreset& b() const { return b_; }
    /// The current request's effect sections as A or B.
    void takeCurrentAsA();
    void takeCurrentAsB();
    /// Runs both (compared() follows); false when there is no scene or a run is going.
    bool compare();
    bool running() const { return watcher_.isRunning(); }
    /// Stops a running comparison (compared(false) follows, nothing shown changes).
    void cancel();

    enum class View { SideBySide, Flip, Difference };
    void setView(View v);
    View view() const { return view_; }
    /// Flips between A and B (the F key); switches to the flip view.
    void flip();
    /// 0 while A is shown in the flip view, 1 for B.
    int flipped() const;

    std::shared_ptr<const core::Snapshot> snapshotA() const { return snapA_; }
    std::shared_ptr<const core::Snapshot> snapshotB() const { return snapB_; }
    const core::ImageStats& statsA() const { return statsA_; }
    const core::ImageStats& statsB() const { return statsB_; }
    const core::ImageDifference& difference() const { return diff_; }
    const std::vector<core::ParamDifference>& changed() const { return changed_; }
    /// The difference image shown (RGB), null before a comparison.
    const QImage& differenceImage() const { return diffImage_; }

    ui::LinkedViews* views() const { return views_; }
    QTableWidget* changedTable() const { return changedTable_; }
    QTableWidget* statsTable() const { return statsTable_; }
    QLabel* statusLabel() const { return status_; }

signals:
    void compared(bool ok);

private:
    struct Outcome {
        std::shared_ptr<const core::Snapshot> a, b;
        QString error;
    };
    void onDone();
    void showImages();
    void fillSources();

    RequestModel* model_;
    core::EffectPreset a_, b_;
    View view_ = View::SideBySide;
    QComboBox *aSource_ = nullptr, *bSource_ = nullptr, *viewCombo_ = nullptr;
    QPushButton* compare_ = nullptr;
    QPushButton* cancel_ = nullptr;
    QLabel *aLabel_ = nullptr, *bLabel_ = nullptr, *status_ = nullptr;
    ui::LinkedViews* views_ = nullptr;
    QTableWidget *changedTable_ = nullptr, *statsTable_ = nullptr;
    ui::GainHistogram *histA_ = nullptr, *histB_ = nullptr;
    QFutureWatcher<Outcome> watcher_;
    /// Shared with the running job, which may finish after a cancel.
    std::shared_ptr<AtomicProgress> progress_;
    std::shared_ptr<const core::Snapshot> snapA_, snapB_;
    core::ImageStats statsA_, statsB_;
    core::ImageDifference diff_;
    std::vector<core::ParamDifference> changed_;
    QImage imageA_, imageB_, diffImage_;
};

} // namespace sarsnap::app
