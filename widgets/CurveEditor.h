#pragma once
// The incidence TLU edited as a curve: its entries (values at equally spaced inputs over 0..1,
// linear in between, as sim_core's lookupTlu reads them) as control points dragged up and down
// on a plot, beside a table of the same values; named presets; and, under it, the brightness it
// gives against grazing angle on flat ground (Ro / Ri = k1 + TLU(k2 sin grazing), since I.N is
// the sine of the grazing angle there). Like the kernel editor it holds no rules: every edit is
// offered through curveEdited() and the caller accepts it or puts the last good curve back.
#include <QString>
#include <QWidget>

#include <vector>

class QComboBox;
class QTableWidget;

namespace sarsnap::ui {

class CurvePlot;
class GrazingPlot;

class CurveEditor : public QWidget {
    Q_OBJECT
public:
    explicit CurveEditor(QWidget* parent = nullptr);

    /// Shows the curve without emitting.
    void setCurve(const std::vector<double>& values);
    const std::vector<double>& curve() const { return values_; }
    /// k1 and k2 for the grazing-angle plot.
    void setIllumination(double k1, double k2);

    /// The presets, by name: "linear" (in incidence angle), "sqrt" (the default), "report"
    /// (an 8-bit PROM accentuating small I.N), "cos-law" (I.N), "lambert" (I.N squared).
    static QStringList presetNames();
    /// The preset's 33 entries (empty for an unknown name).
    static std::vector<double> preset(const QString& name, int entries = 33);
    /// Applies a preset as choosing it does (emits curveEdited()).
    void applyPreset(const QString& name);
    /// Sets one entry as typing or dragging it does (emits curveEdited()).
    void editValue(int index, double value);

    /// Brightness factor k1 + TLU(k2 sin(grazing)) for a curve (grazing in degrees).
    static double brightnessAt(const std::vector<double>& tlu, double k1, double k2, double grazingDeg);

    QTableWidget* table() const { return table_; }
    QComboBox* presetCombo() const { return presets_; }
    CurvePlot* plot() const { return plot_; }
    GrazingPlot* grazingPlot() const { return grazing_; }

signals:
    void curveEdited(const std::vector<double>& values);

private:
    void fillTable();
    void offer(std::vector<double> v);

    std::vector<double> values_;
    double k1_ = 0.3, k2_ = 1.0;
    CurvePlot* plot_ = nullptr;
    GrazingPlot* grazing_ = nullptr;
    QTableWidget* table_ = nullptr;
    QComboBox* presets_ = nullptr;
};

/// The TLU plot with draggable points (input across, value up).
class CurvePlot : public QWidget {
    Q_OBJECT
public:
    explicit CurvePlot(QWidget* parent = nullptr);
    void setValues(const std::vector<double>& v);
    /// Widget position of entry i, and the entry and value under a widget position.
    QPointF pointOf(int i) const;
    double valueAtY(double y) const;
    QSize sizeHint() const override { return {260, 180}; }

signals:
    void dragged(int index, double value);

protected:
    void paintEvent(QPaintEvent*) override;
    void mousePressEvent(QMouseEvent*) override;
    void mouseMoveEvent(QMouseEvent*) override;
    void mouseReleaseEvent(QMouseEvent*) override;

private:
    QRectF area() const;
    double yMax() const;
    std::vector<double> v_;
    int drag_ = -1;
    double dragYMax_ = 1;
};

/// Brightness against grazing angle (0..90 degrees across).
class GrazingPlot : public QWidget {
    Q_OBJECT
public:
    explicit GrazingPlot(QWidget* parent = nullptr);
    void setCurve(const std::vector<double>& tlu, double k1, double k2);
    QSize sizeHint() const override { return {260, 130}; }

protected:
    void paintEvent(QPaintEvent*) override;

private:
    std::vector<double> tlu_;
    double k1_ = 0.3, k2_ = 1;
};

} // namespace sarsnap::ui
