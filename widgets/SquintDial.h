#pragma once
// Which blur kernel applies at the current geometry: a quarter dial of squint 0..90 degrees
// (0 along the heading, 90 broadside, as PatchGeometry::squintDeg folds it) split at the two thresholds into the large
// kernel, the small kernel and no blur, with a needle at the current squint.
#include <QWidget>

namespace sarsnap::ui {

class SquintDial : public QWidget {
    Q_OBJECT
public:
    explicit SquintDial(QWidget* parent = nullptr);
    /// Thresholds in degrees: large kernel below `narrowBelowDeg`, none above `noneAboveDeg`.
    void setThresholds(double narrowBelowDeg, double noneAboveDeg);
    /// The current squint, degrees 0..90 (PatchGeometry::squintDeg); NaN: no geometry yet.
    void setSquint(double squintDeg);
    double foldedSquintDeg() const { return folded_; }
    /// 0 large, 1 small, -1 none, for the squint shown (NaN: -2).
    int regime() const;
    QSize sizeHint() const override { return {200, 150}; }

protected:
    void paintEvent(QPaintEvent*) override;

private:
    double narrow_ = 15, none_ = 60, folded_ = 0;
    bool hasSquint_ = false;
};

} // namespace sarsnap::ui
