#include "CurveEditor.h"

#include "KernelEditor.h"
#include "sar/Incidence.h"

#include <QComboBox>
#include <QGridLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QSignalBlocker>
#include <QTableWidget>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sarsnap::ui {

namespace {
const QColor kBack(40, 42, 46), kGrid(75, 78, 84), kCurve(250, 200, 70), kText(200, 200, 200);
}

CurveEditor::CurveEditor(QWidget* parent) : QWidget(parent)
{
    auto* g = new QGridLayout(this);
    g->setContentsMargins(0, 0, 0, 0);
    presets_ = new QComboBox(this);
    presets_->addItem(tr("Presets…"));
    presets_->addItem(tr("linear in incidence angle"), "linear");
    presets_->addItem(tr("sqrt (default)"), "sqrt");
    presets_->addItem(tr("report's PROM (8-bit, accentuates small angles)"), "report");
    presets_->addItem(tr("cos-law (I.N)"), "cos-law");
    presets_->addItem(tr("Lambert-like (I.N²)"), "lambert");
    presets_->setToolTip(tr("Replace the TLU by a preset"));
    plot_ = new CurvePlot(this);
    plot_->setToolTip(tr("The TLU: k2 I.N across (0..1), the table's value up. Drag a point to change it."));
    grazing_ = new GrazingPlot(this);
    grazing_->setToolTip(tr("Resulting brightness Ro/Ri = k1 + TLU(k2 sin(grazing)) on flat ground, against grazing angle"));
    table_ = new QTableWidget(this);
    table_->setColumnCount(2);
    table_->setHorizontalHeaderLabels({tr("input"), tr("value")});
    table_->verticalHeader()->setVisible(false);
    table_->verticalHeader()->setDefaultSectionSize(20);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setColumnWidth(0, 60);
    table_->setMinimumWidth(140);
    table_->setMaximumWidth(180);
    g->addWidget(presets_, 0, 0, 1, 2);
    g->addWidget(new QLabel(tr("TLU (drag the points)"), this), 1, 0);
    g->addWidget(plot_, 2, 0);
    g->addWidget(new QLabel(tr("Brightness against grazing angle"), this), 3, 0);
    g->addWidget(grazing_, 4, 0);
    g->addWidget(table_, 1, 1, 4, 1);
    g->setColumnStretch(0, 1);
    g->setRowStretch(2, 3);
    g->setRowStretch(4, 2);

    connect(presets_, &QComboBox::activated, this, [this](int i) {
        if (i > 0) applyPreset(presets_->itemData(i).toString());
        QSignalBlocker b(presets_);
        presets_->setCurrentIndex(0);
    });
    connect(plot_, &CurvePlot::dragged, this, &CurveEditor::editValue);
    connect(table_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
        if (item->column() == 1) editValue(item->row(), KernelEditor::parseWeight(item->text()));
    });
    setCurve(preset("sqrt"));
}

void CurveEditor::setCurve(const std::vector<double>& values)
{
    values_ = values;
    plot_->setValues(values_);
    grazing_->setCurve(values_, k1_, k2_);
    fillTable();
}

void CurveEditor::setIllumination(double k1, double k2)
{
    k1_ = k1;
    k2_ = k2;
    grazing_->setCurve(values_, k1_, k2_);
}

QStringList CurveEditor::presetNames() { return {"linear", "sqrt", "report", "cos-law", "lambert"}; }

std::vector<double> CurveEditor::preset(const QString& name, int entries)
{
    std::vector<double> t(static_cast<std::size_t>(std::max(2, entries)));
    const double n = static_cast<double>(t.size() - 1);
    for (std::size_t i = 0; i < t.size(); ++i) {
        const double x = static_cast<double>(i) / n;                              // k2 I.N, the cosine of the incidence angle
        if (name == "linear") t[i] = 1.0 - std::acos(x) / (std::numbers::pi / 2); // linear in the angle
        else if (name == "sqrt") t[i] = std::sqrt(x);
        // The report gives no values, only that the PROM "can be adjusted to accentuate small
        // angles": a cube root held in 8 bits, as a PROM would.
        else if (name == "report") t[i] = std::round(255.0 * std::cbrt(x)) / 255.0;
        else if (name == "cos-law") t[i] = x;
        else if (name == "lambert") t[i] = x * x; // Lambert's law for backscatter: cos^2
        else return {};
    }
    return t;
}

void CurveEditor::applyPreset(const QString& name)
{
    std::vector<double> t = preset(name, static_cast<int>(values_.size()));
    if (!t.empty()) offer(std::move(t));
}

void CurveEditor::editValue(int index, double value)
{
    if (index < 0 || index >= static_cast<int>(values_.size())) return;
    std::vector<double> v = values_;
    v[static_cast<std::size_t>(index)] = value;
    offer(std::move(v));
}

double CurveEditor::brightnessAt(const std::vector<double>& tlu, double k1, double k2, double grazingDeg)
{
    return k1 + core::lookupTlu(tlu, k2 * std::sin(grazingDeg * std::numbers::pi / 180.0));
}

void CurveEditor::offer(std::vector<double> v)
{
    setCurve(v);
    emit curveEdited(v);
}

void CurveEditor::fillTable()
{
    QSignalBlocker b(table_);
    table_->setRowCount(static_cast<int>(values_.size()));
    const double n = std::max<double>(1.0, static_cast<double>(values_.size()) - 1);
    for (int i = 0; i < static_cast<int>(values_.size()); ++i) {
        auto* in = new QTableWidgetItem(QString::number(i / n, 'f', 4));
        in->setFlags(Qt::ItemIsEnabled);
        table_->setItem(i, 0, in);
        auto* val = new QTableWidgetItem(QString::number(values_[static_cast<std::size_t>(i)], 'g', 6));
        val->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        table_->setItem(i, 1, val);
    }
}

// ---- CurvePlot

CurvePlot::CurvePlot(QWidget* parent) : QWidget(parent) { setMinimumSize(200, 140); }

void CurvePlot::setValues(const std::vector<double>& v)
{
    v_ = v;
    update();
}

QRectF CurvePlot::area() const { return QRectF(rect()).adjusted(34, 8, -10, -22); }

double CurvePlot::yMax() const
{
    if (drag_ >= 0) return dragYMax_; // the scale holds still while a point is dragged
    double m = 1.0;
    for (double x : v_)
        if (std::isfinite(x)) m = std::max(m, x);
    return std::ceil(m * 4) / 4;
}

QPointF CurvePlot::pointOf(int i) const
{
    const QRectF a = area();
    const double n = std::max<double>(1.0, static_cast<double>(v_.size()) - 1);
    const double y = std::isfinite(v_[static_cast<std::size_t>(i)]) ? v_[static_cast<std::size_t>(i)] : 0.0;
    return {a.left() + a.width() * i / n, a.bottom() - a.height() * std::clamp(y / yMax(), 0.0, 1.0)};
}

double CurvePlot::valueAtY(double y) const
{
    const QRectF a = area();
    return std::max(0.0, (a.bottom() - y) / a.height() * yMax());
}

void CurvePlot::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.fillRect(rect(), kBack);
    const QRectF a = area();
    p.setPen(kGrid);
    p.drawRect(a);
    const double ym = yMax();
    p.setPen(kText);
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * 0.85);
    p.setFont(f);
    for (int k = 0; k <= 4; ++k) {
        const double y = a.bottom() - a.height() * k / 4;
        p.setPen(kGrid);
        p.drawLine(QPointF(a.left(), y), QPointF(a.right(), y));
        p.setPen(kText);
        p.drawText(QRectF(0, y - 8, a.left() - 4, 16), Qt::AlignRight | Qt::AlignVCenter, QString::number(ym * k / 4, 'g', 3));
        const double x = a.left() + a.width() * k / 4;
        p.drawText(QRectF(x - 20, a.bottom() + 3, 40, 16), Qt::AlignCenter, QString::number(k / 4.0, 'g', 2));
    }
    if (v_.size() < 2) return;
    p.setRenderHint(QPainter::Antialiasing);
    QPainterPath path(pointOf(0));
    for (int i = 1; i < static_cast<int>(v_.size()); ++i) path.lineTo(pointOf(i));
    p.setPen(QPen(kCurve, 2));
    p.drawPath(path);
    p.setBrush(kCurve);
    p.setPen(Qt::NoPen);
    const double r = v_.size() > 64 ? 1.5 : 3.5;
    for (int i = 0; i < static_cast<int>(v_.size()); ++i) p.drawEllipse(pointOf(i), r, r);
}

void CurvePlot::mousePressEvent(QMouseEvent* e)
{
    if (v_.empty()) return;
    int best = -1;
    double bestD = 1e9;
    for (int i = 0; i < static_cast<int>(v_.size()); ++i) {
        const double d = std::abs(pointOf(i).x() - e->position().x());
        if (d < bestD) {
            bestD = d;
            best = i;
        }
    }
    dragYMax_ = yMax();
    drag_ = best;
    emit dragged(drag_, valueAtY(e->position().y()));
}

void CurvePlot::mouseMoveEvent(QMouseEvent* e)
{
    if (drag_ >= 0) emit dragged(drag_, valueAtY(e->position().y()));
}

void CurvePlot::mouseReleaseEvent(QMouseEvent*)
{
    drag_ = -1;
    update();
}

// ---- GrazingPlot

GrazingPlot::GrazingPlot(QWidget* parent) : QWidget(parent) { setMinimumSize(200, 100); }

void GrazingPlot::setCurve(const std::vector<double>& tlu, double k1, double k2)
{
    tlu_ = tlu;
    k1_ = k1;
    k2_ = k2;
    update();
}

void GrazingPlot::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.fillRect(rect(), kBack);
    const QRectF a = QRectF(rect()).adjusted(34, 8, -10, -22);
    p.setPen(kGrid);
    p.drawRect(a);
    bool ok = tlu_.size() >= 2;
    for (double x : tlu_) ok = ok && std::isfinite(x);
    std::vector<double> b;
    double m = 1.0;
    if (ok)
        for (int d = 0; d <= 90; ++d) {
            b.push_back(CurveEditor::brightnessAt(tlu_, k1_, k2_, d));
            m = std::max(m, b.back());
        }
    m = std::ceil(m * 2) / 2;
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * 0.85);
    p.setFont(f);
    for (int k = 0; k <= 3; ++k) {
        const double x = a.left() + a.width() * k / 3;
        p.setPen(kText);
        p.drawText(QRectF(x - 20, a.bottom() + 3, 40, 16), Qt::AlignCenter, QString::fromUtf8("%1°").arg(30 * k));
    }
    for (int k = 0; k <= 2; ++k) {
        const double y = a.bottom() - a.height() * k / 2;
        p.setPen(kText);
        p.drawText(QRectF(0, y - 8, a.left() - 4, 16), Qt::AlignRight | Qt::AlignVCenter, QString::number(m * k / 2, 'g', 3));
    }
    if (b.empty()) return;
    p.setRenderHint(QPainter::Antialiasing);
    QPainterPath path;
    for (int d = 0; d <= 90; ++d) {
        const QPointF pt(a.left() + a.width() * d / 90.0, a.bottom() - a.height() * b[static_cast<std::size_t>(d)] / m);
        if (d == 0) path.moveTo(pt);
        else path.lineTo(pt);
    }
    p.setPen(QPen(QColor(120, 200, 255), 2));
    p.drawPath(path);
}

} // namespace sarsnap::ui
