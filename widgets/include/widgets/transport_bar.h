// The transport bar under the timeline: play/pause, step back and forward, the speed (0.25x, 1x,
// 2x), a scrubber over the motion and the time read-out, all driving one PlaybackClock.
#pragma once

#include <QWidget>

class QAction;
class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace bs::widgets {

class PlaybackClock;

class TransportBar : public QWidget
{
    Q_OBJECT

public:
    explicit TransportBar(PlaybackClock *clock, QWidget *parent = nullptr);

    //! Space (in the charts and the 3D view) plays and pauses; the window adds these to its
    //! View menu.
    QAction *playAction() const { return m_playAction; }
    QAction *stepForwardAction() const { return m_stepForwardAction; }
    QAction *stepBackwardAction() const { return m_stepBackwardAction; }
    //! Whether Play may start (false while the plan on display is out of date: stepping and the
    //! scrubber still look at it, but it does not play as if it were current).
    void setPlayable(bool playable);

    //! The read-out, as shown ("12.34 s / 60.00 s").
    QString timeText() const;

    // For tests.
    QSlider *scrubber() const { return m_scrubber; }
    QComboBox *rateBox() const { return m_rate; }

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslate();
    void sync();

    PlaybackClock *m_clock = nullptr;
    QAction *m_playAction = nullptr, *m_stepForwardAction = nullptr,
            *m_stepBackwardAction = nullptr;
    QToolButton *m_playButton = nullptr;
    QComboBox *m_rate = nullptr;
    QSlider *m_scrubber = nullptr;
    QLabel *m_time = nullptr;
    bool m_syncing = false;
    bool m_playable = true;
};

} // namespace bs::widgets
