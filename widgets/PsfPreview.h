#pragma once
// The point-spread function of the squint blur: what a single bright pixel becomes under each
// kernel (the kernel normalised to sum 1, as sim_core's blur applies it), drawn as cells whose
// brightness is the weight, rows along range and columns along azimuth, with the kernel that
// applies at the current geometry framed.
#include <QString>
#include <QWidget>

#include <vector>

namespace sarsnap::ui {

class PsfPreview : public QWidget {
    Q_OBJECT
public:
    explicit PsfPreview(QWidget* parent = nullptr);
    /// Kernel 0 ("large", below the narrow threshold) and 1 ("small"); weights row-major.
    void setKernel(int which, int rows, int cols, const std::vector<double>& weights, const QString& title);
    /// Which kernel applies now: 0 large, 1 small, -1 none.
    void setActive(int which);
    int active() const { return active_; }
    /// The normalised weights drawn for kernel `which` (sum 1; empty when its sum is not positive).
    std::vector<double> normalised(int which) const;
    QSize sizeHint() const override { return {300, 150}; }

protected:
    void paintEvent(QPaintEvent*) override;

private:
    struct K {
        int rows = 0, cols = 0;
        std::vector<double> w;
        QString title;
    };
    K k_[2];
    int active_ = -1;
};

} // namespace sarsnap::ui
