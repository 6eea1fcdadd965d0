#include "subnet_breadcrumb.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QToolButton>

namespace kg::ui {

SubnetBreadcrumb::SubnetBreadcrumb(QWidget* parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("subnetBreadcrumb"));
    setAttribute(Qt::WA_StyledBackground, true);
    setStyleSheet(QStringLiteral("#subnetBreadcrumb { background: rgba(34, 35, 38, 220); border: 1px solid #3a3c42;"
                                 " border-radius: 4px; }"
                                 "QToolButton { color: #9cc3ff; border: none; padding: 1px 4px; }"
                                 "QToolButton:hover { text-decoration: underline; }"
                                 "QLabel { color: #e4e6eb; padding-right: 4px; }"));
    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(4, 2, 4, 2);
    row->setSpacing(2);
    root_ = new QToolButton(this);
    root_->setObjectName(QStringLiteral("breadcrumbRoot"));
    root_->setText(tr("Root"));
    root_->setCursor(Qt::PointingHandCursor);
    root_->setFocusPolicy(Qt::NoFocus);
    root_->setToolTip(tr("Leave the subnetwork (U)"));
    tail_ = new QLabel(this);
    tail_->setTextFormat(Qt::PlainText);
    row->addWidget(root_);
    row->addWidget(tail_);
    QObject::connect(root_, &QToolButton::clicked, this, &SubnetBreadcrumb::rootClicked);
    setSubnetwork({});
}

void SubnetBreadcrumb::setSubnetwork(const QString& name)
{
    tail_->setText(name.isEmpty() ? QString() : QStringLiteral("▸  %1").arg(name));
    tail_->setVisible(!name.isEmpty());
    root_->setEnabled(!name.isEmpty());
    adjustSize();
}

QString SubnetBreadcrumb::text() const
{
    return !tail_->isHidden() ? QStringLiteral("%1 %2").arg(root_->text(), tail_->text().simplified()) : root_->text();
}

} // namespace kg::ui
