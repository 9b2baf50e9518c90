#pragma once
// The radar modes as the noise page lists them: per mode its sigma and threshold as the request
// would use them, and its description. Sigma and threshold are editable: the current mode's row
// edits the request's own noise values (params.noise.sigma, .threshold), another mode's row the
// request's copy of the mode table (radarModes, used once that mode is chosen and saved with a
// session). Values of the request rather than the mode file's are bold. A threshold shown for a
// mode that has none is core::kDefaultNoiseThreshold (core::noiseInUse), and entering that value
// there keeps "none". Every edit is offered as a candidate request through the workbench's
// commit; the rows follow the request in sync().
#include "FieldEditors.h"

#include <QAbstractTableModel>

#include <string>
#include <vector>

namespace sarsnap::app {

class RequestModel;

class RadarModeTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Mode, Sigma, Threshold, Description, Columns };

    RadarModeTableModel(RequestModel* model, FieldEditors::Commit commit, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    /// Sigma or threshold (grey levels; a number or text as typed, parsed as the kernel tables
    /// parse it): offered to the request; returns whether it was applied.
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

    /// The rows again from the request and the mode table.
    void sync();
    /// The row of the request's mode (there is always one: a mode the table lacks gets a row).
    int currentRow() const;
    /// Makes the row's mode the request's; returns whether applied (true when it already is).
    bool chooseMode(int row);

private:
    struct Row {
        std::string name, description;
        double sigma = 0, threshold = 0; ///< as shown: what the request would use for this mode
        double fileSigma = 0;            ///< the mode's own (for the current row's tooltip)
        bool current = false, boldSigma = false, boldThreshold = false;
    };
    std::vector<Row> rows() const;
    bool edit(int row, int column, double value);

    RequestModel* model_;
    FieldEditors::Commit commit_;
    std::vector<Row> rows_;
};

} // namespace sarsnap::app
