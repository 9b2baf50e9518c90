#pragma once
// A convolution kernel edited by hand: its size (rows x columns, limits given by the caller, who
// takes them from the request validation), a table of weights (row-major, as the request JSON
// stores them), a normalise button (weights scaled to sum to 1) and named presets. The editor
// holds no rules of its own: every edit is offered through kernelEdited() and the caller accepts
// it or calls setKernel() with the last good kernel (an entry that is not a number is offered as
// NaN, so the caller's validation names it).
#include <QString>
#include <QWidget>

#include <functional>
#include <vector>

class QComboBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace sarsnap::ui {

class KernelEditor : public QWidget {
    Q_OBJECT
public:
    explicit KernelEditor(QWidget* parent = nullptr);

    /// Largest size offered (rows, columns); from the request's field ranges.
    void setSizeLimits(int maxRows, int maxCols);
    /// Shows the kernel (weights row-major, rows * cols of them) without emitting.
    void setKernel(int rows, int cols, const std::vector<double>& weights);
    int rows() const { return rows_; }
    int cols() const { return cols_; }
    const std::vector<double>& weights() const { return weights_; }

    /// A named preset offered in the preset list: made for the size it returns.
    struct Preset {
        QString name;
        std::function<void(int& rows, int& cols, std::vector<double>& w)> make;
    };
    void setPresets(const std::vector<Preset>& presets);
    /// Applies preset `index` (as choosing it in the list does: emits kernelEdited()).
    void applyPreset(int index);
    /// Scales the weights to sum to 1 (emits kernelEdited(); nothing when they sum to 0).
    void normalise();
    /// Sets one weight (as typing it does: emits kernelEdited()).
    void editWeight(int row, int col, double value);
    /// Changes the size, keeping the overlapping weights and filling new cells with the mean of
    /// the old ones (emits kernelEdited()).
    void resize(int rows, int cols);

    QTableWidget* table() const { return table_; }
    QSpinBox* rowsSpin() const { return rowsSpin_; }
    QSpinBox* colsSpin() const { return colsSpin_; }
    QComboBox* presetCombo() const { return presets_; }
    QPushButton* normaliseButton() const { return normalise_; }

    /// Reads a weight as typed: a number (C or the user's locale), else NaN.
    static double parseWeight(const QString& text);

signals:
    void kernelEdited(int rows, int cols, const std::vector<double>& weights);

protected:
    void resizeEvent(QResizeEvent* e) override;

private:
    void fillTable();
    /// The table as tall as its rows, with room for the horizontal scroll bar only when the
    /// columns are wider than the table (which depends on the width the editor is given).
    void fitHeight();
    void offer(int rows, int cols, std::vector<double> w);

    int rows_ = 1, cols_ = 1;
    std::vector<double> weights_{1.0};
    std::vector<Preset> presetList_;
    QSpinBox *rowsSpin_ = nullptr, *colsSpin_ = nullptr;
    QTableWidget* table_ = nullptr;
    QComboBox* presets_ = nullptr;
    QPushButton* normalise_ = nullptr;
    QLabel* sum_ = nullptr;
};

} // namespace sarsnap::ui
