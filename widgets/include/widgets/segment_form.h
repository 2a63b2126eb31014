// The parameter form of the segment selected on the timeline (issue 10): its name, cue and
// lead-in, and the fields of its kind in a therapist's units (mm, degrees, Hz, s), each change
// one Document::setSegment (spin boxes merge into one undo step); a live preview of the pose
// signal it plays, computed off the GUI thread; and what fit to limits found in the last plan.
#pragma once

#include "model/session.h"
#include "planner/generators.h"
#include "planner/session.h"

#include <QWidget>

#include <functional>
#include <memory>
#include <optional>
#include <vector>

class QChartView;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QGroupBox;
class QLabel;
class QLineSeries;
class QTimer;

namespace bs {
namespace widgets::detail {
class Workers;
}
class Document;
enum class EditKey;
struct Project;
} // namespace bs

namespace bs::widgets {

//! A small chart of the pose signal a generator or washout segment plays (the offsets from its
//! centre, mm and degrees, over the segment's own time), made on a worker thread from the same
//! conversion the planning uses (toSessionInput: generators sampled, files read).
class SegmentPreview : public QWidget
{
    Q_OBJECT

public:
    explicit SegmentPreview(QWidget *parent = nullptr);
    ~SegmentPreview() override;

    //! Recomputes the preview of `segment` shortly (edits in a row make one); its files are
    //! relative to `projectPath`'s folder.
    void request(const Segment &segment, const QString &projectPath);
    void clear(const QString &text = {});
    //! The curves on display, one per axis that moves.
    QList<QLineSeries *> series() const;
    //! The largest |offset| of an axis on display, in mm or degrees (0 when it stands still).
    double peak(planner::PoseAxis axis) const;
    //! The message shown instead of the curves ("" when the curves are shown).
    QString message() const;
    bool isPending() const;

signals:
    //! A preview (or its error) is on display.
    void updated();

private:
    void start();
    void show(quint64 generation, const std::optional<planner::PoseSignal> &signal,
              const QString &error);

    QChartView *m_view = nullptr;
    QLabel *m_message = nullptr;
    QTimer *m_delay = nullptr;
    std::shared_ptr<const Segment> m_segment;
    QString m_projectPath;
    quint64 m_generation = 0;
    quint64 m_shownGeneration = 0;
    std::unique_ptr<widgets::detail::Workers> m_workers;
    planner::PoseVector m_peaks{};
};

class SegmentForm : public QWidget
{
    Q_OBJECT

public:
    explicit SegmentForm(Document *document, QWidget *parent = nullptr);

    //! Shows segment `index` (0-based) of the document; -1 shows nothing.
    void setSegmentIndex(int index);
    int segmentIndex() const { return m_index; }
    //! What the last plan made of the segment on display (nullopt: none, or out of date).
    void setPlan(std::optional<planner::SegmentPlan> plan, const QString &message);
    SegmentPreview *preview() const { return m_preview; }
    //! The fit-to-limits line ("" when there is nothing to say).
    QString fitText() const;
    //! The field named `objectName` (for tests and the window).
    QDoubleSpinBox *numberField(const QString &objectName) const;

private:
    void build();
    void refresh();
    void commit(const std::function<void(Segment &)> &change, EditKey key);
    QDoubleSpinBox *addNumber(QFormLayout *form, const QString &name, const QString &label,
                              const QString &tip, double min, double max, int decimals, double step,
                              std::function<double(const Segment &)> get,
                              std::function<void(Segment &, double)> set,
                              std::function<QString(const Segment &)> suffix);
    QDoubleSpinBox *makeNumber(const QString &name, const QString &tip, double min, double max,
                               int decimals, double step,
                               std::function<double(const Segment &)> get,
                               std::function<void(Segment &, double)> set,
                               std::function<QString(const Segment &)> suffix);
    QComboBox *addChoice(QFormLayout *form, const QString &name, const QString &label,
                         const QList<std::pair<QString, int>> &items,
                         std::function<int(const Segment &)> get,
                         std::function<void(Segment &, int)> set);
    void addText(QFormLayout *form, const QString &name, const QString &label, const QString &tip,
                 std::function<QString(const Segment &)> get,
                 std::function<void(Segment &, const QString &)> set, const QString &fileFilter);
    void updatePreview();

    Document *m_document;
    int m_index = -1;
    bool m_refreshing = false;
    std::vector<std::function<void(const Segment &)>> m_refreshers;
    QLabel *m_title = nullptr;
    QGroupBox *m_common = nullptr, *m_holdBox = nullptr, *m_viaBox = nullptr,
              *m_generatorBox = nullptr, *m_signalBox = nullptr, *m_washoutBox = nullptr;
    QGroupBox *m_sineBox = nullptr, *m_sumBox = nullptr, *m_bumpsBox = nullptr,
              *m_wavesBox = nullptr, *m_quakeBox = nullptr;
    QFormLayout *m_quakeForm = nullptr;
    QLabel *m_fit = nullptr;
    SegmentPreview *m_preview = nullptr;
};

} // namespace bs::widgets
