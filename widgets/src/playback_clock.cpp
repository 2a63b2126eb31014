#include "widgets/playback_clock.h"

#include <QElapsedTimer>
#include <QTimer>

#include <algorithm>
#include <cmath>

namespace bs::widgets {

namespace {

PlaybackClock::TimeSource monotonicSource()
{
    QElapsedTimer started;
    started.start();
    return [started] { return started.nsecsElapsed(); };
}

} // namespace

PlaybackClock::PlaybackClock(QObject *parent)
    : QObject(parent)
    , m_timer(new QTimer(this))
    , m_source(monotonicSource())
{
    m_timer->setTimerType(Qt::PreciseTimer);
    m_timer->setInterval(kFrameMs);
    connect(m_timer, &QTimer::timeout, this, &PlaybackClock::onFrame);
}

PlaybackClock::~PlaybackClock() = default;

void PlaybackClock::setTimeSource(TimeSource source)
{
    m_source = source ? std::move(source) : monotonicSource();
    if (m_playing) { // the old source's readings mean nothing to the new one
        m_playFrom = m_time;
        m_playStart = m_source();
    }
}

void PlaybackClock::setDuration(double seconds)
{
    if (!(seconds > 0.0) || !std::isfinite(seconds))
        seconds = 0.0;
    pause();
    if (seconds != m_duration) {
        m_duration = seconds;
        emit durationChanged(m_duration);
    }
    setTime(m_time);
}

void PlaybackClock::setTime(double seconds)
{
    if (std::isnan(seconds))
        return;
    seconds = std::clamp(seconds, 0.0, m_duration);
    if (m_playing) {
        m_playFrom = seconds;
        m_playStart = m_source();
    }
    moveTime(seconds);
}

void PlaybackClock::setRate(double rate)
{
    if (!(rate > 0.0) || !std::isfinite(rate) || rate == m_rate)
        return;
    if (m_playing) { // the time played so far at the old rate, then on from there at the new one
        const qint64 now = m_source();
        m_playFrom = std::min(m_playFrom + m_rate * double(now - m_playStart) / 1e9, m_duration);
        m_playStart = now;
    }
    m_rate = rate;
    emit rateChanged(m_rate);
}

void PlaybackClock::play()
{
    if (m_playing || m_duration <= 0.0)
        return;
    if (m_time >= m_duration)
        moveTime(0.0);
    m_playFrom = m_time;
    m_playStart = m_source();
    m_playing = true;
    m_timer->start();
    emit playingChanged(true);
}

void PlaybackClock::pause()
{
    if (!m_playing)
        return;
    m_timer->stop();
    m_playing = false;
    emit playingChanged(false);
}

void PlaybackClock::togglePlay()
{
    if (m_playing)
        pause();
    else
        play();
}

void PlaybackClock::stepForward()
{
    pause();
    setTime(m_time + kStepSeconds);
}

void PlaybackClock::stepBackward()
{
    pause();
    setTime(m_time - kStepSeconds);
}

void PlaybackClock::onFrame()
{
    // From the anchor every frame, never by adding a frame's length: a late frame cannot drift.
    const double t = m_playFrom + m_rate * double(m_source() - m_playStart) / 1e9;
    if (t < m_duration) {
        moveTime(t);
        return;
    }
    // Paused before the last timeChanged, so what follows the time sees playback over.
    pause();
    moveTime(m_duration);
    emit finished();
}

void PlaybackClock::moveTime(double seconds)
{
    if (seconds == m_time)
        return;
    m_time = seconds;
    emit timeChanged(m_time);
}

} // namespace bs::widgets
