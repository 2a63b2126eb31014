// Recording > Assess balance: the sway measures of one recording, or of two side by side (before
// and after training), over a time range and per phase between the recording's events, with the
// drawings of the report and a Save report button (issue 13; docs/assessment.md). Reading and
// assessing run on a worker thread; the dialog stays responsive and shows the newest result only.
#pragma once

#include "model/assessment.h"

#include <QDialog>

#include <memory>
#include <optional>

class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace bs::widgets {

class SwayPlot;
namespace detail {
class Workers;
}

class AssessDialog : public QDialog
{
    Q_OBJECT
public:
    explicit AssessDialog(QWidget *parent = nullptr);
    ~AssessDialog() override;

    //! The recording (and the one it is compared with, "" for none); each change re-assesses.
    void setRecordingPath(const QString &path);
    void setComparedPath(const QString &path);
    //! The time range [s], in the recording's times; nullopt for its start / end.
    void setRange(std::optional<double> from, std::optional<double> to);

    //! The newest results; empty before the first or after a failure.
    const std::optional<Assessment> &assessment() const { return m_assessment; }
    const std::optional<Assessment> &compared() const { return m_compared; }
    //! The phase shown: 0 the whole range, k the assessment's phase k - 1.
    void setPhase(int index);
    QTableWidget *table() const { return m_table; }
    //! The error shown in the dialog ("" when none).
    QString errorText() const;
    //! True while a worker is reading or assessing.
    bool isBusy() const;

    //! Writes the report to `path` on a worker; reportSaved() says how it went.
    void saveReport(const QString &path);

signals:
    //! A new result is shown (or its error: assessment() is then empty).
    void assessed();
    void reportSaved(bool ok, const QString &message);

private:
    void browse(QLineEdit *edit, const QString &title);
    void reassess();
    void showResult();
    void showPhase();
    void askReportPath();

    QLineEdit *m_recording = nullptr;
    QLineEdit *m_comparedEdit = nullptr;
    QDoubleSpinBox *m_from = nullptr;
    QDoubleSpinBox *m_to = nullptr;
    QPushButton *m_wholeButton = nullptr;
    QComboBox *m_phase = nullptr;
    QTableWidget *m_table = nullptr;
    SwayPlot *m_plot = nullptr;
    QLabel *m_status = nullptr;
    QLabel *m_notes = nullptr;
    QPushButton *m_saveButton = nullptr;
    std::optional<double> m_rangeFrom, m_rangeTo;
    std::optional<Assessment> m_assessment, m_compared;
    //! What the newest result (or the one on its way) was made from.
    struct Request
    {
        QString first, second;
        std::optional<double> from, to;
        bool operator==(const Request &) const = default;
    };
    std::optional<Request> m_requested;
    int m_generation = 0; //!< of the newest request; older results are dropped
    std::unique_ptr<detail::Workers> m_workers; //!< reading, assessing, writing the report
};

} // namespace bs::widgets
