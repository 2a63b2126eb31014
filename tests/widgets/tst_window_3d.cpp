// The 3D view in the window under a display (xvfb-run from CTest, Mesa's software renderer):
// the window's grab, which --screenshot writes, shows the 3D view; moving the clock changes that
// part of the picture, and the same time gives the same pixels (issue 11).
#include "widgets/main_window.h"
#include "widgets/platform_view.h"
#include "widgets/playback_clock.h"
#include "window_fixture.h"

#include <QSignalSpy>
#include <QTest>

using namespace bs;
using namespace bs::widgets;
using namespace testing_support;

class TestWindow3d : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        isolateSettings();
        if (!PlatformView::canRender3D())
            QSKIP("no OpenGL here: CTest runs this test under xvfb-run");
    }

    void theGrabShowsTheViewAtTheClockTime()
    {
        MainWindow window;
        window.setAutoReplan(false);
        QString error;
        QVERIFY2(window.openFile(QStringLiteral(BS_SOURCE_DIR "/assets/examples/surf-sync.json"),
                                 &error),
                 qPrintable(error));
        window.resize(1600, 1000);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        PlatformView *view = window.platformView();
        QVERIFY(view->isRendering());
        QTRY_VERIFY_WITH_TIMEOUT(!view->isLoadingScene(), kPlanTimeoutMs);
        QSignalSpy track(&window, &MainWindow::poseTrackShown);
        QVERIFY(window.plan());
        QVERIFY(track.wait(kPlanTimeoutMs));
        QVERIFY(window.poseTrack());

        auto viewPixels = [&](double t) {
            window.clock()->setTime(t);
            QCoreApplication::processEvents();
            const QImage whole = window.grab().toImage();
            const QRect rect(view->mapTo(&window, QPoint(0, 0)), view->size());
            return whole.copy(rect.intersected(whole.rect()));
        };
        const QImage a = viewPixels(1.5);
        const QImage b = viewPixels(5.0);
        const QImage again = viewPixels(1.5);
        QVERIFY(!a.isNull());
        // Not a blank or one-coloured rectangle: the platform is drawn.
        QSet<QRgb> colours;
        for (int y = 0; y < a.height(); y += 4)
            for (int x = 0; x < a.width(); x += 4)
                colours.insert(a.pixel(x, y));
        QVERIFY2(colours.size() > 20, qPrintable(QString::number(colours.size())));
        QVERIFY2(a != b, "the 3D view looks the same at 1.5 s and 5 s");
        QVERIFY2(a == again, "the 3D view differs at the same time");
        window.document()->undoStack()->setClean();
    }
};

QTEST_MAIN(TestWindow3d)
#include "tst_window_3d.moc"
