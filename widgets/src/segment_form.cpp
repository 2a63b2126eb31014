#include "widgets/segment_form.h"

#include "gui_handover.h"

#include "model/document.h"
#include "model/project.h"
#include "model/session_input.h"
#include "widgets/chart_style.h"

#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLineSeries>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>
#include <QValueAxis>

#include <cmath>
#include <numbers>

namespace bs::widgets {

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
//! Edits in a row (a spin box held down) make one preview.
constexpr int kPreviewDelayMs = 40;
//! At most this many points per curve in the preview.
constexpr int kPreviewPoints = 600;

bool isAngular(planner::PoseAxis axis)
{
    return axis == planner::PoseAxis::Roll || axis == planner::PoseAxis::Pitch ||
           axis == planner::PoseAxis::Yaw;
}

//! The axis's name as the via-point table heads its column.
QString axisName(planner::PoseAxis axis)
{
    static const char *const names[] = {"x", "y", "z", "roll", "pitch", "yaw"};
    return QString::fromLatin1(names[static_cast<int>(axis)]);
}

QString unitSuffix(planner::PoseAxis axis)
{
    return isAngular(axis) ? QStringLiteral(" \u00b0") : QStringLiteral(" mm");
}

//! mm or rad -> mm or degrees.
double toScreen(planner::PoseAxis axis, double value)
{
    return isAngular(axis) ? value / kDegree : value;
}
double fromScreen(planner::PoseAxis axis, double value)
{
    return isAngular(axis) ? value * kDegree : value;
}

constexpr planner::PoseAxis kAxes[] = {planner::PoseAxis::X,     planner::PoseAxis::Y,
                                       planner::PoseAxis::Z,     planner::PoseAxis::Roll,
                                       planner::PoseAxis::Pitch, planner::PoseAxis::Yaw};

QList<std::pair<QString, int>> axisItems()
{
    QList<std::pair<QString, int>> items;
    for (planner::PoseAxis axis : kAxes)
        items.append({axisName(axis), static_cast<int>(axis)});
    return items;
}

//! The generator timing of the segment's current generator type.
planner::GeneratorTiming &timingOf(Segment &s)
{
    GeneratorSpec &g = s.generator;
    switch (g.kind) {
    case GeneratorKind::Sine:
        return g.sine.timing;
    case GeneratorKind::SumOfSines:
        return g.sumOfSines.timing;
    case GeneratorKind::Bumps:
        return g.bumps.timing;
    case GeneratorKind::Waves:
        return g.waves.timing;
    case GeneratorKind::Earthquake:
        break;
    }
    return g.earthquake.timing;
}
const planner::GeneratorTiming &timingOf(const Segment &s)
{
    return timingOf(const_cast<Segment &>(s));
}

planner::SineComponent *sineComponent(Segment &s, planner::PoseAxis axis)
{
    for (planner::SineComponent &c : s.generator.sine.components)
        if (c.axis == axis)
            return &c;
    return nullptr;
}
planner::SineComponent &sineComponentOrNew(Segment &s, planner::PoseAxis axis)
{
    if (planner::SineComponent *c = sineComponent(s, axis))
        return *c;
    s.generator.sine.components.push_back({axis, 0.0, 0.2, 0.0});
    return s.generator.sine.components.back();
}
double sumAxisAmplitude(const Segment &s, planner::PoseAxis axis)
{
    for (const planner::SumOfSinesAxis &a : s.generator.sumOfSines.axes)
        if (a.axis == axis)
            return a.amplitude;
    return 0.0;
}
void setSumAxisAmplitude(Segment &s, planner::PoseAxis axis, double amplitude)
{
    for (planner::SumOfSinesAxis &a : s.generator.sumOfSines.axes)
        if (a.axis == axis) {
            a.amplitude = amplitude;
            return;
        }
    s.generator.sumOfSines.axes.push_back({axis, amplitude});
}

bool isGenerator(const Segment &s, GeneratorKind kind)
{
    return s.kind == SegmentKind::Generator && s.generator.kind == kind;
}

} // namespace

// ---------------------------------------------------------------------------------------------

SegmentPreview::SegmentPreview(QWidget *parent)
    : QWidget(parent)
    , m_workers(std::make_unique<detail::Workers>())
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    auto *chart = new QChart;
    chart->legend()->setAlignment(Qt::AlignRight);
    chart->setMargins(QMargins(2, 2, 2, 2));
    chart->setBackgroundRoundness(0);
    m_view = new QChartView(chart);
    m_view->setRenderHint(QPainter::Antialiasing);
    m_view->setMinimumHeight(140);
    m_view->setAccessibleName(tr("Preview of the segment's motion"));
    m_view->setToolTip(tr("The pose the segment plays around its centre, before planning "
                          "(mm and degrees over the segment's own time)"));
    layout->addWidget(m_view);
    m_message = new QLabel;
    m_message->setWordWrap(true);
    m_message->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_message->setVisible(false);
    layout->addWidget(m_message);
    m_delay = new QTimer(this);
    m_delay->setSingleShot(true);
    m_delay->setInterval(kPreviewDelayMs);
    connect(m_delay, &QTimer::timeout, this, &SegmentPreview::start);
}

// A preview is short (a signal sampled, a file read): m_workers waits for the one still running.
SegmentPreview::~SegmentPreview() = default;

void SegmentPreview::request(const Segment &segment, const QString &projectPath)
{
    m_segment = std::make_shared<const Segment>(segment);
    m_projectPath = projectPath;
    ++m_generation;
    m_delay->start();
}

bool SegmentPreview::isPending() const
{
    return m_delay->isActive() || m_shownGeneration != m_generation;
}

void SegmentPreview::start()
{
    if (!m_segment)
        return;
    const quint64 generation = m_generation;
    struct Made
    {
        std::optional<planner::PoseSignal> signal;
        QString error;
    };
    // The same conversion planning makes (a record or a recording read from its file).
    m_workers->run(
        [segment = m_segment, path = m_projectPath] {
            Made made;
            made.signal = segmentSignal(*segment, path, &made.error);
            return made;
        },
        [this, generation](const Made &made) { show(generation, made.signal, made.error); });
}

void SegmentPreview::show(quint64 generation, const std::optional<planner::PoseSignal> &signal,
                          const QString &error)
{
    if (generation != m_generation)
        return; // a newer edit is on its way
    m_shownGeneration = generation;
    QChart *chart = m_view->chart();
    chart->removeAllSeries();
    for (QAbstractAxis *axis : chart->axes())
        chart->removeAxis(axis), delete axis;
    m_peaks = {};
    if (!signal || signal->samples.empty()) {
        clear(error.isEmpty() ? tr("This segment has no pose signal to preview.") : error);
        emit updated();
        return;
    }
    m_message->setVisible(false);
    m_view->setVisible(true);
    auto *time = new QValueAxis;
    time->setTitleText(tr("Time [s]"));
    time->setLabelFormat(QStringLiteral("%.0f"));
    auto *value = new QValueAxis;
    value->setTitleText(tr("mm, \u00b0"));
    // Few labels in the small preview, so that they are not elided to "...".
    value->setTickCount(3);
    value->setLabelFormat(QStringLiteral("%.1f"));
    chart->addAxis(time, Qt::AlignBottom);
    chart->addAxis(value, Qt::AlignLeft);
    const std::size_t n = signal->samples.size();
    const std::size_t stride = std::max<std::size_t>(1, n / kPreviewPoints);
    double low = 0.0, high = 0.0;
    for (planner::PoseAxis axis : kAxes) {
        const int a = static_cast<int>(axis);
        double peak = 0.0;
        for (const planner::PoseVector &s : signal->samples)
            peak = std::max(peak, std::abs(toScreen(axis, s[std::size_t(a)])));
        m_peaks[std::size_t(a)] = peak;
        if (peak < 1e-9)
            continue; // an axis that stands still is not drawn
        auto *series = new QLineSeries;
        series->setName(axisName(axis) + unitSuffix(axis));
        series->setColor(chart_style::kCylinderColours[std::size_t(a)]);
        QList<QPointF> points;
        points.reserve(int(n / stride + 2));
        for (std::size_t k = 0; k < n; k += stride) {
            const double v = toScreen(axis, signal->samples[k][std::size_t(a)]);
            points.append({double(k) / signal->sampleHz, v});
            low = std::min(low, v);
            high = std::max(high, v);
        }
        const double last = toScreen(axis, signal->samples.back()[std::size_t(a)]);
        points.append({double(n - 1) / signal->sampleHz, last});
        series->replace(points);
        chart->addSeries(series);
        series->attachAxis(time);
        series->attachAxis(value);
    }
    time->setRange(0.0, std::max(signal->duration(), 0.1));
    const double span = std::max({std::abs(low), std::abs(high), 1e-3});
    value->setRange(-span * 1.1, span * 1.1);
    time->applyNiceNumbers();
    value->applyNiceNumbers();
    if (chart->series().isEmpty())
        clear(tr("The signal stands still: every amplitude is zero."));
    emit updated();
}

void SegmentPreview::clear(const QString &text)
{
    m_view->chart()->removeAllSeries();
    m_peaks = {};
    m_message->setText(text);
    m_message->setVisible(!text.isEmpty());
    m_view->setVisible(text.isEmpty());
}

QList<QLineSeries *> SegmentPreview::series() const
{
    QList<QLineSeries *> list;
    for (QAbstractSeries *s : m_view->chart()->series())
        if (auto *line = qobject_cast<QLineSeries *>(s))
            list << line;
    return list;
}

double SegmentPreview::peak(planner::PoseAxis axis) const
{
    return m_peaks[static_cast<std::size_t>(axis)];
}

QString SegmentPreview::message() const
{
    return m_message->isVisible() ? m_message->text() : QString();
}

// ---------------------------------------------------------------------------------------------

SegmentForm::SegmentForm(Document *document, QWidget *parent)
    : QWidget(parent)
    , m_document(document)
{
    build();
    connect(m_document, &Document::segmentChanged, this, [this](int index) {
        if (index == m_index)
            refresh();
    });
    connect(m_document, &Document::segmentsChanged, this, &SegmentForm::refresh);
    setSegmentIndex(-1);
}

void SegmentForm::setSegmentIndex(int index)
{
    m_index = index;
    refresh();
}

QDoubleSpinBox *SegmentForm::numberField(const QString &objectName) const
{
    return findChild<QDoubleSpinBox *>(objectName);
}

void SegmentForm::commit(const std::function<void(Segment &)> &change, EditKey key)
{
    const auto &segments = m_document->project().segments;
    if (m_refreshing || m_index < 0 || m_index >= int(segments.size()))
        return;
    Segment segment = segments[std::size_t(m_index)];
    change(segment);
    m_document->setSegment(m_index, segment, key);
}

QDoubleSpinBox *SegmentForm::makeNumber(const QString &name, const QString &tip, double min,
                                        double max, int decimals, double step,
                                        std::function<double(const Segment &)> get,
                                        std::function<void(Segment &, double)> set,
                                        std::function<QString(const Segment &)> suffix)
{
    auto *spin = new QDoubleSpinBox;
    spin->setObjectName(name);
    spin->setRange(min, max);
    spin->setDecimals(decimals);
    spin->setSingleStep(step);
    spin->setToolTip(tip);
    spin->setAccelerated(true);
    connect(spin, &QDoubleSpinBox::valueChanged, this, [this, set](double v) {
        commit([&](Segment &s) { set(s, v); }, EditKey::SegmentParameter);
    });
    m_refreshers.push_back([spin, get, suffix](const Segment &s) {
        if (suffix)
            spin->setSuffix(suffix(s));
        spin->setValue(get(s));
    });
    return spin;
}

QDoubleSpinBox *SegmentForm::addNumber(QFormLayout *form, const QString &name, const QString &label,
                                       const QString &tip, double min, double max, int decimals,
                                       double step, std::function<double(const Segment &)> get,
                                       std::function<void(Segment &, double)> set,
                                       std::function<QString(const Segment &)> suffix)
{
    QDoubleSpinBox *spin = makeNumber(name, tip, min, max, decimals, step, std::move(get),
                                      std::move(set), std::move(suffix));
    form->addRow(label, spin);
    return spin;
}

QComboBox *SegmentForm::addChoice(QFormLayout *form, const QString &name, const QString &label,
                                  const QList<std::pair<QString, int>> &items,
                                  std::function<int(const Segment &)> get,
                                  std::function<void(Segment &, int)> set)
{
    auto *combo = new QComboBox;
    combo->setObjectName(name);
    for (const auto &[text, value] : items)
        combo->addItem(text, value);
    connect(combo, &QComboBox::activated, this, [this, combo, set](int index) {
        const int value = combo->itemData(index).toInt();
        commit([&](Segment &s) { set(s, value); }, EditKey::None);
    });
    m_refreshers.push_back([combo, get](const Segment &s) {
        combo->setCurrentIndex(std::max(0, combo->findData(get(s))));
    });
    form->addRow(label, combo);
    return combo;
}

void SegmentForm::addText(QFormLayout *form, const QString &name, const QString &label,
                          const QString &tip, std::function<QString(const Segment &)> get,
                          std::function<void(Segment &, const QString &)> set,
                          const QString &fileFilter)
{
    auto *edit = new QLineEdit;
    edit->setObjectName(name);
    edit->setToolTip(tip);
    connect(edit, &QLineEdit::editingFinished, this, [this, edit, set] {
        commit([&](Segment &s) { set(s, edit->text().trimmed()); }, EditKey::None);
    });
    m_refreshers.push_back([edit, get](const Segment &s) {
        if (edit->text() != get(s))
            edit->setText(get(s));
    });
    if (fileFilter.isEmpty()) {
        form->addRow(label, edit);
        return;
    }
    auto *row = new QWidget;
    auto *layout = new QHBoxLayout(row);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(edit, 1);
    auto *browse = new QPushButton(tr("Browse\u2026"));
    browse->setAccessibleName(tr("Browse for %1").arg(label));
    connect(browse, &QPushButton::clicked, this, [this, edit, set, label, fileFilter] {
        const QString folder = m_document->filePath().isEmpty()
                                   ? QString()
                                   : QFileInfo(m_document->filePath()).absolutePath();
        const QString path = QFileDialog::getOpenFileName(this, label, folder, fileFilter);
        if (path.isEmpty())
            return;
        QString file = path;
        if (!folder.isEmpty() && !QDir(folder).relativeFilePath(path).startsWith(u".."))
            file = QDir(folder).relativeFilePath(path);
        edit->setText(file);
        commit([&](Segment &s) { set(s, file); }, EditKey::None);
    });
    layout->addWidget(browse);
    form->addRow(label, row);
}

void SegmentForm::build()
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    m_title = new QLabel;
    m_title->setWordWrap(true);
    layout->addWidget(m_title);

    const auto seconds = [](const Segment &) { return tr(" s"); };
    const auto hertz = [](const Segment &) { return tr(" Hz"); };
    const std::function<QString(const Segment &)> none;

    // Common to every kind.
    m_common = new QGroupBox(tr("Segment"));
    auto *common = new QFormLayout(m_common);
    addText(
        common, QStringLiteral("segmentName"), tr("Name:"),
        tr("The segment's name on the "
           "timeline and on the charts"),
        [](const Segment &s) { return s.name; }, [](Segment &s, const QString &v) { s.name = v; },
        {});
    addText(
        common, QStringLiteral("cueName"), tr("Cue at the start:"),
        tr("The scene switch fired when the segment starts (empty: none)"),
        [](const Segment &s) { return s.cue ? s.cue->name : QString(); },
        [](Segment &s, const QString &v) {
            if (v.isEmpty()) {
                s.cue.reset();
                return;
            }
            SegmentCue cue = s.cue.value_or(SegmentCue{});
            cue.name = v;
            s.cue = cue;
        },
        {});
    addText(
        common, QStringLiteral("cueNode"), tr("Cue's scene node:"),
        tr("The scene node the cue refers to (empty: none)"),
        [](const Segment &s) { return s.cue ? s.cue->node : QString(); },
        [](Segment &s, const QString &v) {
            SegmentCue cue = s.cue.value_or(SegmentCue{});
            cue.node = v;
            if (cue.name.isEmpty())
                cue.name = s.name; // a node needs a cue to belong to
            s.cue = cue;
        },
        {});
    QDoubleSpinBox *leadIn = addNumber(
        common, QStringLiteral("leadIn"), tr("Lead-in:"),
        tr("The time of the transition from the previous segment; Automatic lets the time "
           "policy choose it"),
        0.0, 600.0, 2, 0.5, [](const Segment &s) { return s.transition.value_or(0.0); },
        [](Segment &s, double v) {
            s.transition = v > 0.0 ? std::optional<double>(v) : std::nullopt;
        },
        seconds);
    leadIn->setSpecialValueText(tr("Automatic"));
    layout->addWidget(m_common);

    // Hold.
    m_holdBox = new QGroupBox(tr("Hold"));
    auto *hold = new QFormLayout(m_holdBox);
    addNumber(
        hold, QStringLiteral("holdDuration"), tr("Duration:"),
        tr("How long the platform stands "
           "still"),
        0.1, 3600.0, 1, 0.5, [](const Segment &s) { return s.holdDuration; },
        [](Segment &s, double v) { s.holdDuration = v; }, seconds);
    layout->addWidget(m_holdBox);

    // Via points: the table and the time policy edit the script.
    m_viaBox = new QGroupBox(tr("Via points"));
    auto *via = new QVBoxLayout(m_viaBox);
    auto *viaText = new QLabel(tr("The via-point table and the time policy edit this segment's "
                                  "script."));
    viaText->setWordWrap(true);
    via->addWidget(viaText);
    layout->addWidget(m_viaBox);

    // Generator: type and timing, then the type's own fields.
    m_generatorBox = new QGroupBox(tr("Generator"));
    auto *generator = new QFormLayout(m_generatorBox);
    addChoice(
        generator, QStringLiteral("generatorType"), tr("Type:"),
        {{tr("Sine"), int(GeneratorKind::Sine)},
         {tr("Sum of sines"), int(GeneratorKind::SumOfSines)},
         {tr("Bumps"), int(GeneratorKind::Bumps)},
         {tr("Waves"), int(GeneratorKind::Waves)},
         {tr("Earthquake"), int(GeneratorKind::Earthquake)}},
        [](const Segment &s) { return int(s.generator.kind); },
        [](Segment &s, int v) { s.generator.kind = GeneratorKind(v); });
    addNumber(
        generator, QStringLiteral("duration"), tr("Duration:"),
        tr("How long the generator plays (an earthquake record plays its own length)"), 0.5, 3600.0,
        1, 1.0, [](const Segment &s) { return timingOf(s).duration; },
        [](Segment &s, double v) {
            timingOf(s).duration = v;
            timingOf(s).ramp = std::min(timingOf(s).ramp, v / 2);
        },
        seconds);
    addNumber(
        generator, QStringLiteral("ramp"), tr("Fade in and out:"),
        tr("The smooth fade at the start and at the end (at most half the duration)"), 0.0, 1800.0,
        1, 0.5, [](const Segment &s) { return timingOf(s).ramp; },
        [](Segment &s, double v) { timingOf(s).ramp = std::min(v, timingOf(s).duration / 2); },
        seconds);
    layout->addWidget(m_generatorBox);

    // Sine: one row per axis.
    m_sineBox = new QGroupBox(tr("Sine"));
    auto *sine = new QGridLayout(m_sineBox);
    sine->addWidget(new QLabel(tr("Axis")), 0, 0);
    sine->addWidget(new QLabel(tr("Amplitude")), 0, 1);
    sine->addWidget(new QLabel(tr("Frequency")), 0, 2);
    sine->addWidget(new QLabel(tr("Phase")), 0, 3);
    int row = 1;
    for (planner::PoseAxis axis : kAxes) {
        sine->addWidget(new QLabel(axisName(axis)), row, 0);
        sine->addWidget(
            makeNumber(
                QStringLiteral("sineAmplitude_") + axisName(axis),
                tr("The sway's amplitude on %1 (0: this axis stands still)").arg(axisName(axis)),
                0.0, isAngular(axis) ? 30.0 : 200.0, 2, isAngular(axis) ? 0.5 : 1.0,
                [axis](const Segment &s) {
                    planner::SineComponent *c = sineComponent(const_cast<Segment &>(s), axis);
                    return c ? toScreen(axis, c->amplitude) : 0.0;
                },
                [axis](Segment &s, double v) {
                    sineComponentOrNew(s, axis).amplitude = fromScreen(axis, v);
                },
                [axis](const Segment &) { return unitSuffix(axis); }),
            row, 1);
        sine->addWidget(
            makeNumber(
                QStringLiteral("sineFrequency_") + axisName(axis), tr("The sway's frequency"), 0.01,
                5.0, 3, 0.05,
                [axis](const Segment &s) {
                    planner::SineComponent *c = sineComponent(const_cast<Segment &>(s), axis);
                    return c ? c->frequencyHz : 0.2;
                },
                [axis](Segment &s, double v) { sineComponentOrNew(s, axis).frequencyHz = v; },
                hertz),
            row, 2);
        sine->addWidget(
            makeNumber(
                QStringLiteral("sinePhase_") + axisName(axis), tr("The phase at the start"), -360.0,
                360.0, 1, 15.0,
                [axis](const Segment &s) {
                    planner::SineComponent *c = sineComponent(const_cast<Segment &>(s), axis);
                    return c ? c->phase / kDegree : 0.0;
                },
                [axis](Segment &s, double v) { sineComponentOrNew(s, axis).phase = v * kDegree; },
                [](const Segment &) { return QStringLiteral(" \u00b0"); }),
            row, 3);
        ++row;
    }
    layout->addWidget(m_sineBox);

    // Sum of sines.
    m_sumBox = new QGroupBox(tr("Sum of sines"));
    auto *sum = new QFormLayout(m_sumBox);
    for (planner::PoseAxis axis : kAxes)
        addNumber(
            sum, QStringLiteral("sumAmplitude_") + axisName(axis),
            tr("Largest %1:").arg(axisName(axis)),
            tr("The largest offset on this axis (0: it stands still)"), 0.0,
            isAngular(axis) ? 30.0 : 200.0, 2, isAngular(axis) ? 0.5 : 1.0,
            [axis](const Segment &s) { return toScreen(axis, sumAxisAmplitude(s, axis)); },
            [axis](Segment &s, double v) { setSumAxisAmplitude(s, axis, fromScreen(axis, v)); },
            [axis](const Segment &) { return unitSuffix(axis); });
    addNumber(
        sum, QStringLiteral("baseFrequency"), tr("Base frequency:"),
        tr("The components play at prime multiples of it"), 0.005, 1.0, 3, 0.01,
        [](const Segment &s) { return s.generator.sumOfSines.baseFrequencyHz; },
        [](Segment &s, double v) { s.generator.sumOfSines.baseFrequencyHz = v; }, hertz);
    addNumber(
        sum, QStringLiteral("maxFrequency"), tr("Highest frequency:"),
        tr("No component above it (at least twice the base frequency)"), 0.01, 5.0, 3, 0.05,
        [](const Segment &s) { return s.generator.sumOfSines.maxFrequencyHz; },
        [](Segment &s, double v) { s.generator.sumOfSines.maxFrequencyHz = v; }, hertz);
    addNumber(
        sum, QStringLiteral("falloff"), tr("Falloff:"),
        tr("Amplitudes fall as the frequency to this power"), 0.0, 4.0, 2, 0.1,
        [](const Segment &s) { return s.generator.sumOfSines.falloff; },
        [](Segment &s, double v) { s.generator.sumOfSines.falloff = v; }, none);
    addNumber(
        sum, QStringLiteral("sumSeed"), tr("Seed:"),
        tr("The same seed gives the same sway, bit for bit"), 0, 1e9, 0, 1,
        [](const Segment &s) { return double(s.generator.sumOfSines.seed); },
        [](Segment &s, double v) { s.generator.sumOfSines.seed = std::uint64_t(v); }, none);
    layout->addWidget(m_sumBox);

    // Bumps.
    m_bumpsBox = new QGroupBox(tr("Bumps"));
    auto *bumps = new QFormLayout(m_bumpsBox);
    addChoice(
        bumps, QStringLiteral("bumpsAxis"), tr("Axis:"), axisItems(),
        [](const Segment &s) { return int(s.generator.bumps.axis); },
        [](Segment &s, int v) {
            // The height keeps its number on the screen: 10 mm becomes 10 degrees.
            const double shown = toScreen(s.generator.bumps.axis, s.generator.bumps.height);
            s.generator.bumps.axis = planner::PoseAxis(v);
            s.generator.bumps.height = fromScreen(s.generator.bumps.axis, shown);
        });
    addNumber(
        bumps, QStringLiteral("bumpHeight"), tr("Height:"), tr("A bump's height (negative: a dip)"),
        -200.0, 200.0, 2, 1.0,
        [](const Segment &s) { return toScreen(s.generator.bumps.axis, s.generator.bumps.height); },
        [](Segment &s, double v) {
            s.generator.bumps.height = fromScreen(s.generator.bumps.axis, v);
        },
        [](const Segment &s) { return unitSuffix(s.generator.bumps.axis); });
    addNumber(
        bumps, QStringLiteral("heightSpread"), tr("Height spread:"),
        tr("Heights are drawn between (100 % - spread) and 100 % of the height"), 0.0, 100.0, 0,
        5.0, [](const Segment &s) { return s.generator.bumps.heightSpread * 100.0; },
        [](Segment &s, double v) { s.generator.bumps.heightSpread = v / 100.0; },
        [](const Segment &) { return tr(" %"); });
    addNumber(
        bumps, QStringLiteral("perMinute"), tr("Bumps a minute:"), tr("On average"), 0.1, 120.0, 1,
        1.0, [](const Segment &s) { return s.generator.bumps.perMinute; },
        [](Segment &s, double v) { s.generator.bumps.perMinute = v; }, none);
    addNumber(
        bumps, QStringLiteral("bumpDuration"), tr("Bump duration:"), tr("How long one bump takes"),
        0.1, 10.0, 2, 0.1, [](const Segment &s) { return s.generator.bumps.bumpDuration; },
        [](Segment &s, double v) { s.generator.bumps.bumpDuration = v; }, seconds);
    addNumber(
        bumps, QStringLiteral("bumpsSeed"), tr("Seed:"),
        tr("The same seed gives the same bumps, bit for bit"), 0, 1e9, 0, 1,
        [](const Segment &s) { return double(s.generator.bumps.seed); },
        [](Segment &s, double v) { s.generator.bumps.seed = std::uint64_t(v); }, none);
    layout->addWidget(m_bumpsBox);

    // Waves.
    m_wavesBox = new QGroupBox(tr("Waves"));
    auto *waves = new QFormLayout(m_wavesBox);
    addChoice(
        waves, QStringLiteral("spectrum"), tr("Spectrum:"),
        {{tr("JONSWAP"), int(planner::WavesParams::Spectrum::Jonswap)},
         {tr("Pierson-Moskowitz"), int(planner::WavesParams::Spectrum::PiersonMoskowitz)}},
        [](const Segment &s) { return int(s.generator.waves.spectrum); },
        [](Segment &s, int v) { s.generator.waves.spectrum = planner::WavesParams::Spectrum(v); });
    addNumber(
        waves, QStringLiteral("significantHeight"), tr("Significant height:"),
        tr("H_s of the sea state"), 0.01, 20.0, 2, 0.1,
        [](const Segment &s) { return s.generator.waves.significantHeight; },
        [](Segment &s, double v) { s.generator.waves.significantHeight = v; },
        [](const Segment &) { return tr(" m"); });
    addNumber(
        waves, QStringLiteral("peakPeriod"), tr("Peak period:"), tr("T_p of the sea state"), 1.0,
        30.0, 1, 0.5, [](const Segment &s) { return s.generator.waves.peakPeriod; },
        [](Segment &s, double v) { s.generator.waves.peakPeriod = v; }, seconds);
    addNumber(
        waves, QStringLiteral("gamma"), tr("Peak enhancement:"),
        tr("JONSWAP's gamma (1: Pierson-Moskowitz)"), 1.0, 10.0, 1, 0.1,
        [](const Segment &s) { return s.generator.waves.gamma; },
        [](Segment &s, double v) { s.generator.waves.gamma = v; }, none);
    addNumber(
        waves, QStringLiteral("heading"), tr("Heading:"),
        tr("Where the waves come from, from the board's x axis"), -180.0, 180.0, 0, 15.0,
        [](const Segment &s) { return s.generator.waves.heading / kDegree; },
        [](Segment &s, double v) { s.generator.waves.heading = v * kDegree; },
        [](const Segment &) { return QStringLiteral(" \u00b0"); });
    addNumber(
        waves, QStringLiteral("heaveScale"), tr("Heave per metre:"),
        tr("Platform heave per metre of wave elevation"), 0.0, 200.0, 1, 1.0,
        [](const Segment &s) { return s.generator.waves.heaveScale; },
        [](Segment &s, double v) { s.generator.waves.heaveScale = v; },
        [](const Segment &) { return tr(" mm/m"); });
    addNumber(
        waves, QStringLiteral("tiltScale"), tr("Tilt scale:"),
        tr("Platform tilt per unit of surface slope"), 0.0, 5.0, 2, 0.1,
        [](const Segment &s) { return s.generator.waves.tiltScale; },
        [](Segment &s, double v) { s.generator.waves.tiltScale = v; }, none);
    addNumber(
        waves, QStringLiteral("wavesSeed"), tr("Seed:"),
        tr("The same seed gives the same sea, bit for bit"), 0, 1e9, 0, 1,
        [](const Segment &s) { return double(s.generator.waves.seed); },
        [](Segment &s, double v) { s.generator.waves.seed = std::uint64_t(v); }, none);
    layout->addWidget(m_wavesBox);

    // Earthquake.
    m_quakeBox = new QGroupBox(tr("Earthquake"));
    m_quakeForm = new QFormLayout(m_quakeBox);
    auto *quake = m_quakeForm;
    using Source = planner::EarthquakeParams::Source;
    addChoice(
        quake, QStringLiteral("quakeSource"), tr("Source:"),
        {{tr("Synthetic (Kanai-Tajimi)"), int(Source::Synthetic)},
         {tr("Recorded ground acceleration"), int(Source::Record)}},
        [](const Segment &s) { return int(s.generator.earthquake.source); },
        [](Segment &s, int v) { s.generator.earthquake.source = Source(v); });
    addText(
        quake, QStringLiteral("recordFile"), tr("Record:"),
        tr("CSV of time and acceleration, or PEER AT2; relative to the project's folder"),
        [](const Segment &s) { return s.generator.recordFile; },
        [](Segment &s, const QString &v) { s.generator.recordFile = v; },
        tr("Ground acceleration records (*.csv *.at2 *.AT2);;All files (*)"));
    addChoice(
        quake, QStringLiteral("recordUnit"), tr("Record's unit:"),
        {{tr("g"), 1}, {tr("m/s\u00b2"), 0}},
        [](const Segment &s) { return s.generator.recordInG ? 1 : 0; },
        [](Segment &s, int v) { s.generator.recordInG = v == 1; });
    addChoice(
        quake, QStringLiteral("quakeAxis"), tr("Axis:"),
        {{axisName(planner::PoseAxis::X), int(planner::PoseAxis::X)},
         {axisName(planner::PoseAxis::Y), int(planner::PoseAxis::Y)}},
        [](const Segment &s) { return int(s.generator.earthquake.axis); },
        [](Segment &s, int v) { s.generator.earthquake.axis = planner::PoseAxis(v); });
    addNumber(
        quake, QStringLiteral("peakDisplacement"), tr("Largest displacement:"),
        tr("The ground motion is scaled so that its largest offset is this"), 0.1, 300.0, 1, 1.0,
        [](const Segment &s) { return s.generator.earthquake.peakDisplacement; },
        [](Segment &s, double v) { s.generator.earthquake.peakDisplacement = v; },
        [](const Segment &) { return QStringLiteral(" mm"); });
    addNumber(
        quake, QStringLiteral("timeScale"), tr("Time scale:"),
        tr("Platform seconds per second of the earthquake (above 1: slower)"), 0.1, 10.0, 2, 0.1,
        [](const Segment &s) { return s.generator.earthquake.timeScale; },
        [](Segment &s, double v) { s.generator.earthquake.timeScale = v; }, none);
    addNumber(
        quake, QStringLiteral("groundFrequency"), tr("Ground frequency:"),
        tr("The Kanai-Tajimi ground filter's frequency"), 0.1, 20.0, 2, 0.1,
        [](const Segment &s) { return s.generator.earthquake.groundFrequencyHz; },
        [](Segment &s, double v) { s.generator.earthquake.groundFrequencyHz = v; }, hertz);
    addNumber(
        quake, QStringLiteral("groundDamping"), tr("Ground damping:"),
        tr("The Kanai-Tajimi ground filter's damping ratio"), 0.05, 2.0, 2, 0.05,
        [](const Segment &s) { return s.generator.earthquake.groundDamping; },
        [](Segment &s, double v) { s.generator.earthquake.groundDamping = v; }, none);
    addNumber(
        quake, QStringLiteral("buildUp"), tr("Build-up:"), tr("The rise to full strength"), 0.0,
        60.0, 1, 0.5, [](const Segment &s) { return s.generator.earthquake.buildUp; },
        [](Segment &s, double v) { s.generator.earthquake.buildUp = v; }, seconds);
    addNumber(
        quake, QStringLiteral("strongMotion"), tr("Strong motion:"), tr("Time at full strength"),
        0.1, 300.0, 1, 0.5, [](const Segment &s) { return s.generator.earthquake.strongMotion; },
        [](Segment &s, double v) { s.generator.earthquake.strongMotion = v; }, seconds);
    addNumber(
        quake, QStringLiteral("decay"), tr("Decay rate:"),
        tr("How fast the shaking dies away after the strong motion"), 0.01, 10.0, 2, 0.05,
        [](const Segment &s) { return s.generator.earthquake.decay; },
        [](Segment &s, double v) { s.generator.earthquake.decay = v; },
        [](const Segment &) { return tr(" 1/s"); });
    addNumber(
        quake, QStringLiteral("quakeSeed"), tr("Seed:"),
        tr("The same seed gives the same earthquake, bit for bit"), 0, 1e9, 0, 1,
        [](const Segment &s) { return double(s.generator.earthquake.seed); },
        [](Segment &s, double v) { s.generator.earthquake.seed = std::uint64_t(v); }, none);
    layout->addWidget(m_quakeBox);

    // Washout.
    m_washoutBox = new QGroupBox(tr("Washout"));
    auto *washout = new QFormLayout(m_washoutBox);
    addText(
        washout, QStringLiteral("recordingFile"), tr("Recording:"),
        tr("CSV of time, ax, ay, az (m/s\u00b2) and p, q, r (\u00b0/s); relative to the "
           "project's folder"),
        [](const Segment &s) { return s.washout.recordingFile; },
        [](Segment &s, const QString &v) { s.washout.recordingFile = v; },
        tr("Vehicle recordings (*.csv);;All files (*)"));
    struct Channel
    {
        QString key, title;
        planner::WashoutFilter planner::WashoutParams::*filter;
    };
    const Channel channels[] = {
        {QStringLiteral("translation"), tr("Translation high-pass"),
         &planner::WashoutParams::translation},
        {QStringLiteral("tilt"), tr("Tilt low-pass"), &planner::WashoutParams::tilt},
        {QStringLiteral("rotation"), tr("Rotation high-pass"), &planner::WashoutParams::rotation},
    };
    for (const Channel &c : channels) {
        auto *title = new QLabel(QStringLiteral("<b>%1</b>").arg(c.title.toHtmlEscaped()));
        washout->addRow(title);
        const auto f = c.filter;
        addNumber(
            washout, c.key + QStringLiteral("Order"), tr("Order:"), tr("1 or 2"), 1, 2, 0, 1,
            [f](const Segment &s) { return double((s.washout.params.*f).order); },
            [f](Segment &s, double v) { (s.washout.params.*f).order = int(v); }, none);
        addNumber(
            washout, c.key + QStringLiteral("Frequency"), tr("Natural frequency:"),
            tr("The filter's natural (or corner) frequency"), 0.01, 50.0, 3, 0.05,
            [f](const Segment &s) { return (s.washout.params.*f).naturalFrequency; },
            [f](Segment &s, double v) { (s.washout.params.*f).naturalFrequency = v; },
            [](const Segment &) { return tr(" rad/s"); });
        addNumber(
            washout, c.key + QStringLiteral("Damping"), tr("Damping:"),
            tr("The damping ratio (second order only)"), 0.05, 5.0, 3, 0.05,
            [f](const Segment &s) { return (s.washout.params.*f).damping; },
            [f](Segment &s, double v) { (s.washout.params.*f).damping = v; }, none);
        addNumber(
            washout, c.key + QStringLiteral("Scale"), tr("Scale:"),
            tr("The gain on the channel's input"), 0.0, 5.0, 2, 0.05,
            [f](const Segment &s) { return (s.washout.params.*f).scale; },
            [f](Segment &s, double v) { (s.washout.params.*f).scale = v; }, none);
    }
    washout->addRow(new QLabel(QStringLiteral("<b>%1</b>").arg(tr("Limits").toHtmlEscaped())));
    addNumber(
        washout, QStringLiteral("returnFrequency"), tr("Return to centre:"),
        tr("The first-order return-to-centre high-pass (0: none)"), 0.0, 10.0, 3, 0.025,
        [](const Segment &s) { return s.washout.params.returnFrequency; },
        [](Segment &s, double v) { s.washout.params.returnFrequency = v; },
        [](const Segment &) { return tr(" rad/s"); });
    addNumber(
        washout, QStringLiteral("tiltRateLimit"), tr("Tilt rate limit:"),
        tr("The fastest tilt coordination may tilt, below what a trainee notices"), 0.1, 30.0, 1,
        0.5, [](const Segment &s) { return s.washout.params.tiltRateLimit / kDegree; },
        [](Segment &s, double v) { s.washout.params.tiltRateLimit = v * kDegree; },
        [](const Segment &) { return tr(" \u00b0/s"); });
    addNumber(
        washout, QStringLiteral("tiltLimit"), tr("Tilt limit:"), tr("The largest tilt"), 0.1, 30.0,
        1, 0.5, [](const Segment &s) { return s.washout.params.tiltLimit / kDegree; },
        [](Segment &s, double v) { s.washout.params.tiltLimit = v * kDegree; },
        [](const Segment &) { return QStringLiteral(" \u00b0"); });
    addNumber(
        washout, QStringLiteral("filterRate"), tr("Filter rate:"),
        tr("The rate the filters run at (the recording is interpolated onto it)"), 10.0, 2000.0, 0,
        10.0, [](const Segment &s) { return s.washout.params.filterHz; },
        [](Segment &s, double v) { s.washout.params.filterHz = v; }, hertz);
    layout->addWidget(m_washoutBox);

    // Generator and washout: sampling, fit to limits, the preview.
    m_signalBox = new QGroupBox(tr("Sampling and limits"));
    auto *signal = new QFormLayout(m_signalBox);
    addNumber(
        signal, QStringLiteral("sampleRate"), tr("Via points a second:"),
        tr("The signal is sampled onto pinned via points at this rate"), 1.0, 100.0, 1, 1.0,
        [](const Segment &s) { return s.sampleHz; }, [](Segment &s, double v) { s.sampleHz = v; },
        hertz);
    // The centre the signal plays around: a workspace row, as the via-point table shows one.
    auto *centre = new QWidget;
    auto *centreLayout = new QGridLayout(centre);
    centreLayout->setContentsMargins(0, 0, 0, 0);
    for (int a = 0; a < planner::kPoseAxes; ++a) {
        const planner::PoseAxis axis = kAxes[a];
        centreLayout->addWidget(new QLabel(axisName(axis)), 0, a);
        centreLayout->addWidget(
            makeNumber(
                QStringLiteral("centre_") + axisName(axis),
                tr("The pose the signal plays around (a workspace row: mm and degrees)"),
                isAngular(axis) ? -30.0 : -150.0, isAngular(axis) ? 30.0 : 150.0, 1,
                isAngular(axis) ? 0.5 : 1.0,
                [a](const Segment &seg) { return seg.centre[std::size_t(a)]; },
                [a](Segment &seg, double v) { seg.centre[std::size_t(a)] = v; },
                [axis](const Segment &) { return unitSuffix(axis); }),
            1, a);
    }
    signal->addRow(tr("Centre:"), centre);
    auto *fit = new QCheckBox(tr("Fit to limits"));
    fit->setObjectName(QStringLiteral("fitToLimits"));
    fit->setToolTip(tr("Scale the amplitude down to the largest that plans within every limit "
                       "of the platform"));
    connect(fit, &QCheckBox::toggled, this,
            [this](bool on) { commit([on](Segment &s) { s.fitToLimits = on; }, EditKey::None); });
    m_refreshers.push_back([fit](const Segment &s) { fit->setChecked(s.fitToLimits); });
    signal->addRow(fit);
    m_fit = new QLabel;
    m_fit->setObjectName(QStringLiteral("fitResult"));
    m_fit->setWordWrap(true);
    m_fit->setTextInteractionFlags(Qt::TextSelectableByMouse);
    signal->addRow(m_fit);
    m_preview = new SegmentPreview;
    signal->addRow(m_preview);
    layout->addWidget(m_signalBox);
    layout->addStretch(1);
}

void SegmentForm::refresh()
{
    const auto &segments = m_document->project().segments;
    const bool valid = m_index >= 0 && m_index < int(segments.size());
    for (QWidget *box : {static_cast<QWidget *>(m_common), static_cast<QWidget *>(m_holdBox),
                         static_cast<QWidget *>(m_viaBox), static_cast<QWidget *>(m_generatorBox),
                         static_cast<QWidget *>(m_signalBox), static_cast<QWidget *>(m_washoutBox),
                         static_cast<QWidget *>(m_sineBox), static_cast<QWidget *>(m_sumBox),
                         static_cast<QWidget *>(m_bumpsBox), static_cast<QWidget *>(m_wavesBox),
                         static_cast<QWidget *>(m_quakeBox)})
        box->setVisible(false);
    if (!valid) {
        m_title->setText(tr("Select a segment on the timeline to edit it."));
        m_preview->clear();
        return;
    }
    const Segment &s = segments[std::size_t(m_index)];
    m_title->setText(tr("Segment %1 of %2").arg(m_index + 1).arg(segments.size()));
    m_refreshing = true;
    for (const auto &refresh : m_refreshers)
        refresh(s);
    m_refreshing = false;
    m_common->setVisible(true);
    m_holdBox->setVisible(s.kind == SegmentKind::Hold);
    m_viaBox->setVisible(s.kind == SegmentKind::ViaPoints);
    m_generatorBox->setVisible(s.kind == SegmentKind::Generator);
    m_washoutBox->setVisible(s.kind == SegmentKind::Washout);
    m_signalBox->setVisible(s.kind == SegmentKind::Generator || s.kind == SegmentKind::Washout);
    m_sineBox->setVisible(isGenerator(s, GeneratorKind::Sine));
    m_sumBox->setVisible(isGenerator(s, GeneratorKind::SumOfSines));
    m_bumpsBox->setVisible(isGenerator(s, GeneratorKind::Bumps));
    m_wavesBox->setVisible(isGenerator(s, GeneratorKind::Waves));
    m_quakeBox->setVisible(isGenerator(s, GeneratorKind::Earthquake));
    if (isGenerator(s, GeneratorKind::Earthquake)) {
        const bool record =
            s.generator.earthquake.source == planner::EarthquakeParams::Source::Record;
        for (const char *name : {"recordFile", "recordUnit"})
            if (auto *w = findChild<QWidget *>(QString::fromLatin1(name)))
                m_quakeForm->setRowVisible(w->parentWidget() == m_quakeBox ? w : w->parentWidget(),
                                           record);
        for (const char *name :
             {"groundFrequency", "groundDamping", "buildUp", "strongMotion", "decay", "quakeSeed"})
            if (auto *w = findChild<QWidget *>(QString::fromLatin1(name)))
                m_quakeForm->setRowVisible(w, !record);
    }
    updatePreview();
}

void SegmentForm::updatePreview()
{
    const auto &segments = m_document->project().segments;
    if (m_index < 0 || m_index >= int(segments.size()))
        return;
    const SegmentKind kind = segments[std::size_t(m_index)].kind;
    if (kind == SegmentKind::Generator || kind == SegmentKind::Washout)
        m_preview->request(segments[std::size_t(m_index)], m_document->filePath());
}

void SegmentForm::setPlan(std::optional<planner::SegmentPlan> plan, const QString &message)
{
    QString text;
    QString style;
    if (plan) {
        if (std::isfinite(plan->fitScale)) {
            text = tr("Fitted to %1 % of the amplitude.")
                       .arg(QString::number(plan->fitScale * 100.0, 'f', 0));
        } else if (plan->problem == planner::SegmentPlan::Problem::NoAmplitude) {
            text = message; // the impossible motion, worded by the model
            style = QStringLiteral("color: #a00000;");
        } else if (plan->problem != planner::SegmentPlan::Problem::None) {
            const auto &segments = m_document->project().segments;
            const bool signal = m_index >= 0 && m_index < int(segments.size()) &&
                                segments[std::size_t(m_index)].kind != SegmentKind::Hold &&
                                segments[std::size_t(m_index)].kind != SegmentKind::ViaPoints &&
                                !segments[std::size_t(m_index)].fitToLimits;
            text = signal ? tr("%1 Fit to limits scales it down to what the platform can play.")
                                .arg(message)
                          : message;
            style = QStringLiteral("color: #a00000;");
        }
    }
    m_fit->setText(text);
    m_fit->setStyleSheet(style);
    m_fit->setVisible(!text.isEmpty());
}

QString SegmentForm::fitText() const
{
    return m_fit->text();
}

} // namespace bs::widgets
