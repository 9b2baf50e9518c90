#pragma once
// The Exercise tab: the instructor's side (exercise file, trials recorded from the
// current request, targets marked by clicking the map, the trainee's id, the results table and
// summary) beside the trainee's side (the prompt naming the target, the trial's SAR image with
// gain and zoom, a click to answer and Confirm). In the trainee view only the trainee's side is
// shown and no target position, truth or score; once the instructor is back, the truth and every
// answer are drawn on the image and on the map.
#include "base/Geo.h"

#include <QPointF>
#include <QString>
#include <QWidget>

#include <memory>
#include <optional>
#include <utility>

class QCheckBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QSlider;
class QTableWidget;

namespace sarsnap::ui { class MapView; class TargetImageView; }

namespace sarsnap::app {

class ExerciseController;
class RequestModel;

class ExercisePanel : public QWidget {
    Q_OBJECT
public:
    ExercisePanel(RequestModel* model, ui::MapView* map, QWidget* parent = nullptr);

    ExerciseController* controller() const { return controller_; }
    ui::TargetImageView* imageView() const { return view_; }
    QLabel* promptLabel() const { return prompt_; }
    QLabel* messageLabel() const { return message_; }
    QLineEdit* trialNameEdit() const { return trialName_; }
    QLineEdit* targetNameEdit() const { return targetName_; }
    QLineEdit* traineeEdit() const { return traineeId_; }
    QCheckBox* markOnMapCheck() const { return markOnMap_; }
    QCheckBox* snapCheck() const { return snap_; }
    QPushButton* recordButton() const { return record_; }
    QPushButton* startButton() const { return start_; }
    QPushButton* confirmButton() const { return confirm_; }
    QSlider* gainSlider() const { return gain_; }
    QListWidget* trialList() const { return trials_; }
    QListWidget* targetList() const { return targets_; }
    QTableWidget* resultsTable() const { return results_; }
    QWidget* instructorSide() const { return instructor_; }

    /// The instructor's File actions without their dialogs (tests, scripts).
    QString openFile(const QString& path);
    QString saveFile(const QString& path);
    /// The scene feature vertex nearest to a map point within `maxPx` screen pixels, with a
    /// default target name ("building corner"), if any.
    std::optional<std::pair<core::LatLon, QString>> nearestFeatureVertex(QPointF screen, double maxPx = 10) const;

public slots:
    /// The window entered or left the trainee view.
    void setTrainee(bool on);

signals:
    /// A trial was started: the window should show the trainee view with this tab.
    void traineeViewWanted();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void refreshLists();
    void refreshMarks();
    void showPrompt();
    void showResults();
    RequestModel* model_;
    ui::MapView* map_;
    ExerciseController* controller_;
    bool trainee_ = false;
    QWidget* instructor_ = nullptr;
    QLineEdit *name_ = nullptr, *trialName_ = nullptr, *targetName_ = nullptr;
    QLineEdit* traineeId_ = nullptr;
    QLabel *file_ = nullptr, *message_ = nullptr, *prompt_ = nullptr, *summary_ = nullptr;
    QListWidget *trials_ = nullptr, *targets_ = nullptr;
    QCheckBox* markOnMap_ = nullptr;
    QCheckBox* snap_ = nullptr;
    QPushButton *record_ = nullptr, *start_ = nullptr, *confirm_ = nullptr;
    QSlider* gain_ = nullptr;
    QTableWidget* results_ = nullptr;
    ui::TargetImageView* view_ = nullptr;
};

} // namespace sarsnap::app
