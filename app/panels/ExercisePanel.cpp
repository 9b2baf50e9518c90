#include "panels/ExercisePanel.h"

#include "ExerciseController.h"
#include "MapLayer.h"
#include "MapView.h"
#include "RequestModel.h"
#include "TargetImageView.h"
#include "panels/TrialAnswerView.h"
#include "patch/PatchGeometry.h"
#include "scene/Scene.h"

#include <QCheckBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineF>
#include <QLineEdit>
#include <QListWidget>
#include <QMouseEvent>
#include <QPainter>
#include <QPushButton>
#include <QSlider>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace sarsnap::app {

using namespace core;

namespace {

/// The exercise's marks on the map: the selected trial's targets (green rings with names) and,
/// for the instructor after a run, the trainee's answers (cyan crosses joined to their truth).
class ExerciseMarks : public ui::MapLayer {
public:
    std::vector<ExerciseTarget> targets;
    std::vector<std::pair<LatLon, LatLon>> answers; ///< (answer, truth)
    /// The selected trial's patch (far edge first), drawn while its targets are marked: the
    /// map's own footprint is the current request, which may be another patch by then.
    std::vector<LatLon> trialPatch;
    QString trialName;
    void paint(QPainter& p, const ui::MapViewport& v) const override
    {
        p.save();
        p.setRenderHint(QPainter::Antialiasing);
        if (trialPatch.size() == 4) {
            QPolygonF square;
            for (const LatLon& c : trialPatch) square << v.toScreen(c);
            p.setBrush(Qt::NoBrush);
            for (auto [w, c] : {std::pair{4.0, QColor(Qt::black)}, std::pair{2.0, QColor(60, 255, 90)}}) {
                p.setPen(QPen(c, w, Qt::DashLine));
                p.drawPolygon(square);
            }
            const QPointF at = square.boundingRect().bottomLeft() + QPointF(0, 14);
            p.setPen(Qt::black);
            p.drawText(at + QPointF(1, 1), trialName);
            p.setPen(QColor(180, 255, 190));
            p.drawText(at, trialName);
        }
        for (const auto& [a, t] : answers) {
            const QPointF sa = v.toScreen(a), st = v.toScreen(t);
            p.setPen(QPen(QColor(0, 230, 255), 1.5, Qt::DashLine));
            p.drawLine(sa, st);
            for (auto [w, c] : {std::pair{4.0, QColor(Qt::black)}, std::pair{2.0, QColor(0, 230, 255)}}) {
                p.setPen(QPen(c, w));
                p.drawLine(sa - QPointF(7, 0), sa + QPointF(7, 0));
                p.drawLine(sa - QPointF(0, 7), sa + QPointF(0, 7));
            }
        }
        for (const auto& t : targets) {
            const QPointF s = v.toScreen(t.position);
            p.setPen(QPen(Qt::black, 4));
            p.setBrush(Qt::NoBrush);
            p.drawEllipse(s, 7, 7);
            p.setPen(QPen(QColor(60, 255, 90), 2));
            p.drawEllipse(s, 7, 7);
            const QString label = QString::fromStdString(t.name);
            p.setPen(Qt::black);
            p.drawText(s + QPointF(11, 5), label);
            p.setPen(QColor(180, 255, 190));
            p.drawText(s + QPointF(10, 4), label);
        }
        p.restore();
    }
};

} // namespace

ExercisePanel::ExercisePanel(RequestModel* model, ui::MapView* map, QWidget* parent)
    : QWidget(parent), model_(model), map_(map), controller_(new ExerciseController(model, this))
{
    auto* row = new QHBoxLayout(this);
    instructor_ = new QWidget(this);
    instructor_->setMaximumWidth(470);
    auto* col = new QVBoxLayout(instructor_);
    col->setContentsMargins(0, 0, 0, 0);

    auto* fileBox = new QGroupBox(tr("Exercise"), instructor_);
    auto* fl = new QVBoxLayout(fileBox);
    name_ = new QLineEdit(fileBox);
    name_->setPlaceholderText(tr("exercise name"));
    auto* buttons = new QHBoxLayout;
    auto* newB = new QPushButton(tr("New"), fileBox);
    auto* openB = new QPushButton(tr("Open..."), fileBox);
    auto* saveB = new QPushButton(tr("Save..."), fileBox);
    buttons->addWidget(newB);
    buttons->addWidget(openB);
    buttons->addWidget(saveB);
    file_ = new QLabel(tr("not saved"), fileBox);
    file_->setWordWrap(true);
    fl->addWidget(name_);
    fl->addLayout(buttons);
    fl->addWidget(file_);
    col->addWidget(fileBox);

    auto* trialBox = new QGroupBox(tr("Trials and targets"), instructor_);
    auto* tl = new QVBoxLayout(trialBox);
    trials_ = new QListWidget(trialBox);
    trials_->setMaximumHeight(110);
    auto* rec = new QHBoxLayout;
    trialName_ = new QLineEdit(trialBox);
    trialName_->setPlaceholderText(tr("trial name"));
    record_ = new QPushButton(tr("Record current request"), trialBox);
    record_->setToolTip(tr("Add the request as it is now (scene, patch, ownship, mode, preset, seed) as a trial"));
    rec->addWidget(trialName_, 1);
    rec->addWidget(record_);
    auto* mark = new QHBoxLayout;
    targetName_ = new QLineEdit(trialBox);
    targetName_->setPlaceholderText(tr("target name (the trainee's prompt)"));
    markOnMap_ = new QCheckBox(tr("Mark on map"), trialBox);
    markOnMap_->setToolTip(tr("While ticked, a left click on the map adds a target there to the selected trial"));
    snap_ = new QCheckBox(tr("Snap to features"), trialBox);
    snap_->setChecked(true);
    snap_->setToolTip(
        tr("A click within 10 pixels of a feature's vertex (a building corner, a road's junction or bend) takes that vertex"));
    mark->addWidget(targetName_, 1);
    mark->addWidget(markOnMap_);
    mark->addWidget(snap_);
    targets_ = new QListWidget(trialBox);
    targets_->setMaximumHeight(90);
    tl->addWidget(trials_);
    tl->addLayout(rec);
    tl->addLayout(mark);
    tl->addWidget(targets_);
    col->addWidget(trialBox);

    auto* runBox = new QGroupBox(tr("Run and score"), instructor_);
    auto* rl = new QVBoxLayout(runBox);
    auto* run = new QHBoxLayout;
    traineeId_ = new QLineEdit(runBox);
    traineeId_->setPlaceholderText(tr("trainee id"));
    start_ = new QPushButton(tr("Start trial (trainee view)"), runBox);
    run->addWidget(traineeId_, 1);
    run->addWidget(start_);
    results_ = new QTableWidget(0, 7, runBox);
    results_->setHorizontalHeaderLabels(
        {tr("trainee"), tr("trial"), tr("target"), tr("error m"), tr("error px"), tr("time s"), tr("zoom")});
    results_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    results_->verticalHeader()->hide();
    results_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    summary_ = new QLabel(runBox);
    summary_->setWordWrap(true);
    summary_->setTextFormat(Qt::PlainText);
    rl->addLayout(run);
    rl->addWidget(results_, 1);
    rl->addWidget(summary_);
    col->addWidget(runBox, 1);
    message_ = new QLabel(instructor_);
    message_->setWordWrap(true);
    message_->setStyleSheet("color: #b03030;");
    col->addWidget(message_);
    row->addWidget(instructor_);

    // The trainee's side, as the trainee's own window has it too (TraineeView).
    answer_ = new TrialAnswerView(controller_, this);
    row->addWidget(answer_, 1);

    connect(newB, &QPushButton::clicked, this,
            [this] { controller_->newExercise(name_->text().trimmed().isEmpty() ? tr("New exercise") : name_->text().trimmed()); });
    connect(openB, &QPushButton::clicked, this, [this] {
        const QString f = QFileDialog::getOpenFileName(this, tr("Open exercise"), {}, tr("Exercise (*.json)"));
        if (!f.isEmpty()) openFile(f);
    });
    connect(saveB, &QPushButton::clicked, this, [this] {
        QString f = QFileDialog::getSaveFileName(this, tr("Save exercise"), controller_->file(), tr("Exercise (*.json)"));
        if (f.isEmpty()) return;
        if (!f.endsWith(".json")) f += ".json";
        saveFile(f);
    });
    connect(name_, &QLineEdit::editingFinished, this, [this] {
        // The name is part of the exercise (results name it).
        if (!name_->text().trimmed().isEmpty()) controller_->setName(name_->text().trimmed());
    });
    connect(record_, &QPushButton::clicked, this, [this] {
        QString err;
        const int i = controller_->recordTrial(trialName_->text(), &err);
        message_->setText(err);
        if (i >= 0) {
            trials_->setCurrentRow(i);
            trialName_->clear();
            markOnMap_->setChecked(true); // what comes next: marking its targets
        }
    });
    connect(trials_, &QListWidget::currentRowChanged, this, [this] {
        refreshLists();
        refreshMarks();
    });
    connect(start_, &QPushButton::clicked, this, [this] {
        const int i = trials_->currentRow();
        if (i < 0) {
            message_->setText(tr("Select a trial first."));
            return;
        }
        if (controller_->exercise().trials[i].targets.empty()) {
            message_->setText(tr("The trial has no target yet."));
            return;
        }
        // In front of the trainee first (the trainee's display, or the locked trainee view):
        // a trial is never run where the instructor's side shows its targets.
        if (!trialDisplay_ || !trialDisplay_()) {
            message_->setText(tr(
                "The trial runs on the trainee's display: set the instructor PIN (View > Set instructor PIN…) or open a trainee display."));
            return;
        }
        message_->clear();
        markOnMap_->setChecked(false);
        answer_->preparing();
        controller_->startTrial(i, traineeId_->text());
    });
    connect(controller_, &ExerciseController::exerciseChanged, this, [this] {
        name_->setText(QString::fromStdString(controller_->exercise().name));
        file_->setText(controller_->file().isEmpty() ? tr("not saved") : controller_->file());
        refreshLists();
        refreshMarks();
    });
    connect(controller_, &ExerciseController::trialFailed, this, [this](const QString& m) { message_->setText(m); });
    connect(controller_, &ExerciseController::answered, this, [this] { showResults(); });
    connect(controller_, &ExerciseController::trialFinished, this, [this] {
        if (!trainee_) setTrainee(false); // the instructor watching: truth at once
    });
    map_->installEventFilter(this);
    name_->setText(QString::fromStdString(controller_->exercise().name));
}

ui::TargetImageView* ExercisePanel::imageView() const { return answer_->imageView(); }
QLabel* ExercisePanel::promptLabel() const { return answer_->promptLabel(); }
QPushButton* ExercisePanel::confirmButton() const { return answer_->confirmButton(); }
QSlider* ExercisePanel::gainSlider() const { return answer_->gainSlider(); }

QString ExercisePanel::openFile(const QString& path)
{
    const QString err = controller_->open(path);
    message_->setText(err);
    if (err.isEmpty() && trials_->count() > 0) trials_->setCurrentRow(0);
    return err;
}

QString ExercisePanel::saveFile(const QString& path)
{
    const QString err = controller_->save(path);
    message_->setText(err);
    return err;
}

void ExercisePanel::setTrainee(bool on)
{
    trainee_ = on;
    instructor_->setVisible(!on);
    answer_->setForTrainee(on);
    ui::TargetImageView* view = answer_->imageView();
    if (on) {
        view->setTruth(std::nullopt); // no answers in front of the trainee
        return;
    }
    // The instructor again: the truth of the last run's last target on the image, and every
    // answer with its truth on the map.
    const int t = controller_->lastTrial();
    if (t >= 0 && !controller_->answers().empty() && controller_->snapshot()) {
        const auto& last = controller_->answers().back();
        double row = 0, col = 0;
        controller_->snapshot()->geometry->latLonToPixel(last.truth, row, col);
        view->setTruth(QPointF(col, row));
        // The answer too (the view cleared it after confirming).
        double ar = 0, ac = 0;
        controller_->snapshot()->geometry->latLonToPixel(last.answer, ar, ac);
        view->setAnswerMark(QPointF(ac, ar));
        if (!controller_->running())
            answer_->promptLabel()->setText(tr("Trial '%1': truth (green) and answer (cyan); error %2 m, %3 px")
                                                .arg(QString::fromStdString(last.trial))
                                                .arg(last.errorM, 0, 'f', 1)
                                                .arg(last.errorPx, 0, 'f', 2));
    }
    refreshMarks();
}

bool ExercisePanel::eventFilter(QObject* watched, QEvent* event)
{
    // While marking, a left click on the map adds a target instead of moving the patch.
    if (watched == map_ && markOnMap_->isChecked() && !trainee_ &&
        (event->type() == QEvent::MouseButtonPress || event->type() == QEvent::MouseButtonRelease)) {
        auto* e = static_cast<QMouseEvent*>(event);
        if (e->button() != Qt::LeftButton) return false;
        if (event->type() == QEvent::MouseButtonPress) {
            LatLon p = map_->toLatLon(e->position());
            QString name = targetName_->text();
            if (snap_->isChecked())
                if (const auto hit = nearestFeatureVertex(e->position())) {
                    p = hit->first;
                    if (name.trimmed().isEmpty()) name = hit->second;
                }
            const QString err = controller_->addTarget(trials_->currentRow(), name, p);
            message_->setText(err);
            if (err.isEmpty()) targetName_->clear();
        }
        return true;
    }
    return QWidget::eventFilter(watched, event);
}

std::optional<std::pair<LatLon, QString>> ExercisePanel::nearestFeatureVertex(QPointF screen, double maxPx) const
{
    const auto scene = model_->scene();
    if (!scene) return std::nullopt;
    const LatLon a = map_->toLatLon(screen - QPointF(maxPx, -maxPx)), b = map_->toLatLon(screen + QPointF(maxPx, -maxPx));
    const double west = std::min(a.lonDeg, b.lonDeg), east = std::max(a.lonDeg, b.lonDeg);
    const double south = std::min(a.latDeg, b.latDeg), north = std::max(a.latDeg, b.latDeg);
    double best = maxPx;
    std::optional<std::pair<LatLon, QString>> hit;
    for (const auto& f : scene->features()) {
        if (f.bbox[0] > east || f.bbox[2] < west || f.bbox[1] > north || f.bbox[3] < south) continue;
        for (const auto& ring : f.rings)
            for (const LatLon& v : ring) {
                const double d = QLineF(map_->toScreen(v), screen).length();
                if (d > best) continue;
                best = d;
                const QString code = QString::fromStdString(f.code);
                hit = std::pair{v, f.kind == GeometryKind::Polygon ? tr("%1 corner").arg(code)
                                   : f.kind == GeometryKind::Line  ? tr("%1 junction or bend").arg(code)
                                                                   : code};
            }
    }
    return hit;
}

void ExercisePanel::refreshLists()
{
    const auto& e = controller_->exercise();
    const int keep = trials_->currentRow();
    if (trials_->count() != static_cast<int>(e.trials.size())) {
        const QSignalBlocker block(trials_);
        trials_->clear();
        for (const auto& t : e.trials) trials_->addItem(QString::fromStdString(t.name));
        trials_->setCurrentRow(std::min(std::max(keep, 0), trials_->count() - 1));
    }
    targets_->clear();
    const int i = trials_->currentRow();
    if (i >= 0 && i < static_cast<int>(e.trials.size()))
        for (const auto& t : e.trials[i].targets)
            targets_->addItem(QString("%1  (%2, %3)")
                                  .arg(QString::fromStdString(t.name))
                                  .arg(t.position.latDeg, 0, 'f', 5)
                                  .arg(t.position.lonDeg, 0, 'f', 5));
}

void ExercisePanel::refreshMarks()
{
    auto marks = std::make_shared<ExerciseMarks>();
    const auto& e = controller_->exercise();
    const int i = trials_->currentRow();
    if (i >= 0 && i < static_cast<int>(e.trials.size())) {
        marks->targets = e.trials[i].targets;
        if (!trainee_) {
            try {
                const PatchGeometry g(e.trials[i].request.patch);
                const int N = g.grid();
                for (auto [r, c] : {std::pair{0, 0}, {0, N}, {N, N}, {N, 0}}) marks->trialPatch.push_back(g.pixelToLatLon(r, c));
                marks->trialName = tr("trial: %1").arg(QString::fromStdString(e.trials[i].name));
            } catch (const std::exception&) {
                // a trial's request was checked when it was recorded or read; nothing to draw otherwise
            }
        }
    }
    if (!trainee_)
        for (const auto& a : controller_->answers()) marks->answers.push_back({a.answer, a.truth});
    map_->setLayer(ui::kExerciseLayer, marks);
}

void ExercisePanel::showResults()
{
    const auto& a = controller_->answers().back();
    const int r = results_->rowCount();
    results_->insertRow(r);
    const QStringList cells = {QString::fromStdString(a.trainee), QString::fromStdString(a.trial),    QString::fromStdString(a.target),
                               QString::number(a.errorM, 'f', 1), QString::number(a.errorPx, 'f', 2), QString::number(a.timeS, 'f', 1),
                               QString::number(a.zoom, 'f', 2)};
    for (int c = 0; c < cells.size(); ++c) results_->setItem(r, c, new QTableWidgetItem(cells[c]));
    // The summary over the results file (every trainee so far), as `sarsnap-cli exercise score` prints it.
    try {
        const auto all = readResults(controller_->resultsJsonlPath().toStdString());
        QStringList lines;
        for (const auto& s : summarizeByTrainee(all))
            lines << tr("%1: answers %2, error median %3 m, p90 %4 m; time median %5 s")
                         .arg(QString::fromStdString(s.key))
                         .arg(s.answers)
                         .arg(s.medianErrorM, 0, 'f', 1)
                         .arg(s.p90ErrorM, 0, 'f', 1)
                         .arg(s.medianTimeS, 0, 'f', 1);
        for (const auto& s : summarizeByTrial(all))
            lines << tr("%1: answers %2, error median %3 m, p90 %4 m")
                         .arg(QString::fromStdString(s.key))
                         .arg(s.answers)
                         .arg(s.medianErrorM, 0, 'f', 1)
                         .arg(s.p90ErrorM, 0, 'f', 1);
        summary_->setText(lines.join('\n') + "\n" + tr("results: %1").arg(controller_->resultsCsvPath()));
    } catch (const std::exception& e) {
        summary_->setText(QString::fromStdString(e.what()));
    }
}

} // namespace sarsnap::app
