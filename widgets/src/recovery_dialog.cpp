#include "recovery_dialog.h"

#include <QDialogButtonBox>
#include <QDir>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace bs::widgets {

RecoveryDialog::RecoveryDialog(std::vector<RecoverySlot::Leftover> leftovers, QWidget *parent)
    : QDialog(parent)
    , m_leftovers(std::move(leftovers))
{
    setWindowTitle(tr("Recover unsaved work"));
    auto *layout = new QVBoxLayout(this);
    auto *intro = new QLabel(tr("Balance Studio was not closed properly. These documents have "
                                "changes that were not saved:"));
    intro->setWordWrap(true);
    layout->addWidget(intro);
    m_list = new QTreeWidget;
    m_list->setRootIsDecorated(false);
    m_list->setHeaderLabels({tr("Document"), tr("Last changed"), tr("File")});
    const QLocale locale;
    for (const RecoverySlot::Leftover &leftover : m_leftovers) {
        const RecoveryInfo &info = leftover.info;
        auto *item = new QTreeWidgetItem(m_list);
        item->setText(0, info.displayName);
        if (leftover.error.isEmpty()) {
            item->setText(1, locale.toString(info.changedAt.toLocalTime(), QLocale::ShortFormat));
            item->setText(2, info.originalPath.isEmpty()
                                 ? tr("not saved yet")
                                 : QDir::toNativeSeparators(info.originalPath));
            item->setToolTip(2, QDir::toNativeSeparators(info.originalPath));
            item->setCheckState(0, Qt::Checked);
        } else {
            item->setText(1, tr("cannot be read"));
            item->setToolTip(0, leftover.error);
            item->setToolTip(1, leftover.error);
            item->setCheckState(0, Qt::Unchecked);
            item->setFlags(item->flags() & ~Qt::ItemIsUserCheckable);
        }
    }
    m_list->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    layout->addWidget(m_list, 1);
    auto *note = new QLabel(tr("Recovered documents open marked as modified; their files are not "
                               "changed until you save them. The unchecked ones are discarded."));
    note->setWordWrap(true);
    layout->addWidget(note);
    auto *buttons = new QDialogButtonBox;
    m_recover = buttons->addButton(tr("&Recover"), QDialogButtonBox::AcceptRole);
    m_discardAll = buttons->addButton(tr("&Discard all"), QDialogButtonBox::DestructiveRole);
    m_later = buttons->addButton(tr("Decide &later"), QDialogButtonBox::RejectRole);
    m_later->setToolTip(tr("Keep the recovered documents until the next start"));
    m_recover->setDefault(true);
    layout->addWidget(buttons);
    connect(m_recover, &QPushButton::clicked, this, [this] {
        finish(true, true);
        accept();
    });
    connect(m_discardAll, &QPushButton::clicked, this, [this] {
        finish(false, true);
        accept();
    });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject); // Later, Esc
    resize(std::max(sizeHint().width(), 640), sizeHint().height());
}

void RecoveryDialog::finish(bool recoverChecked, bool discardRest)
{
    for (std::size_t i = 0; i < m_leftovers.size(); ++i) {
        const bool checked = m_list->topLevelItem(int(i))->checkState(0) == Qt::Checked;
        if (recoverChecked && checked)
            m_recovered.push_back(std::move(m_leftovers[i]));
        else if (discardRest)
            m_leftovers[i].slot->removeFile();
    }
    m_leftovers.clear(); // the locks of the discarded ones go with them
}

std::vector<RecoverySlot::Leftover> RecoveryDialog::takeRecovered()
{
    return std::move(m_recovered);
}

} // namespace bs::widgets
