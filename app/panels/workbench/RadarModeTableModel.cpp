#include "RadarModeTableModel.h"

#include "KernelEditor.h"
#include "RequestModel.h"

#include <QFont>

#include <algorithm>

namespace sarsnap::app {

RadarModeTableModel::RadarModeTableModel(RequestModel* model, FieldEditors::Commit commit, QObject* parent)
    : QAbstractTableModel(parent), model_(model), commit_(std::move(commit))
{
    rows_ = rows();
}

std::vector<RadarModeTableModel::Row> RadarModeTableModel::rows() const
{
    const core::SnapshotRequest& r = model_->request();
    std::vector<core::RadarMode> list;
    if (const core::RadarModeTable* t = model_->modeTable()) {
        core::RadarModeTable withRequest = *t;
        try {
            withRequest = t->withValues(r.radarModes);
        } catch (const std::exception&) { // a mode the table lacks: refused by the validation already
        }
        for (const auto& [name, m] : withRequest.modes()) list.push_back(m);
    }
    if (std::none_of(list.begin(), list.end(), [&](const core::RadarMode& m) { return m.name == r.mode; }))
        list.push_back(core::RadarMode{r.mode, model_->sigmaInUse(), -1, tr("(not in the mode table)").toStdString()});
    std::vector<Row> out;
    for (const core::RadarMode& m : list) {
        Row row;
        row.name = m.name;
        row.description = m.description;
        row.current = m.name == r.mode;
        row.fileSigma = m.sigma;
        row.sigma = row.current ? model_->sigmaInUse() : m.sigma;
        row.threshold = row.current ? model_->thresholdInUse() : core::noiseInUse(-1, -1, m).threshold;
        if (row.current) {
            row.boldSigma = !model_->sigmaFromMode();
            row.boldThreshold = !model_->thresholdFromMode();
        } else {
            row.boldSigma = row.boldThreshold = r.radarModes.count(m.name) > 0;
        }
        out.push_back(std::move(row));
    }
    return out;
}

void RadarModeTableModel::sync()
{
    std::vector<Row> next = rows();
    const bool sameModes = next.size() == rows_.size() &&
                           std::equal(next.begin(), next.end(), rows_.begin(), [](const Row& a, const Row& b) { return a.name == b.name; });
    if (!sameModes) {
        // Only a mode table or a mode the table lacks changes the rows: a reset is rare.
        beginResetModel();
        rows_ = std::move(next);
        endResetModel();
        return;
    }
    // The same modes: values only, so that an editor open on a cell (this runs inside setData)
    // is not pulled from under the view.
    rows_ = std::move(next);
    if (!rows_.empty()) emit dataChanged(index(0, 0), index(rowCount() - 1, Columns - 1));
}

int RadarModeTableModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : static_cast<int>(rows_.size()); }

int RadarModeTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : Columns; }

int RadarModeTableModel::currentRow() const
{
    for (std::size_t i = 0; i < rows_.size(); ++i)
        if (rows_[i].current) return static_cast<int>(i);
    return -1;
}

QVariant RadarModeTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return QAbstractTableModel::headerData(section, orientation, role);
    switch (section) {
    case Mode: return tr("mode");
    case Sigma: return tr("sigma");
    case Threshold: return tr("threshold");
    case Description: return tr("description");
    default: return {};
    }
}

Qt::ItemFlags RadarModeTableModel::flags(const QModelIndex& index) const
{
    if (!index.isValid()) return Qt::NoItemFlags;
    Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    if (index.column() == Sigma || index.column() == Threshold) f |= Qt::ItemIsEditable;
    return f;
}

QVariant RadarModeTableModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount() || index.column() >= Columns) return {};
    const Row& row = rows_[static_cast<std::size_t>(index.row())];
    const int col = index.column();
    switch (role) {
    case Qt::DisplayRole:
    case Qt::EditRole:
        switch (col) {
        case Mode: return QString::fromStdString(row.name);
        case Sigma: return QString::number(row.sigma, 'g', 6);
        case Threshold: return QString::number(row.threshold, 'g', 6);
        case Description: return QString::fromStdString(row.description);
        }
        return {};
    case Qt::TextAlignmentRole:
        if (col == Sigma || col == Threshold) return QVariant::fromValue(Qt::Alignment(Qt::AlignRight | Qt::AlignVCenter));
        return {};
    case Qt::FontRole: {
        // The current mode by name; values that are the request's own rather than the file's.
        const bool bold = (col == Mode && row.current) || (col == Sigma && row.boldSigma) || (col == Threshold && row.boldThreshold);
        if (!bold) return {};
        QFont f;
        f.setBold(true);
        return f;
    }
    case Qt::ToolTipRole:
        if (col != Sigma && col != Threshold) return {};
        if (row.current) {
            if (col == Sigma)
                return model_->sigmaFromMode() ? tr("the mode's value")
                                               : tr("the request's own value (the mode's is %1)").arg(row.fileSigma);
            return model_->thresholdFromMode() ? tr("the mode's value") : tr("the request's own value");
        }
        if (row.boldSigma) return tr("the request's value for this mode (radarModes)");
        return {};
    default: return {};
    }
}

bool RadarModeTableModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    if (role != Qt::EditRole || !index.isValid() || index.row() >= rowCount()) return false;
    if (index.column() != Sigma && index.column() != Threshold) return false;
    const double x = value.typeId() == QMetaType::QString ? ui::KernelEditor::parseWeight(value.toString()) : value.toDouble();
    return edit(index.row(), index.column(), x);
}

bool RadarModeTableModel::edit(int row, int column, double x)
{
    core::SnapshotRequest c = model_->request();
    const std::string name = rows_[static_cast<std::size_t>(row)].name;
    if (name == c.mode) {
        (column == Sigma ? c.params.noise.sigma : c.params.noise.threshold) = x;
    } else {
        // Another mode's row: the request's copy of the table (radarModes), used once that mode
        // is chosen; back to the file's values, the entry goes.
        const core::RadarModeTable* t = model_->modeTable();
        if (!t || !t->modes().count(name)) return false;
        const core::RadarMode file = t->mode(name);
        core::RadarModeValues v;
        v.sigma = c.radarModes.count(name) ? c.radarModes[name].sigma : file.sigma;
        v.threshold = c.radarModes.count(name) ? c.radarModes[name].threshold : file.threshold;
        if (column == Sigma) {
            v.sigma = x;
        } else {
            // The default threshold is what is shown for "the mode has none": entered there, it stays none.
            v.threshold = x == core::kDefaultNoiseThreshold && file.threshold < 0 ? -1.0 : x;
        }
        if (v.sigma == file.sigma && v.threshold == file.threshold) c.radarModes.erase(name);
        else c.radarModes[name] = v;
    }
    return commit_(c);
}

bool RadarModeTableModel::chooseMode(int row)
{
    if (row < 0 || row >= rowCount()) return false;
    const std::string& name = rows_[static_cast<std::size_t>(row)].name;
    if (name == model_->request().mode) return true;
    core::SnapshotRequest c = model_->request();
    c.mode = name;
    return commit_(c);
}

} // namespace sarsnap::app
