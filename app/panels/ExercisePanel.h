#pragma once
// The Exercise tab: the instructor's side (exercise file, trials recorded from the
// current request, targets marked by clicking the map, the trainee's id, the results table and
// summary) beside the trainee's side (the prompt naming the target, the trial's SAR image with
// gain and zoom, a click to answer and Confirm: TrialAnswerView). A trial runs only on the
// trainee's display (the trainee's own window, TraineeView, with its own TrialAnswerView); while
// this window is locked in the trainee view no truth is drawn; once the instructor is back, the
// truth and every answer are drawn on the image and on the map.
#include "base/Geo.h"

#include <QPointF>
#include <QString>
#include <QWidget>

#include <functional>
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

namespace sarsnap::ui {
class MapView;
class TargetImageView;
} // namespace sarsnap::ui

namespace sarsnap::app {

class ExerciseController;
class RequestModel;
class TrialAnswerView;

class ExercisePanel : public QWidget {
    Q_OBJECT
public:
    ExercisePanel(RequestModel* model, ui::MapView* map, QWidget* parent = nullptr);

    ExerciseController* controller() const { return controller_; }
    /// The trainee's side on this tab (the instructor watching; the truth after a run).
    TrialAnswerView* answerView() const { return answer_; }
    ui::TargetImageView* imageView() const;
    QLabel* promptLabel() const;
    QLabel* messageLabel() const { return message_; }
    QLineEdit* trialNameEdit() const { return trialName_; }
    QLineEdit* targetNameEdit() const { return targetName_; }
    QLineEdit* traineeEdit() const { return traineeId_; }
    QCheckBox* markOnMapCheck() const { return markOnMap_; }
    QCheckBox* snapCheck() const { return snap_; }
    QPushButton* recordButton() const { return record_; }
    QPushButton* startButton() const { return start_; }
    QPushButton* confirmButton() const;
    QSlider* gainSlider() const;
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

public:
    /// Puts the trial in front of the trainee before it starts (the window's trainee display);
    /// returns false when it cannot, and the trial does not start.
    void setTrialDisplay(std::function<bool()> show) { trialDisplay_ = std::move(show); }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void refreshLists();
    void refreshMarks();
    void showResults();
    RequestModel* model_;
    ui::MapView* map_;
    ExerciseController* controller_;
    bool trainee_ = false;
    QWidget* instructor_ = nullptr;
    QLineEdit *name_ = nullptr, *trialName_ = nullptr, *targetName_ = nullptr;
    QLineEdit* traineeId_ = nullptr;
    QLabel *file_ = nullptr, *message_ = nullptr, *summary_ = nullptr;
    QListWidget *trials_ = nullptr, *targets_ = nullptr;
    QCheckBox* markOnMap_ = nullptr;
    QCheckBox* snap_ = nullptr;
    QPushButton *record_ = nullptr, *start_ = nullptr;
    QTableWidget* results_ = nullptr;
    TrialAnswerView* answer_ = nullptr;
    std::function<bool()> trialDisplay_;
};

} // namespace sarsnap::app
