#pragma once
// Where a trainee answers an exercise trial: the prompt naming the target, the trial's SAR image
// with gain and zoom, a click on the image to answer and Confirm. One widget on one
// ExerciseController, used twice: on the instructor's Exercise tab (watching, then the truth)
// and in the trainee's own window (TraineeView), where the trainee answers.
#include <QWidget>

class QLabel;
class QPushButton;
class QSlider;

namespace sarsnap::ui {
class TargetImageView;
}

namespace sarsnap::app {

class ExerciseController;

class TrialAnswerView : public QWidget {
    Q_OBJECT
public:
    TrialAnswerView(ExerciseController* controller, QWidget* parent = nullptr);

    ui::TargetImageView* imageView() const { return view_; }
    QLabel* promptLabel() const { return prompt_; }
    QPushButton* confirmButton() const { return confirm_; }
    QSlider* gainSlider() const { return gain_; }

    /// A trial was started: the image goes until it is ready.
    void preparing();
    /// In front of a trainee: the closing words ask to hand back to the instructor.
    void setForTrainee(bool on) { forTrainee_ = on; }

private:
    void showPrompt();

    ExerciseController* controller_;
    bool forTrainee_ = false;
    QLabel* prompt_ = nullptr;
    ui::TargetImageView* view_ = nullptr;
    QSlider* gain_ = nullptr;
    QPushButton* confirm_ = nullptr;
};

} // namespace sarsnap::app
