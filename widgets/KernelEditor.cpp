#include "KernelEditor.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QResizeEvent>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>
#include <limits>
#include <numeric>

namespace sarsnap::ui {

KernelEditor::KernelEditor(QWidget* parent) : QWidget(parent)
{
    auto* v = new QVBoxLayout(this);
    v->setContentsMargins(0, 0, 0, 0);
    auto* top = new QHBoxLayout;
    rowsSpin_ = new QSpinBox(this);
    colsSpin_ = new QSpinBox(this);
    rowsSpin_->setRange(1, 9);
    colsSpin_->setRange(1, 15);
    rowsSpin_->setToolTip(tr("Rows (along range)"));
    colsSpin_->setToolTip(tr("Columns (along azimuth)"));
    top->addWidget(new QLabel(tr("Size"), this));
    top->addWidget(rowsSpin_);
    top->addWidget(new QLabel(QStringLiteral("×"), this));
    top->addWidget(colsSpin_);
    presets_ = new QComboBox(this);
    presets_->setToolTip(tr("Replace the kernel by a preset"));
    // It shows "Presets…" when closed; the popup is as wide as its longest name, so the box need
    // not be, and the editor fits a narrow page.
    presets_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    presets_->setMinimumContentsLength(10);
    top->addWidget(presets_, 1);
    normalise_ = new QPushButton(tr("Normalise"), this);
    normalise_->setToolTip(tr("Scale the weights so that they sum to 1"));
    top->addWidget(normalise_);
    v->addLayout(top);
    table_ = new QTableWidget(this);
    table_->horizontalHeader()->setDefaultSectionSize(54);
    table_->verticalHeader()->setDefaultSectionSize(22);
    table_->horizontalHeader()->setMinimumSectionSize(30);
    table_->setMinimumHeight(80);
    v->addWidget(table_, 1);
    sum_ = new QLabel(this);
    v->addWidget(sum_);

    connect(rowsSpin_, &QSpinBox::valueChanged, this, [this](int r) { resize(r, cols_); });
    connect(colsSpin_, &QSpinBox::valueChanged, this, [this](int c) { resize(rows_, c); });
    connect(normalise_, &QPushButton::clicked, this, &KernelEditor::normalise);
    connect(presets_, &QComboBox::activated, this, [this](int i) {
        if (i > 0) applyPreset(i - 1);
        QSignalBlocker b(presets_);
        presets_->setCurrentIndex(0);
    });
    connect(table_, &QTableWidget::itemChanged, this,
            [this](QTableWidgetItem* item) { editWeight(item->row(), item->column(), parseWeight(item->text())); });
    setPresets({});
    fillTable();
}

void KernelEditor::setSizeLimits(int maxRows, int maxCols)
{
    QSignalBlocker a(rowsSpin_), b(colsSpin_);
    rowsSpin_->setMaximum(maxRows);
    colsSpin_->setMaximum(maxCols);
}

void KernelEditor::setKernel(int rows, int cols, const std::vector<double>& weights)
{
    rows_ = rows;
    cols_ = cols;
    weights_ = weights;
    QSignalBlocker a(rowsSpin_), b(colsSpin_);
    rowsSpin_->setValue(rows);
    colsSpin_->setValue(cols);
    fillTable();
}

void KernelEditor::setPresets(const std::vector<Preset>& presets)
{
    presetList_ = presets;
    QSignalBlocker b(presets_);
    presets_->clear();
    presets_->addItem(tr("Presets…"));
    for (const Preset& p : presets) presets_->addItem(p.name);
    presets_->setEnabled(!presets.empty());
}

void KernelEditor::applyPreset(int index)
{
    if (index < 0 || index >= static_cast<int>(presetList_.size())) return;
    int r = rows_, c = cols_;
    std::vector<double> w;
    presetList_[index].make(r, c, w);
    offer(r, c, std::move(w));
}

void KernelEditor::normalise()
{
    const double sum = std::accumulate(weights_.begin(), weights_.end(), 0.0);
    if (!(std::abs(sum) > 0) || !std::isfinite(sum)) return;
    std::vector<double> w = weights_;
    for (double& x : w) x /= sum;
    offer(rows_, cols_, std::move(w));
}

void KernelEditor::editWeight(int row, int col, double value)
{
    if (row < 0 || row >= rows_ || col < 0 || col >= cols_) return;
    std::vector<double> w = weights_;
    w[static_cast<std::size_t>(row) * cols_ + col] = value;
    offer(rows_, cols_, std::move(w));
}

void KernelEditor::resize(int rows, int cols)
{
    if (rows == rows_ && cols == cols_) return;
    double mean = 0;
    for (double x : weights_) mean += x;
    mean = weights_.empty() ? 1.0 : mean / static_cast<double>(weights_.size());
    std::vector<double> w(static_cast<std::size_t>(rows) * cols, mean);
    for (int r = 0; r < std::min(rows, rows_); ++r)
        for (int c = 0; c < std::min(cols, cols_); ++c)
            w[static_cast<std::size_t>(r) * cols + c] = weights_[static_cast<std::size_t>(r) * cols_ + c];
    offer(rows, cols, std::move(w));
}

double KernelEditor::parseWeight(const QString& text)
{
    bool ok = false;
    double v = text.trimmed().toDouble(&ok);
    if (!ok) v = QLocale().toDouble(text.trimmed(), &ok);
    return ok ? v : std::numeric_limits<double>::quiet_NaN();
}

void KernelEditor::offer(int rows, int cols, std::vector<double> w)
{
    // Shown as offered; the caller puts back the last good kernel when it refuses this one.
    setKernel(rows, cols, w);
    emit kernelEdited(rows, cols, w);
}

void KernelEditor::fillTable()
{
    QSignalBlocker b(table_);
    table_->setRowCount(rows_);
    table_->setColumnCount(cols_);
    double sum = 0;
    for (int r = 0; r < rows_; ++r)
        for (int c = 0; c < cols_; ++c) {
            const std::size_t i = static_cast<std::size_t>(r) * cols_ + c;
            const double x = i < weights_.size() ? weights_[i] : 0.0;
            sum += x;
            // Four digits fit the cell; the tooltip has the full value (an untouched cell keeps it).
            auto* item = new QTableWidgetItem(QString::number(x, 'g', 4));
            item->setToolTip(QString::number(x, 'g', 17));
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            table_->setItem(r, c, item);
        }
    // Columns as wide as their numbers, the table as tall as its rows (no empty area under it).
    table_->resizeColumnsToContents();
    fitHeight();
    sum_->setText(tr("%1 × %2 weights, sum %3").arg(rows_).arg(cols_).arg(QString::number(sum, 'g', 6)));
}

void KernelEditor::resizeEvent(QResizeEvent* e)
{
    QWidget::resizeEvent(e);
    fitHeight();
}

void KernelEditor::fitHeight()
{
    // The table spans the editor's width (no margins).
    const int columns = table_->horizontalHeader()->length() + table_->verticalHeader()->sizeHint().width() + 2 * table_->frameWidth();
    const int bar = columns > width() ? table_->horizontalScrollBar()->sizeHint().height() : 4;
    const int h =
        table_->horizontalHeader()->height() + rows_ * table_->verticalHeader()->defaultSectionSize() + 2 * table_->frameWidth() + bar;
    if (table_->height() != h) table_->setFixedHeight(h);
}

} // namespace sarsnap::ui
