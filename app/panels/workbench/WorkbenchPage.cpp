#include "WorkbenchPage.h"

#include "RequestModel.h"
#include "sar/RequestFields.h"

#include <QComboBox>
#include <QLabel>

namespace sarsnap::app {

WorkbenchPage::WorkbenchPage(RequestModel* model, Commit commit, std::vector<core::EffectSection> sections, QWidget* parent)
    : QWidget(parent), model_(model), commit_(std::move(commit)), sections_(std::move(sections)), fields_(model, commit_)
{
}

const core::SnapshotRequest& WorkbenchPage::request() const { return model_->request(); }

void WorkbenchPage::sync() { fields_.sync(); }

void WorkbenchPage::showSnapshot(const std::shared_ptr<const core::Snapshot>&) {}

QLabel* WorkbenchPage::note(const QString& text)
{
    auto* l = new QLabel(text);
    l->setWordWrap(true);
    return l;
}

QComboBox* WorkbenchPage::narrow(QComboBox* box)
{
    box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    box->setMinimumContentsLength(12);
    return box;
}

QString WorkbenchPage::rangeTip(const char* path)
{
    return QStringLiteral("%1: %2").arg(QString::fromLatin1(path), QString::fromStdString(core::describeRange(core::requestField(path))));
}

} // namespace sarsnap::app
