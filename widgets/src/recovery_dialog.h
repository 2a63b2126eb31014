// The offer after a crash (issue 14): the unsaved documents left in the recovery folder, each with
// its name, when it was last changed and its file; the user recovers the checked ones (the others
// are discarded), discards all, or decides at the next start.
#pragma once

#include "model/recovery.h"

#include <QDialog>

#include <vector>

class QPushButton;
class QTreeWidget;

namespace bs::widgets {

class RecoveryDialog : public QDialog
{
    Q_OBJECT

public:
    RecoveryDialog(std::vector<RecoverySlot::Leftover> leftovers, QWidget *parent = nullptr);

    //! One row per leftover, checked to recover (a file that cannot be read is unchecked).
    QTreeWidget *list() const { return m_list; }
    QPushButton *recoverButton() const { return m_recover; }
    QPushButton *discardAllButton() const { return m_discardAll; }
    QPushButton *laterButton() const { return m_later; }
    //! After Recover: the checked leftovers, to be opened (the unchecked ones are deleted). After
    //! Discard all or Later: none (every file deleted, or every file kept for the next start).
    std::vector<RecoverySlot::Leftover> takeRecovered();

private:
    void finish(bool recoverChecked, bool discardRest);

    std::vector<RecoverySlot::Leftover> m_leftovers;
    std::vector<RecoverySlot::Leftover> m_recovered;
    QTreeWidget *m_list = nullptr;
    QPushButton *m_recover = nullptr, *m_discardAll = nullptr, *m_later = nullptr;
};

} // namespace bs::widgets
