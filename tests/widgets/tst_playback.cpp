// The one clock and the transport bar (issue 11): playback at 0.25x, 1x and 2x ends at the
// duration within a frame and keeps the event loop free, a late frame does not drift, pause, the
// end, stepping and a new plan; the bar's scrubber, read-out, speed, keys and language.
// Playback runs on a test-owned time source that advances one frame per reading, so no test
// waits for wall time (the one real-time test asserts no duration).
#include "widgets/playback_clock.h"
#include "widgets/transport_bar.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <QTranslator>
#include <QVBoxLayout>

#include <cmath>

using namespace bs::widgets;

namespace {

constexpr qint64 kFrameNs = qint64(PlaybackClock::kFrameMs) * 1000000;
constexpr int kPlaybackTimeoutMs = 60000; // only against hangs: the frames come at once

//! A monotonic clock the test moves: `now` [ns], advanced by `perReading` after each reading.
struct FakeSource
{
    qint64 now = 0;
    qint64 perReading = 0;
    int readings = 0;

    PlaybackClock::TimeSource source()
    {
        return [this] {
            ++readings;
            const qint64 t = now;
            now += perReading;
            return t;
        };
    }
    //! The last value the clock read [s].
    double lastRead() const { return double(now - perReading) / 1e9; }
};

//! Moves the fake source to `ns` and waits for the frame that reads it.
[[nodiscard]] bool frameAt(FakeSource &fake, QSignalSpy &times, qint64 ns)
{
    fake.now = ns;
    return times.wait(kPlaybackTimeoutMs);
}

//! The clock's frame timer, made to fire at once: the fake source, not the wall, sets the pace.
QTimer *speedUp(PlaybackClock &clock)
{
    auto *timer = clock.findChild<QTimer *>();
    if (timer)
        timer->setInterval(0);
    return timer;
}

//! Words every string of the transport bar as «source», to see the bar retranslate itself.
class MarkingTranslator : public QTranslator
{
public:
    bool isEmpty() const override { return false; }
    QString translate(const char *context, const char *sourceText, const char *, int) const override
    {
        if (qstrcmp(context, "bs::widgets::TransportBar") != 0)
            return {};
        return QStringLiteral("\u00ab") + QString::fromUtf8(sourceText) + QStringLiteral("\u00bb");
    }
};

} // namespace

class TestPlayback : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();

    void frameTimerIsPreciseAtTheFrameInterval();
    void playsSixtySecondsAndKeepsTheLoopFree();
    void rateSetsTheRealTimeTaken_data();
    void rateSetsTheRealTimeTaken();
    void lateFrameDoesNotDrift();
    void pauseKeepsTheTime();
    void playAtTheEndRestartsAndNothingWithoutPlan();
    void newDurationPausesAndClamps();
    void stepsPauseAndClamp();
    void signalsOnlyOnRealChanges();
    void realTimePlaybackFinishes();

    void controlsDisabledWithoutPlan();
    void scrubberFollowsTheClockWithoutEcho();
    void draggingTheScrubberSetsTheClock();
    void clickInTheScrubberJumpsThere();
    void readoutInTheWindowsLocale();
    void rateBoxSetsTheRate();
    void playButtonAndKeys();
    void retranslatesLive();
};

void TestPlayback::initTestCase()
{
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
}

void TestPlayback::frameTimerIsPreciseAtTheFrameInterval()
{
    PlaybackClock clock;
    auto *timer = clock.findChild<QTimer *>();
    QVERIFY(timer);
    QCOMPARE(timer->timerType(), Qt::PreciseTimer);
    QCOMPARE(timer->interval(), PlaybackClock::kFrameMs);
}

void TestPlayback::playsSixtySecondsAndKeepsTheLoopFree()
{
    // The "done when": 1x over 60 s ends at 60 s +- one frame, the window responsive.
    QWidget window;
    auto *edit = new QLineEdit(&window);
    PlaybackClock clock;
    auto *bar = new TransportBar(&clock, &window);
    auto *layout = new QVBoxLayout(&window);
    layout->addWidget(edit);
    layout->addWidget(bar);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));

    FakeSource fake;
    fake.perReading = kFrameNs;
    clock.setTimeSource(fake.source());
    QVERIFY(speedUp(clock));
    clock.setDuration(60.0);

    int frames = 0;
    bool posted = false, typed = false;
    double postedAt = -1.0, typedAt = -1.0;
    QString typedText;
    bool playingWhenPosted = false, playingWhenTyped = false;
    connect(&clock, &PlaybackClock::timeChanged, &window, [&](double t) {
        ++frames;
        if (t >= 20.0 && !typed) { // a queued call and keys typed into a field, mid-playback
            typed = true;
            QTimer::singleShot(0, &window, [&] {
                typedAt = clock.time();
                playingWhenTyped = clock.isPlaying();
                QTest::keyClicks(edit, QStringLiteral("12.5"));
                typedText = edit->text();
            });
        }
        if (t >= 30.0 && !posted) { // a key press posted as the window system would
            posted = true;
            QCoreApplication::postEvent(edit, new QKeyEvent(QEvent::KeyPress, Qt::Key_X,
                                                            Qt::NoModifier, QStringLiteral("x")));
        }
    });
    connect(edit, &QLineEdit::textChanged, &window, [&](const QString &text) {
        if (text.endsWith(QLatin1Char('x'))) {
            postedAt = clock.time();
            playingWhenPosted = clock.isPlaying();
        }
    });
    QSignalSpy finished(&clock, &PlaybackClock::finished);
    QSignalSpy playing(&clock, &PlaybackClock::playingChanged);
    clock.play();
    QVERIFY(finished.wait(kPlaybackTimeoutMs));

    QCOMPARE(finished.count(), 1);
    QCOMPARE(clock.time(), 60.0);
    QVERIFY(!clock.isPlaying());
    QCOMPARE(playing.count(), 2); // on, then off at the end
    const double expectedFrames = 60.0 / (PlaybackClock::kFrameMs / 1000.0);
    QVERIFY2(std::abs(frames - expectedFrames) <= 1.0,
             qPrintable(QStringLiteral("%1 frames, not %2 +- 1").arg(frames).arg(expectedFrames)));
    // The last frame read the source within a frame of 60 s.
    QVERIFY2(std::abs(fake.lastRead() - 60.0) <= PlaybackClock::kFrameMs / 1000.0,
             qPrintable(QString::number(fake.lastRead())));

    QVERIFY2(playingWhenTyped && typedAt >= 20.0 && typedAt < 60.0,
             qPrintable(QString::number(typedAt)));
    QCOMPARE(typedText, QStringLiteral("12.5"));
    QVERIFY2(playingWhenPosted && postedAt >= 30.0 && postedAt < 60.0,
             qPrintable(QString::number(postedAt)));
    QCOMPARE(edit->text(), QStringLiteral("12.5x"));
    QCOMPARE(bar->timeText(), QStringLiteral("60.00 s / 60.00 s"));
    QCOMPARE(bar->scrubber()->value(), bar->scrubber()->maximum());
}

void TestPlayback::rateSetsTheRealTimeTaken_data()
{
    QTest::addColumn<double>("rate");
    QTest::newRow("0.25x: four times as long") << 0.25;
    QTest::newRow("1x") << 1.0;
    QTest::newRow("2x: half as long") << 2.0;
}

void TestPlayback::rateSetsTheRealTimeTaken()
{
    QFETCH(double, rate);
    constexpr double duration = 10.0;
    PlaybackClock clock;
    FakeSource fake;
    fake.perReading = kFrameNs;
    clock.setTimeSource(fake.source());
    QVERIFY(speedUp(clock));
    clock.setDuration(duration);
    clock.setRate(rate);
    QSignalSpy finished(&clock, &PlaybackClock::finished);
    clock.play();
    QVERIFY(finished.wait(kPlaybackTimeoutMs));
    QCOMPARE(clock.time(), duration);
    const double frame = PlaybackClock::kFrameMs / 1000.0;
    QVERIFY2(std::abs(fake.lastRead() - duration / rate) <= frame,
             qPrintable(QStringLiteral("%1 s of the source, not %2 s")
                            .arg(fake.lastRead())
                            .arg(duration / rate)));
}

void TestPlayback::lateFrameDoesNotDrift()
{
    PlaybackClock clock;
    FakeSource fake; // moves only when the test moves it
    clock.setTimeSource(fake.source());
    clock.setDuration(60.0);
    clock.setTime(5.0);
    clock.setRate(2.0);
    QSignalSpy times(&clock, &PlaybackClock::timeChanged);
    clock.play();

    QVERIFY(frameAt(fake, times, 500'000'000)); // one frame came half a second late
    QCOMPARE(clock.time(), 6.0);                // 5 s + 2 x 0.5 s, not 5 s + 2 x one frame
    QVERIFY(frameAt(fake, times, 516'000'000));
    QVERIFY(std::abs(clock.time() - 6.032) < 1e-12);

    // Moving the cursor while playing: playback goes on from there.
    clock.setTime(10.0);
    QCOMPARE(clock.time(), 10.0);
    QVERIFY(frameAt(fake, times, 1'016'000'000));
    QCOMPARE(clock.time(), 11.0);

    // A new speed while playing: what was played stays, the rest goes at the new speed.
    clock.setRate(0.25);
    QVERIFY(frameAt(fake, times, 2'016'000'000));
    QCOMPARE(clock.time(), 11.25);
    QVERIFY(clock.isPlaying());
}

void TestPlayback::pauseKeepsTheTime()
{
    PlaybackClock clock;
    FakeSource fake;
    clock.setTimeSource(fake.source());
    clock.setDuration(60.0);
    QSignalSpy times(&clock, &PlaybackClock::timeChanged);
    clock.play();
    QVERIFY(frameAt(fake, times, 3'000'000'000));
    QCOMPARE(clock.time(), 3.0);

    clock.pause();
    QVERIFY(!clock.isPlaying());
    times.clear();
    fake.now = 13'000'000'000;
    QCoreApplication::processEvents();
    QCOMPARE(clock.time(), 3.0);
    QCOMPARE(times.count(), 0);

    clock.play(); // on from the paused time, not from where the source went meanwhile
    QVERIFY(frameAt(fake, times, 14'000'000'000));
    QCOMPARE(clock.time(), 4.0);
}

void TestPlayback::playAtTheEndRestartsAndNothingWithoutPlan()
{
    PlaybackClock clock;
    FakeSource fake;
    clock.setTimeSource(fake.source());
    QSignalSpy playing(&clock, &PlaybackClock::playingChanged);
    clock.play(); // no plan: nothing to play
    QVERIFY(!clock.isPlaying());
    QCOMPARE(playing.count(), 0);
    clock.togglePlay();
    QVERIFY(!clock.isPlaying());

    clock.setDuration(60.0);
    clock.setTime(60.0);
    QSignalSpy times(&clock, &PlaybackClock::timeChanged);
    clock.play();
    QVERIFY(clock.isPlaying());
    QCOMPARE(clock.time(), 0.0);
    QCOMPARE(times.count(), 1);
    QVERIFY(frameAt(fake, times, 2'000'000'000));
    QCOMPARE(clock.time(), 2.0);
}

void TestPlayback::newDurationPausesAndClamps()
{
    PlaybackClock clock;
    FakeSource fake;
    clock.setTimeSource(fake.source());
    clock.setDuration(60.0);
    clock.setTime(40.0);
    clock.play();
    QSignalSpy durations(&clock, &PlaybackClock::durationChanged);
    QSignalSpy playing(&clock, &PlaybackClock::playingChanged);
    QSignalSpy times(&clock, &PlaybackClock::timeChanged);
    clock.setDuration(30.0);
    QVERIFY(!clock.isPlaying());
    QCOMPARE(playing.count(), 1);
    QCOMPARE(clock.duration(), 30.0);
    QCOMPARE(durations.count(), 1);
    QCOMPARE(durations.takeFirst().at(0).toDouble(), 30.0);
    QCOMPARE(clock.time(), 30.0);
    QCOMPARE(times.count(), 1);

    // The same length again (a new plan as long as the old): paused, nothing else changes.
    clock.play();
    clock.setDuration(30.0);
    QVERIFY(!clock.isPlaying());
    QCOMPARE(durations.count(), 0);

    // No plan: the cursor goes to 0; a length that is not a number is no plan.
    clock.setDuration(0.0);
    QCOMPARE(clock.time(), 0.0);
    clock.setDuration(std::nan(""));
    QCOMPARE(clock.duration(), 0.0);
    clock.setDuration(-5.0);
    QCOMPARE(clock.duration(), 0.0);
}

void TestPlayback::stepsPauseAndClamp()
{
    PlaybackClock clock;
    FakeSource fake;
    clock.setTimeSource(fake.source());
    clock.setDuration(60.0);
    clock.setTime(1.0);
    clock.play();
    clock.stepForward();
    QVERIFY(!clock.isPlaying());
    QVERIFY(std::abs(clock.time() - (1.0 + PlaybackClock::kStepSeconds)) < 1e-12);
    clock.stepBackward();
    QVERIFY(std::abs(clock.time() - 1.0) < 1e-12);

    QSignalSpy times(&clock, &PlaybackClock::timeChanged);
    clock.setTime(0.05);
    clock.stepBackward();
    QCOMPARE(clock.time(), 0.0);
    times.clear();
    clock.stepBackward();
    QCOMPARE(times.count(), 0);

    clock.setTime(59.95);
    clock.stepForward();
    QCOMPARE(clock.time(), 60.0);
    times.clear();
    clock.stepForward();
    QCOMPARE(times.count(), 0);
    QCOMPARE(clock.time(), 60.0);
}

void TestPlayback::signalsOnlyOnRealChanges()
{
    PlaybackClock clock;
    clock.setDuration(60.0);
    QSignalSpy times(&clock, &PlaybackClock::timeChanged);
    QSignalSpy rates(&clock, &PlaybackClock::rateChanged);
    QSignalSpy playing(&clock, &PlaybackClock::playingChanged);
    clock.setTime(5.0);
    clock.setTime(5.0);
    clock.setTime(std::nan(""));
    QCOMPARE(times.count(), 1);
    QCOMPARE(clock.time(), 5.0);
    clock.setTime(-3.0); // clamped
    clock.setTime(-1.0);
    QCOMPARE(times.count(), 2);
    QCOMPARE(clock.time(), 0.0);

    clock.setRate(1.0);
    clock.setRate(0.0);
    clock.setRate(-2.0);
    clock.setRate(std::nan(""));
    QCOMPARE(rates.count(), 0);
    QCOMPARE(clock.rate(), 1.0);
    clock.setRate(2.0);
    QCOMPARE(rates.count(), 1);

    clock.pause();
    QCOMPARE(playing.count(), 0);
    clock.play();
    clock.play();
    QCOMPARE(playing.count(), 1);
    clock.togglePlay();
    QCOMPARE(playing.count(), 2);
    QVERIFY(!clock.isPlaying());
}

void TestPlayback::realTimePlaybackFinishes()
{
    // The clock's own source: 2x over 1 s ends exactly at 1 s (how long it took is not asserted).
    PlaybackClock clock;
    clock.setDuration(1.0);
    clock.setRate(2.0);
    QSignalSpy finished(&clock, &PlaybackClock::finished);
    QSignalSpy times(&clock, &PlaybackClock::timeChanged);
    clock.play();
    QVERIFY(finished.wait(kPlaybackTimeoutMs));
    QCOMPARE(finished.count(), 1);
    QCOMPARE(clock.time(), 1.0);
    QVERIFY(!clock.isPlaying());
    QVERIFY(times.count() >= 1);
}

void TestPlayback::controlsDisabledWithoutPlan()
{
    PlaybackClock clock;
    TransportBar bar(&clock);
    const auto controls = [&] {
        QList<QWidget *> list{bar.scrubber(), bar.rateBox()};
        for (QToolButton *button : bar.findChildren<QToolButton *>())
            list << button;
        return list;
    };
    QCOMPARE(bar.findChildren<QToolButton *>().size(), 3);
    for (QWidget *w : controls())
        QVERIFY2(!w->isEnabled(), w->metaObject()->className());
    for (QAction *a : {bar.playAction(), bar.stepBackwardAction(), bar.stepForwardAction()})
        QVERIFY(!a->isEnabled());
    bar.playAction()->trigger();
    QVERIFY(!clock.isPlaying());
    QCOMPARE(bar.timeText(), QStringLiteral("0.00 s / 0.00 s"));

    clock.setDuration(60.0);
    for (QWidget *w : controls())
        QVERIFY2(w->isEnabled(), w->metaObject()->className());
    for (QAction *a : {bar.playAction(), bar.stepBackwardAction(), bar.stepForwardAction()})
        QVERIFY(a->isEnabled());

    clock.setDuration(0.0); // the plan went away
    for (QWidget *w : controls())
        QVERIFY2(!w->isEnabled(), w->metaObject()->className());
}

void TestPlayback::scrubberFollowsTheClockWithoutEcho()
{
    PlaybackClock clock;
    TransportBar bar(&clock);
    clock.setDuration(60.0);
    QCOMPARE(bar.scrubber()->minimum(), 0);
    QCOMPARE(bar.scrubber()->maximum(), 60000); // milliseconds
    QSignalSpy times(&clock, &PlaybackClock::timeChanged);
    clock.setTime(12.3456);
    QCOMPARE(bar.scrubber()->value(), 12346);
    // The scrubber moved by the clock does not set the clock to its rounded millisecond.
    QCOMPARE(clock.time(), 12.3456);
    QCOMPARE(times.count(), 1);

    clock.setDuration(10.0); // a shorter plan: the scrubber's range and the cursor shrink
    QCOMPARE(bar.scrubber()->maximum(), 10000);
    QCOMPARE(bar.scrubber()->value(), 10000);
}

void TestPlayback::draggingTheScrubberSetsTheClock()
{
    PlaybackClock clock;
    FakeSource fake;
    clock.setTimeSource(fake.source());
    TransportBar bar(&clock);
    clock.setDuration(60.0);
    QSlider *scrubber = bar.scrubber();

    scrubber->triggerAction(QAbstractSlider::SliderPageStepAdd); // a click in the groove
    QCOMPARE(clock.time(), 1.0);
    scrubber->triggerAction(QAbstractSlider::SliderSingleStepAdd); // an arrow key
    QCOMPARE(clock.time(), 1.1);

    // A drag while playing: the clock goes where the hand goes and plays on from there; the
    // clock does not pull the handle back from under the hand.
    clock.play();
    scrubber->setSliderDown(true);
    scrubber->setSliderPosition(30000);
    QCOMPARE(clock.time(), 30.0);
    QVERIFY(clock.isPlaying());
    QSignalSpy times(&clock, &PlaybackClock::timeChanged);
    QVERIFY(frameAt(fake, times, fake.now + 1'000'000'000));
    QCOMPARE(clock.time(), 31.0);
    QCOMPARE(scrubber->value(), 30000);
    scrubber->setSliderDown(false); // let go: the handle catches up with the clock
    QCOMPARE(scrubber->value(), 31000);
    QCOMPARE(bar.timeText(), QStringLiteral("31.00 s / 60.00 s"));
}

void TestPlayback::clickInTheScrubberJumpsThere()
{
    PlaybackClock clock;
    TransportBar bar(&clock);
    clock.setDuration(60.0);
    bar.resize(800, bar.sizeHint().height());
    bar.show();
    QVERIFY(QTest::qWaitForWindowExposed(&bar));
    QSlider *scrubber = bar.scrubber();
    const QPoint threeQuarters(scrubber->width() * 3 / 4, scrubber->height() / 2);
    QTest::mouseClick(scrubber, Qt::LeftButton, {}, threeQuarters);
    // Where the click was, within the handle's half-width; not one page (1 s) towards it.
    QVERIFY2(std::abs(clock.time() - 45.0) < 60.0 * 20 / scrubber->width(),
             qPrintable(QString::number(clock.time())));
    QVERIFY(!scrubber->isSliderDown());
    QCOMPARE(scrubber->value(), qRound(clock.time() * 1000));
}

void TestPlayback::readoutInTheWindowsLocale()
{
    PlaybackClock clock;
    TransportBar bar(&clock);
    clock.setDuration(60.0);
    clock.setTime(12.34);
    QCOMPARE(bar.timeText(), QStringLiteral("12.34 s / 60.00 s"));
    auto *label = bar.findChild<QLabel *>();
    QVERIFY(label);
    QCOMPARE(label->text(), bar.timeText());
    QCOMPARE(bar.rateBox()->itemText(0), QStringLiteral("0.25\u00d7"));

    bar.setLocale(QLocale(QLocale::German, QLocale::Germany));
    QCOMPARE(bar.timeText(), QStringLiteral("12,34 s / 60,00 s"));
    QCOMPARE(label->text(), bar.timeText());
    QCOMPARE(bar.rateBox()->itemText(0), QStringLiteral("0,25\u00d7"));
    QCOMPARE(bar.rateBox()->currentText(), QStringLiteral("1\u00d7"));
}

void TestPlayback::rateBoxSetsTheRate()
{
    PlaybackClock clock;
    TransportBar bar(&clock);
    clock.setDuration(60.0);
    QComboBox *box = bar.rateBox();
    QCOMPARE(box->count(), 3);
    QCOMPARE(box->currentData().toDouble(), 1.0);
    QTest::keyClick(box, Qt::Key_Down);
    QCOMPARE(clock.rate(), 2.0);
    box->setCurrentIndex(0);
    QCOMPARE(clock.rate(), 0.25);

    clock.setRate(2.0); // set elsewhere: the box shows it
    QCOMPARE(box->currentText(), QStringLiteral("2\u00d7"));
}

void TestPlayback::playButtonAndKeys()
{
    QWidget window;
    auto *edit = new QLineEdit(&window);
    PlaybackClock clock;
    FakeSource fake;
    clock.setTimeSource(fake.source());
    auto *bar = new TransportBar(&clock, &window);
    auto *layout = new QVBoxLayout(&window);
    layout->addWidget(edit);
    layout->addWidget(bar);
    clock.setDuration(60.0);
    window.show();
    window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&window));

    QAction *play = bar->playAction();
    QCOMPARE(play->text(), QStringLiteral("Play"));
    QCOMPARE(play->toolTip(), QStringLiteral("Play (Space)"));
    QCOMPARE(bar->stepForwardAction()->toolTip(), QStringLiteral("Step forward 0.1 s (Alt+Right)"));
    QCOMPARE(play->shortcutContext(), Qt::WidgetWithChildrenShortcut);
    play->trigger();
    QVERIFY(clock.isPlaying());
    QCOMPARE(play->text(), QStringLiteral("Pause"));
    QCOMPARE(play->toolTip(), QStringLiteral("Pause (Space)"));
    play->trigger();
    QVERIFY(!clock.isPlaying());
    QCOMPARE(play->text(), QStringLiteral("Play"));

    // The buttons, like a toolbar's, leave the focus where it was.
    edit->setFocus();
    QToolButton *playButton = nullptr;
    for (QToolButton *button : bar->findChildren<QToolButton *>())
        if (button->defaultAction() == play)
            playButton = button;
    QVERIFY(playButton);
    QTest::mouseClick(playButton, Qt::LeftButton);
    QVERIFY(clock.isPlaying());
    QCOMPARE(QApplication::focusWidget(), edit);
    QTest::mouseClick(playButton, Qt::LeftButton);
    QVERIFY(!clock.isPlaying());

    // Space types into a field outside the bar; in the bar it plays and pauses.
    edit->setFocus();
    QTest::keyClick(edit, Qt::Key_Space);
    QCOMPARE(edit->text(), QStringLiteral(" "));
    QVERIFY(!clock.isPlaying());
    bar->scrubber()->setFocus();
    QTest::keyClick(bar->scrubber(), Qt::Key_Space);
    QVERIFY(clock.isPlaying());
    QTest::keyClick(bar->scrubber(), Qt::Key_Space);
    QVERIFY(!clock.isPlaying());

    clock.setTime(5.0);
    QTest::keyClick(bar->scrubber(), Qt::Key_Right, Qt::AltModifier);
    QVERIFY(std::abs(clock.time() - 5.1) < 1e-12);
    QTest::keyClick(bar->scrubber(), Qt::Key_Left, Qt::AltModifier);
    QTest::keyClick(bar->scrubber(), Qt::Key_Left, Qt::AltModifier);
    QVERIFY(std::abs(clock.time() - 4.9) < 1e-12);
    edit->setFocus();
    QTest::keyClick(edit, Qt::Key_Right, Qt::AltModifier); // not in the bar: no step
    QVERIFY(std::abs(clock.time() - 4.9) < 1e-12);
}

void TestPlayback::retranslatesLive()
{
    PlaybackClock clock;
    QWidget window;
    auto *bar = new TransportBar(&clock, &window);
    clock.setDuration(60.0);
    clock.setTime(1.5);
    MarkingTranslator translator;
    QCoreApplication::installTranslator(&translator);
    QTRY_COMPARE(bar->playAction()->text(), QStringLiteral("\u00abPlay\u00bb"));
    QCOMPARE(bar->timeText(), QStringLiteral("\u00ab1.50 s / 60.00 s\u00bb"));
    QCOMPARE(bar->rateBox()->itemText(1), QStringLiteral("\u00ab1\u00d7\u00bb"));
    QCOMPARE(bar->scrubber()->accessibleName(), QStringLiteral("\u00abPlayback position\u00bb"));
    QCoreApplication::removeTranslator(&translator);
    QTRY_COMPARE(bar->playAction()->text(), QStringLiteral("Play"));
    QCOMPARE(bar->timeText(), QStringLiteral("1.50 s / 60.00 s"));
}

QTEST_MAIN(TestPlayback)
#include "tst_playback.moc"
