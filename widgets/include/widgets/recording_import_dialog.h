// File > Import recording: a recording of the trainee's movement becomes a new project of pinned
// via points (issue 13; docs/recording-format.md, "Import"). The dialog reads and imports on a
// worker thread whenever the file or a setting changes and shows what the import will do (via
// points, duration, clamped via points, bridged gaps) before the user accepts it.
#pragma once

#include "model/recording_import.h"

#include <QDialog>

#include <memory>
#include <optional>

class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;

namespace bs::widgets {

namespace detail {
class Workers;
}

class RecordingImportDialog : public QDialog
{
    Q_OBJECT
public:
    explicit RecordingImportDialog(QWidget *parent = nullptr);
    ~RecordingImportDialog() override;

    void setRecordingPath(const QString &path);
    void setSettings(const RecordingImportSettings &settings);
    RecordingImportSettings settings() const;
    //! The platform preset the project is made for.
    void setPreset(const QString &preset);

    //! The newest import of the chosen file with the settings shown; empty when it failed or
    //! while it is being made (OK is enabled only with one).
    const std::optional<RecordingImport> &result() const { return m_result; }
    bool isBusy() const;
    //! What the dialog says about the import (its summary or its error).
    QString summaryText() const;

signals:
    //! A new import (or its failure) is shown.
    void imported();

private:
    void browse();
    void reimport();

    QLineEdit *m_file = nullptr;
    QComboBox *m_preset = nullptr;
    QDoubleSpinBox *m_interval = nullptr;
    QComboBox *m_table = nullptr;
    QDoubleSpinBox *m_gain = nullptr;
    QDoubleSpinBox *m_tiltGain = nullptr;
    QPlainTextEdit *m_summary = nullptr;
    QDialogButtonBox *m_buttons = nullptr;
    std::optional<RecordingImport> m_result;
    //! What the newest result (or the one on its way) was made from.
    struct Request
    {
        QString path;
        RecordingImportSettings settings;
        QString preset;
        bool operator==(const Request &) const = default;
    };
    std::optional<Request> m_requested;
    int m_generation = 0; //!< of the newest request; older results are dropped
    std::unique_ptr<detail::Workers> m_workers;
};

} // namespace bs::widgets
