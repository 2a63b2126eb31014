// The window's one clock: the cursor time that every chart, the 3D view and the transport bar
// follow, and playback of the planned motion at 0.25x, 1x or 2x real time. Playback only moves
// the time: what follows it evaluates the planned pieces at that time, so it never blocks editing.
#pragma once

#include <QObject>

#include <functional>

class QTimer;

namespace bs::widgets {

class PlaybackClock : public QObject
{
    Q_OBJECT

public:
    //! Nanoseconds of a monotonic clock (QElapsedTimer's by default); tests pass their own.
    using TimeSource = std::function<qint64()>;

    //! A frame of playback: the interval of the timer that moves the time [ms].
    static constexpr int kFrameMs = 16;
    //! One step forward or back [s].
    static constexpr double kStepSeconds = 0.1;

    explicit PlaybackClock(QObject *parent = nullptr);
    ~PlaybackClock() override;

    //! For tests: where playback reads the real time from.
    void setTimeSource(TimeSource source);

    double time() const { return m_time; }
    //! The motion's length [s]; 0 when there is no plan.
    double duration() const { return m_duration; }
    bool isPlaying() const { return m_playing; }
    //! Playback speed relative to real time: 0.25, 1 or 2.
    double rate() const { return m_rate; }

    //! A new plan (or none: 0): pauses, and clamps the time into [0, duration].
    void setDuration(double seconds);
    //! Moves the cursor (clamped to [0, duration]); playback, if running, goes on from there.
    void setTime(double seconds);
    void setRate(double rate);

    //! Plays from the cursor (from 0 when the cursor is at the end); nothing without a plan.
    void play();
    void pause();
    void togglePlay();
    void stepForward();
    void stepBackward();

signals:
    void timeChanged(double seconds);
    void playingChanged(bool playing);
    void rateChanged(double rate);
    void durationChanged(double seconds);
    //! Playback reached the end of the motion (the time is then the duration, and it paused).
    void finished();

private:
    void onFrame();
    //! Sets the time and tells of a change; unlike setTime, keeps playback's anchor.
    void moveTime(double seconds);

    QTimer *m_timer = nullptr;
    TimeSource m_source;
    double m_time = 0.0, m_duration = 0.0, m_rate = 1.0;
    bool m_playing = false;
    double m_playFrom = 0.0; //!< the cursor time when playback (re)started [s]
    qint64 m_playStart = 0;  //!< the time source then [ns]
};

} // namespace bs::widgets
