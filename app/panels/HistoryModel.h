#pragma once
// This session's snapshots as a list model: one row per geometry (scene, patch, ownship, scale,
// grid, preset and every stage's parameters up to blur), its noise, mode and seed variants kept
// under it, and no duplicates: a snapshot of a request already in the history adds nothing. The
// display gain is never part of an entry (it is applied live).
//
// Memory: the layers of a 1024 x 1024 snapshot take about 55 MB, so a long session cannot keep
// them all. Past a byte budget the least recently shown variants let go of their layers and keep
// their request, time, figures and thumbnail; recalling one re-runs its request, which gives the
// same bytes (the pipeline is deterministic). Entries restored after a crash start that way.
#include "sar/Snapshot.h"

#include <QAbstractListModel>
#include <QDateTime>
#include <QImage>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace sarsnap::app {

class HistoryModel : public QAbstractListModel {
    Q_OBJECT
public:
    enum Role { VariantCountRole = Qt::UserRole + 1, NumberRole };

    explicit HistoryModel(QObject* parent = nullptr);

    struct Variant {
        /// The layers; null once let go to the budget (or restored after a crash): recall re-runs.
        std::shared_ptr<const core::Snapshot> snapshot;
        core::SnapshotRequest request;
        QDateTime time;
        std::string key; ///< requestKey
        double totalMs = 0, sigma = 0, centerRangeM = 0;
        std::string paramsHash; ///< of the effective parameters (study/EffectPreset.h); empty when restored
        double bytes = 0;       ///< what its layers hold (the request's estimate)
        QImage thumbnail;       ///< null for a restored variant never rendered here
        std::uint64_t used = 0; ///< when it was last added or shown (larger = later)
    };
    struct Entry {
        int number = 0;       ///< #n in the order geometries were first made
        std::string geometry; ///< geometryKey
        std::vector<Variant> variants;
        int current = 0; ///< the variant shown for this row
        QImage thumbnail;
    };

    /// Adds a snapshot where it belongs; returns its row and variant, and whether it was new.
    struct Place {
        int row = -1, variant = -1;
        bool added = false;
    };
    Place add(std::shared_ptr<const core::Snapshot> snapshot, const QDateTime& time);
    /// Where the snapshot of `request` is (row -1 when absent).
    Place find(const core::SnapshotRequest& request) const;
    void clear();

    /// Bytes of layers the history may hold (default: kHistoryBudgetBytes in Settings.h).
    void setBudgetBytes(double bytes);
    double heldBytes() const;
    /// A variant known only by its request and figures (a session restored after a crash).
    Place addRestored(const core::SnapshotRequest& request, const QDateTime& time, double totalMs, double sigma, double centerRangeM,
                      int number);
    /// Gives a let-go variant its layers back (its request was re-run).
    void restoreLayers(int row, int v, std::shared_ptr<const core::Snapshot> snapshot);

    int rowCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;

    const Entry& entry(int row) const { return entries_.at(static_cast<std::size_t>(row)); }
    const Variant& variant(int row, int v) const { return entry(row).variants.at(static_cast<std::size_t>(v)); }
    void setCurrentVariant(int row, int v);
    /// "Ground map, sigma 10 (from mode), seed 1, 14:03:25".
    QString variantLabel(int row, int v) const;

private:
    /// Adds `v` where find() placed it (`at`: its geometry's row, or none).
    Place insert(Variant v, int number, Place at);
    void enforceBudget(int keepRow, int keepVariant);
    void touch(int row, int v);
    std::vector<Entry> entries_;
    int next_ = 1;
    double budgetBytes_;
    std::uint64_t clock_ = 0;
};

} // namespace sarsnap::app
