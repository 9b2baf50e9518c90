#include "panels/HistoryModel.h"

#include "base/Units.h"
#include "study/EffectPreset.h"
#include "Labels.h"
#include "RequestModel.h"
#include "Settings.h"
#include "SnapshotController.h"

#include <QIcon>
#include <QLocale>
#include <QPixmap>

#include <cmath>

namespace sarsnap::app {

namespace {
/// Shown for a restored variant that has not been re-made yet.
QImage placeholderThumbnail()
{
    QImage img(56, 56, QImage::Format_Grayscale8);
    img.fill(96);
    return img;
}

QImage thumbnailOf(const cv::Mat& image8)
{
    const QImage img(image8.data, image8.cols, image8.rows, static_cast<int>(image8.step), QImage::Format_Grayscale8);
    return img.scaled(56, 56, Qt::KeepAspectRatio, Qt::SmoothTransformation);
}
} // namespace

HistoryModel::HistoryModel(QObject* parent) : QAbstractListModel(parent), budgetBytes_(settings::kHistoryBudgetBytes) {}

HistoryModel::Place HistoryModel::find(const core::SnapshotRequest& request) const
{
    const std::string g = geometryKey(request), k = requestKey(request);
    for (std::size_t r = 0; r < entries_.size(); ++r) {
        if (entries_[r].geometry != g) continue;
        for (std::size_t v = 0; v < entries_[r].variants.size(); ++v)
            if (entries_[r].variants[v].key == k) return {static_cast<int>(r), static_cast<int>(v), false};
        return {static_cast<int>(r), -1, false};
    }
    return {};
}

HistoryModel::Place HistoryModel::add(std::shared_ptr<const core::Snapshot> snapshot, const QDateTime& time)
{
    Place at = find(snapshot->request);
    if (at.row >= 0 && at.variant >= 0) {
        // Identical request: nothing new, but a let-go variant gets its layers back.
        Variant& v = entries_[static_cast<std::size_t>(at.row)].variants[static_cast<std::size_t>(at.variant)];
        if (!v.snapshot) restoreLayers(at.row, at.variant, snapshot);
        setCurrentVariant(at.row, at.variant);
        return at;
    }
    Variant v;
    v.request = snapshot->request;
    v.time = time;
    v.key = requestKey(snapshot->request);
    v.totalMs = snapshot->totalMs;
    v.sigma = snapshot->sigma;
    v.paramsHash = core::snapshotParamsHash(*snapshot);
    v.centerRangeM = snapshot->geometry->centerRangeM();
    v.bytes = SnapshotController::estimate(snapshot->request).bytes;
    v.thumbnail = thumbnailOf(snapshot->image);
    v.snapshot = std::move(snapshot);
    return insert(std::move(v), 0, at);
}

HistoryModel::Place HistoryModel::addRestored(const core::SnapshotRequest& request, const QDateTime& time, double totalMs, double sigma,
                                              double centerRangeM, int number)
{
    Place at = find(request);
    if (at.row >= 0 && at.variant >= 0) return at;
    Variant v;
    v.request = request;
    v.time = time;
    v.key = requestKey(request);
    v.totalMs = totalMs;
    v.sigma = sigma;
    v.centerRangeM = centerRangeM;
    return insert(std::move(v), number, at);
}

HistoryModel::Place HistoryModel::insert(Variant v, int number, Place at)
{
    if (at.row >= 0) {
        Entry& e = entries_[static_cast<std::size_t>(at.row)];
        e.variants.push_back(std::move(v));
        at.variant = static_cast<int>(e.variants.size()) - 1;
        at.added = true;
        setCurrentVariant(at.row, at.variant);
        enforceBudget(at.row, at.variant);
        return at;
    }
    const int row = static_cast<int>(entries_.size());
    beginInsertRows({}, row, row);
    Entry e;
    e.number = number > 0 ? number : next_;
    next_ = std::max(next_, e.number) + 1;
    e.geometry = geometryKey(v.request);
    e.thumbnail = v.thumbnail.isNull() ? placeholderThumbnail() : v.thumbnail;
    e.variants.push_back(std::move(v));
    entries_.push_back(std::move(e));
    endInsertRows();
    touch(row, 0);
    enforceBudget(row, 0);
    return {row, 0, true};
}

void HistoryModel::restoreLayers(int row, int v, std::shared_ptr<const core::Snapshot> snapshot)
{
    Variant& var = entries_.at(static_cast<std::size_t>(row)).variants.at(static_cast<std::size_t>(v));
    var.bytes = SnapshotController::estimate(snapshot->request).bytes;
    var.totalMs = snapshot->totalMs;
    var.thumbnail = thumbnailOf(snapshot->image);
    var.snapshot = std::move(snapshot);
    setCurrentVariant(row, v);
    enforceBudget(row, v);
}

void HistoryModel::setBudgetBytes(double bytes)
{
    budgetBytes_ = bytes;
    enforceBudget(-1, -1);
}

double HistoryModel::heldBytes() const
{
    double sum = 0;
    for (const Entry& e : entries_)
        for (const Variant& v : e.variants)
            if (v.snapshot) sum += v.bytes;
    return sum;
}

void HistoryModel::touch(int row, int v)
{
    entries_.at(static_cast<std::size_t>(row)).variants.at(static_cast<std::size_t>(v)).used = ++clock_;
}

void HistoryModel::enforceBudget(int keepRow, int keepVariant)
{
    // Least recently used first; the variant just added or shown always keeps its layers.
    for (double held = heldBytes(); held > budgetBytes_;) {
        Variant* oldest = nullptr;
        for (std::size_t r = 0; r < entries_.size(); ++r)
            for (std::size_t i = 0; i < entries_[r].variants.size(); ++i) {
                Variant& v = entries_[r].variants[i];
                if (!v.snapshot || (static_cast<int>(r) == keepRow && static_cast<int>(i) == keepVariant)) continue;
                if (!oldest || v.used < oldest->used) oldest = &v;
            }
        if (!oldest) return;
        held -= oldest->bytes;
        oldest->snapshot.reset();
    }
}

void HistoryModel::clear()
{
    beginResetModel();
    entries_.clear();
    next_ = 1;
    endResetModel();
}

void HistoryModel::setCurrentVariant(int row, int v)
{
    Entry& e = entries_.at(static_cast<std::size_t>(row));
    if (v < 0 || v >= static_cast<int>(e.variants.size())) return;
    e.current = v;
    const QImage& t = e.variants[static_cast<std::size_t>(v)].thumbnail;
    e.thumbnail = t.isNull() ? placeholderThumbnail() : t;
    touch(row, v);
    const QModelIndex i = index(row);
    emit dataChanged(i, i);
}

int HistoryModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : static_cast<int>(entries_.size()); }

QString HistoryModel::variantLabel(int row, int v) const
{
    const Variant& var = variant(row, v);
    const core::SnapshotRequest& r = var.request;
    const QString sigma =
        r.params.noise.sigma < 0 ? tr("σ %1 (from mode)").arg(Labels::num(var.sigma, 1)) : tr("σ %1").arg(Labels::num(var.sigma, 1));
    QString label = tr("%1, %2, seed %3, %4").arg(Labels::mode(r.mode), sigma).arg(r.seed).arg(var.time.toString("HH:mm:ss"));
    // The workbench's preset and the hash of the effective parameters.
    if (!r.preset.empty()) label += tr(", preset %1").arg(QString::fromStdString(r.preset));
    if (!var.paramsHash.empty()) label += tr(", params %1").arg(QString::fromStdString(var.paramsHash));
    return label;
}

QVariant HistoryModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() >= static_cast<int>(entries_.size())) return {};
    const Entry& e = entries_[static_cast<std::size_t>(index.row())];
    const Variant& v = e.variants[static_cast<std::size_t>(e.current)];
    const core::SnapshotRequest& r = v.request;
    switch (role) {
    case Qt::DisplayRole: {
        const QString time = e.variants.front().time.toString("HH:mm:ss");
        QString line2 = tr("%1 · %2 · %3")
                            .arg(Labels::nmi(r.patch.scaleNmi), Labels::feet(r.patch.ownship.altFt),
                                 tr("hdg %1").arg(Labels::degrees(r.patch.ownship.headingDeg, 0)));
        QString line3 = tr("%1 at %2").arg(Labels::mode(r.mode), Labels::nmi(std::round(core::mToNmi(v.centerRangeM) * 10) / 10));
        if (e.variants.size() > 1) line3 += tr(" · %n variants", nullptr, static_cast<int>(e.variants.size()));
        return tr("#%1 %2").arg(e.number).arg(time) + "\n" + line2 + "\n" + line3;
    }
    case Qt::DecorationRole: return QIcon(QPixmap::fromImage(e.thumbnail));
    case Qt::ToolTipRole: {
        QString tip = tr("Patch %1, %2; grid %3; %4 preset; %5 ms")
                          .arg(Labels::num(r.patch.center.latDeg, 5), Labels::num(r.patch.center.lonDeg, 5))
                          .arg(r.patch.grid)
                          .arg(Labels::fidelity(r.fidelity))
                          .arg(Labels::num(v.totalMs, 0));
        if (!v.snapshot) tip += "\n" + tr("Not held in memory: selecting it re-makes it (same image)");
        for (int i = 0; i < static_cast<int>(e.variants.size()); ++i) tip += "\n  " + variantLabel(index.row(), i);
        return tip;
    }
    case VariantCountRole: return static_cast<int>(e.variants.size());
    case NumberRole: return e.number;
    default: return {};
    }
}

} // namespace sarsnap::app
