#include "widgets/transport_bar.h"

#include "widgets/playback_clock.h"

#include <QAction>
#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QSlider>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QToolButton>

#include <array>
#include <cmath>

namespace bs::widgets {

namespace {

constexpr std::array kRates{0.25, 1.0, 2.0};
//! The scrubber counts milliseconds.
constexpr double kScrubberUnitsPerSecond = 1000.0;

int scrubberUnits(double seconds)
{
    return int(std::lround(seconds * kScrubberUnitsPerSecond));
}

//! "Play (Space)": the action's name and its key, as the tooltip of its button.
QString withShortcut(const QString &name, const QAction *action)
{
    //: A button's tooltip: %1 what it does, %2 its key.
    return TransportBar::tr("%1 (%2)").arg(name,
                                           action->shortcut().toString(QKeySequence::NativeText));
}

//! "12.34 s / 60.00 s".
QString readout(const QLocale &locale, double time, double duration)
{
    //: The time read-out: %1 the time cursor, %2 the length of the motion, in seconds.
    return TransportBar::tr("%1 s / %2 s")
        .arg(locale.toString(time, 'f', 2), locale.toString(duration, 'f', 2));
}

//! A slider whose handle jumps to a click in its groove (a QSlider steps a page towards it), then
//! follows the drag: what a scrubber of a player does.
class Scrubber : public QSlider
{
public:
    using QSlider::QSlider;

protected:
    void mousePressEvent(QMouseEvent *event) override
    {
        if (event->button() == Qt::LeftButton && maximum() > minimum()) {
            QStyleOptionSlider option;
            initStyleOption(&option);
            const QRect handle =
                style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle, this);
            const QRect groove =
                style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderGroove, this);
            const QPoint at = event->position().toPoint();
            if (!handle.contains(at))
                setValue(QStyle::sliderValueFromPosition(
                    minimum(), maximum(), at.x() - groove.x() - handle.width() / 2,
                    groove.width() - handle.width(), option.upsideDown));
        }
        QSlider::mousePressEvent(event); // the handle is under the pointer now: a drag begins
    }
};

QToolButton *addButton(QHBoxLayout *layout, QAction *action)
{
    auto *button = new QToolButton;
    button->setDefaultAction(action);
    button->setAutoRaise(true);
    // As in a toolbar: a click leaves the focus where it was (the table, a chart), and Space on a
    // focused step button could only mean play, which would surprise.
    button->setFocusPolicy(Qt::NoFocus);
    layout->addWidget(button);
    return button;
}

} // namespace

TransportBar::TransportBar(PlaybackClock *clock, QWidget *parent)
    : QWidget(parent)
    , m_clock(clock)
{
    // Only where the focus is inside this bar (or a widget the action is added to): Space edits
    // in the via-point table and types in text fields.
    const auto makeAction = [this](const QKeySequence &key, auto slot) {
        auto *action = new QAction(this);
        action->setShortcut(key);
        action->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        connect(action, &QAction::triggered, m_clock, slot);
        addAction(action);
        return action;
    };
    m_playAction = makeAction(QKeySequence(Qt::Key_Space), &PlaybackClock::togglePlay);
    m_stepBackwardAction =
        makeAction(QKeySequence(Qt::ALT | Qt::Key_Left), &PlaybackClock::stepBackward);
    m_stepForwardAction =
        makeAction(QKeySequence(Qt::ALT | Qt::Key_Right), &PlaybackClock::stepForward);
    m_playAction->setObjectName(QStringLiteral("playAction"));
    m_stepBackwardAction->setObjectName(QStringLiteral("stepBackwardAction"));
    m_stepForwardAction->setObjectName(QStringLiteral("stepForwardAction"));

    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(4, 2, 4, 2);
    addButton(layout, m_stepBackwardAction);
    m_playButton = addButton(layout, m_playAction);
    addButton(layout, m_stepForwardAction);

    m_rate = new QComboBox;
    for (double rate : kRates)
        m_rate->addItem(QString(), rate);
    layout->addWidget(m_rate);

    m_scrubber = new Scrubber(Qt::Horizontal);
    m_scrubber->setSingleStep(scrubberUnits(PlaybackClock::kStepSeconds));
    m_scrubber->setPageStep(scrubberUnits(1.0));
    layout->addWidget(m_scrubber, 1);

    m_time = new QLabel;
    m_time->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    layout->addWidget(m_time);

    connect(m_rate, &QComboBox::currentIndexChanged, this, [this](int index) {
        if (!m_syncing && index >= 0)
            m_clock->setRate(m_rate->itemData(index).toDouble());
    });
    connect(m_scrubber, &QSlider::valueChanged, this, [this](int value) {
        if (!m_syncing)
            m_clock->setTime(value / kScrubberUnitsPerSecond);
    });
    // The clock may have moved on while the hand held the scrubber (playback goes on).
    connect(m_scrubber, &QSlider::sliderReleased, this, &TransportBar::sync);
    connect(m_clock, &PlaybackClock::timeChanged, this, &TransportBar::sync);
    connect(m_clock, &PlaybackClock::playingChanged, this, &TransportBar::sync);
    connect(m_clock, &PlaybackClock::rateChanged, this, &TransportBar::sync);
    connect(m_clock, &PlaybackClock::durationChanged, this, &TransportBar::sync);

    retranslate();
}

QString TransportBar::timeText() const
{
    return readout(locale(), m_clock->time(), m_clock->duration());
}

void TransportBar::changeEvent(QEvent *event)
{
    QWidget::changeEvent(event);
    switch (event->type()) {
    case QEvent::LanguageChange:
    case QEvent::LocaleChange:
    case QEvent::StyleChange:
        retranslate();
        break;
    default:
        break;
    }
}

void TransportBar::retranslate()
{
    const QString step = locale().toString(PlaybackClock::kStepSeconds);
    m_stepBackwardAction->setText(tr("Step back"));
    m_stepBackwardAction->setToolTip(
        withShortcut(tr("Step back %1 s").arg(step), m_stepBackwardAction));
    m_stepBackwardAction->setIcon(style()->standardIcon(QStyle::SP_MediaSeekBackward));
    m_stepForwardAction->setText(tr("Step forward"));
    m_stepForwardAction->setToolTip(
        withShortcut(tr("Step forward %1 s").arg(step), m_stepForwardAction));
    m_stepForwardAction->setIcon(style()->standardIcon(QStyle::SP_MediaSeekForward));
    m_playAction->setText(QString()); // sync() words it for the state it is in
    for (int i = 0; i < m_rate->count(); ++i)
        //: A playback speed: %1 times real time.
        m_rate->setItemText(i, tr("%1\u00d7").arg(locale().toString(kRates[i])));
    m_rate->setToolTip(tr("Playback speed relative to real time"));
    m_rate->setAccessibleName(tr("Playback speed"));
    m_scrubber->setToolTip(tr("Playback position: drag to move the time cursor"));
    m_scrubber->setAccessibleName(tr("Playback position"));
    m_time->setToolTip(tr("Time cursor / length of the motion"));
    sync();
}

void TransportBar::sync()
{
    m_syncing = true;
    const bool hasPlan = m_clock->duration() > 0.0;
    for (QAction *action : {m_playAction, m_stepBackwardAction, m_stepForwardAction})
        action->setEnabled(hasPlan);
    m_rate->setEnabled(hasPlan);
    m_scrubber->setEnabled(hasPlan);
    m_time->setEnabled(hasPlan);

    const QString playText = m_clock->isPlaying() ? tr("Pause") : tr("Play");
    if (m_playAction->text() != playText) { // not every frame: a new icon repaints the button
        m_playAction->setText(playText);
        m_playAction->setToolTip(withShortcut(playText, m_playAction));
        m_playAction->setIcon(style()->standardIcon(m_clock->isPlaying() ? QStyle::SP_MediaPause
                                                                         : QStyle::SP_MediaPlay));
    }

    int rateIndex = -1;
    for (int i = 0; i < m_rate->count(); ++i)
        if (m_rate->itemData(i).toDouble() == m_clock->rate())
            rateIndex = i;
    m_rate->setCurrentIndex(rateIndex);

    m_scrubber->setRange(0, scrubberUnits(m_clock->duration()));
    if (!m_scrubber->isSliderDown()) // the user's hand holds it; the clock follows the hand
        m_scrubber->setValue(scrubberUnits(m_clock->time()));

    m_time->setText(timeText());
    // Wide enough for the longest read-out of this plan, so the bar does not jiggle as it plays.
    const QString widest = readout(locale(), m_clock->duration(), m_clock->duration());
    m_time->setMinimumWidth(m_time->fontMetrics().horizontalAdvance(widest));
    m_syncing = false;
}

} // namespace bs::widgets
