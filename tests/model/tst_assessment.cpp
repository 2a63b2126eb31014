// Balance assessment from a recording (model/assessment.h): the centre of gravity of eq. (24)-(25)
// followed over a range and per phase between events, against values worked out here from the
// synthetic motion (a circle traced by the whole body, a hip-only sway), the range's errors, and
// the JSON keys of docs/assessment.md.
#include "model/assessment.h"

#include <QJsonArray>
#include <QTest>

#include <cmath>
#include <numbers>

using namespace bs;

namespace {

constexpr double kPi = std::numbers::pi;

//! A standing body: hips 0.9 m up, knees 0.5 m, ankles 0.08 m, 0.2 m apart [mm].
planner::BodyFrame standing()
{
    planner::BodyFrame f;
    const double side[2] = {100.0, -100.0}; // left is +y
    for (int s = 0; s < 2; ++s) {
        f.joints[std::size_t(s)] = Eigen::Vector3d(0, side[s], 900);     // hips
        f.joints[std::size_t(2 + s)] = Eigen::Vector3d(0, side[s], 500); // knees
        f.joints[std::size_t(4 + s)] = Eigen::Vector3d(0, side[s], 80);  // ankles
    }
    return f;
}

//! `seconds` at `hz` of the body moved as one by `offset(t)`, with events at `events`.
Recording recording(double seconds, double hz, const std::function<Eigen::Vector3d(double)> &offset,
                    const std::vector<std::pair<QString, double>> &events = {})
{
    Recording r;
    r.path = QStringLiteral("synthetic.tsv");
    r.rateHz = hz;
    const int n = int(std::lround(seconds * hz)) + 1;
    for (int i = 0; i < n; ++i) {
        const double t = i / hz;
        planner::BodyFrame f = standing();
        for (auto &j : f.joints)
            j += offset(t);
        r.time.push_back(t);
        r.frames.push_back(f);
    }
    int line = 10;
    for (const auto &[name, time] : events)
        r.events.push_back({name, 1, time, line++});
    return r;
}

} // namespace

class TestAssessment : public QObject
{
    Q_OBJECT
private slots:
    void circleGivesItsPathPerPhase();
    void hipSwayMovesTheCentreByTheWeightedFraction();
    void rangeLimitsTheMeasures();
    void refusesBadRanges_data();
    void refusesBadRanges();
    void shortPhasesAndGapsAreNoted();
    void jsonHasTheDocumentedKeys();
};

void TestAssessment::circleGivesItsPathPerPhase()
{
    // A circle of radius 20 mm at 0.2 Hz in the horizontal plane, 30 s: six turns. Events at
    // 10 s and 20 s split it into three phases of two turns each.
    const double r = 20.0, f = 0.2;
    const Recording rec = recording(30.0, 50.0,
                                    [&](double t) {
                                        return Eigen::Vector3d(r * std::cos(2 * kPi * f * t),
                                                               r * std::sin(2 * kPi * f * t), 0);
                                    },
                                    {{QStringLiteral("A"), 10.0}, {QStringLiteral("B"), 20.0}});
    QString error;
    const auto a = assessRecording(rec, {}, &error);
    QVERIFY2(a, qPrintable(error));
    // Resampled at 25 Hz: 125 chords a turn, each 2 r sin(pi/125); the polygon is 1e-4 shorter
    // than the circle. The 10 Hz low-pass leaves 0.2 Hz untouched (gain 1 - 1e-12); the ends of
    // the forward-backward run are within 1 % over the 30 s.
    const double turns = 6.0;
    const double expected = 2 * kPi * r * turns;
    QVERIFY2(std::abs(a->whole.measures.pathLengthHorizontal - expected) < 0.01 * expected,
             qPrintable(QString::number(a->whole.measures.pathLengthHorizontal)));
    QVERIFY(std::abs(a->whole.measures.pathLength3d - expected) < 0.01 * expected);
    QVERIFY(std::abs(a->whole.measures.meanVelocityHorizontal - 2 * kPi * r * f) <
            0.01 * 2 * kPi * r * f);
    // RMS of a cosine of amplitude r about its mean: r / sqrt(2), on x and on y; nothing on z.
    QVERIFY(std::abs(a->whole.measures.rms.x() - r / std::sqrt(2.0)) < 0.01 * r);
    QVERIFY(std::abs(a->whole.measures.rms.y() - r / std::sqrt(2.0)) < 0.01 * r);
    QVERIFY(a->whole.measures.rms.z() < 1e-6);

    QCOMPARE(a->phases.size(), std::size_t(3));
    QCOMPARE(a->phases[0].name, QStringLiteral("Before A"));
    QCOMPARE(a->phases[1].name, QStringLiteral("A to B"));
    QCOMPARE(a->phases[2].name, QStringLiteral("After B"));
    QCOMPARE(a->phases[0].toEvent, QStringLiteral("A"));
    QVERIFY(a->phases[0].fromEvent.isEmpty());
    QCOMPARE(a->phases[1].fromEvent, QStringLiteral("A"));
    QCOMPARE(a->phases[2].toEvent, QString());
    for (const AssessmentPhase &phase : a->phases) {
        // Two turns each; cut at whole 25 Hz samples, so within one step (0.04 s) at each end:
        // 2 x 0.04 s x 2 pi r f of path, 0.8 % of the phase's.
        const double phaseExpected = 2 * kPi * r * 2.0;
        QVERIFY2(
            std::abs(phase.measures.pathLengthHorizontal - phaseExpected) < 0.015 * phaseExpected,
            qPrintable(
                QStringLiteral("%1: %2").arg(phase.name).arg(phase.measures.pathLengthHorizontal)));
        QVERIFY(std::abs(phase.to - phase.from - 10.0) < 0.05);
        // Both frequencies at the circle's.
        QVERIFY2(std::abs(phase.measures.meanFrequency - f) < 0.05,
                 qPrintable(QString::number(phase.measures.meanFrequency)));
    }
}

void TestAssessment::hipSwayMovesTheCentreByTheWeightedFraction()
{
    // Only the hips move, sideways by 10 sin(2 pi 0.25 t) mm: the thighs' centres move by
    // (1 - 0.39) of it (eq. (24): hip + 0.39 (knee - hip)), the calves not at all. With de Leva's
    // mass fractions as weights (0.1416 a thigh, 0.0433 a calf) the centre moves by
    // 2 * 0.1416 / (2 * 0.1416 + 2 * 0.0433) * 0.61 = 0.46712... of the hips' motion.
    const double amplitude = 10.0, f = 0.25;
    Recording rec = recording(20.0, 50.0, [](double) { return Eigen::Vector3d::Zero(); });
    for (std::size_t i = 0; i < rec.time.size(); ++i)
        for (int s = 0; s < 2; ++s)
            rec.frames[i].joints[std::size_t(s)].y() +=
                amplitude * std::sin(2 * kPi * f * rec.time[i]);
    const double share = 2 * 0.1416 / (2 * 0.1416 + 2 * 0.0433) * (1.0 - 0.39);
    QString error;
    const auto a = assessRecording(rec, {}, &error);
    QVERIFY2(a, qPrintable(error));
    // Range of the sine: 2 x amplitude x share, within the 25 Hz sampling of its peaks
    // (cos(pi f / 25) = 0.9995) and the filter's 1e-12.
    const double range = 2 * amplitude * share;
    QVERIFY2(std::abs(a->whole.measures.range.y() - range) < 0.002 * range,
             qPrintable(QString::number(a->whole.measures.range.y())));
    QVERIFY(a->whole.measures.range.x() < 1e-9);
    // The paper's fractions vs de Leva's: the thigh's centre is nearer the hip with the paper's
    // 0.39 than with 0.4095, so it moves more.
    AssessmentSettings deLeva;
    deLeva.fractions = planner::kDeLevaFractions;
    const auto b = assessRecording(rec, deLeva, &error);
    QVERIFY(b);
    const double rangeDeLeva =
        2 * amplitude * 2 * 0.1416 / (2 * 0.1416 + 2 * 0.0433) * (1 - 0.4095);
    QVERIFY(std::abs(b->whole.measures.range.y() - rangeDeLeva) < 0.002 * rangeDeLeva);
}

void TestAssessment::rangeLimitsTheMeasures()
{
    const Recording rec = recording(
        30.0, 50.0, [](double t) { return Eigen::Vector3d(5 * std::sin(2 * kPi * 0.3 * t), 0, 0); },
        {{QStringLiteral("A"), 3.0}, {QStringLiteral("B"), 15.0}});
    AssessmentSettings s;
    s.from = 5.0;
    s.to = 25.0;
    QString error;
    const auto a = assessRecording(rec, s, &error);
    QVERIFY2(a, qPrintable(error));
    QVERIFY(std::abs(a->whole.from - 5.0) < 0.02);
    QVERIFY(std::abs(a->whole.to - 25.0) < 0.02);
    QVERIFY(std::abs(a->whole.measures.duration - 20.0) < 0.05);
    QCOMPARE(a->recordingStart, 0.0);
    QCOMPARE(a->recordingEnd, 30.0);
    // Event A lies before the range: two phases, split at B.
    QCOMPARE(a->phases.size(), std::size_t(2));
    QCOMPARE(a->phases[0].name, QStringLiteral("Before B"));
    QCOMPARE(a->phases[1].name, QStringLiteral("After B"));
}

void TestAssessment::refusesBadRanges_data()
{
    QTest::addColumn<double>("from");
    QTest::addColumn<double>("to");
    QTest::addColumn<QString>("expected");
    QTest::newRow("from past the end")
        << 40.0 << qQNaN() << QStringLiteral("start of the range, 40 s");
    QTest::newRow("negative from") << -1.0 << qQNaN() << QStringLiteral("start of the range, -1 s");
    QTest::newRow("to past the end") << qQNaN() << 31.0 << QStringLiteral("end of the range, 31 s");
    QTest::newRow("to before from")
        << 20.0 << 10.0 << QStringLiteral("end of the range, 10 s, is not after its start, 20 s");
    QTest::newRow("too short") << 10.0 << 11.0 << QStringLiteral("shorter than the 2 s");
}

void TestAssessment::refusesBadRanges()
{
    QFETCH(double, from);
    QFETCH(double, to);
    QFETCH(QString, expected);
    const Recording rec = recording(30.0, 50.0, [](double) { return Eigen::Vector3d::Zero(); });
    AssessmentSettings s;
    if (!std::isnan(from))
        s.from = from;
    if (!std::isnan(to))
        s.to = to;
    QString error;
    QVERIFY(!assessRecording(rec, s, &error));
    QVERIFY2(error.contains(expected), qPrintable(error));
    QVERIFY2(error.startsWith(QStringLiteral("synthetic.tsv: ")), qPrintable(error));
}

void TestAssessment::shortPhasesAndGapsAreNoted()
{
    Recording rec = recording(
        20.0, 50.0, [](double t) { return Eigen::Vector3d(0, 3 * std::sin(2 * kPi * 0.5 * t), 0); },
        {{QStringLiteral("A"), 8.0}, {QStringLiteral("B"), 9.0}});
    rec.gaps.push_back({4.0, 4.1, 203, 206, 4, QStringLiteral("NaN in LKnee.PosY")});
    QString error;
    const auto a = assessRecording(rec, {}, &error);
    QVERIFY2(a, qPrintable(error));
    // "A to B" lasts 1 s, shorter than the 2 s a measure needs: noted, not measured.
    QCOMPARE(a->phases.size(), std::size_t(2));
    QCOMPARE(a->phases[0].name, QStringLiteral("Before A"));
    QCOMPARE(a->phases[1].name, QStringLiteral("After B"));
    const QString notes = a->notes.join(u'\n');
    QVERIFY2(notes.contains(QStringLiteral("A to B")), qPrintable(notes));
    QVERIFY2(notes.contains(QStringLiteral("Lines 203 to 206")), qPrintable(notes));
    QVERIFY2(notes.contains(QStringLiteral("NaN in LKnee.PosY")), qPrintable(notes));
}

void TestAssessment::jsonHasTheDocumentedKeys()
{
    const Recording rec = recording(12.0, 40.0,
                                    [](double t) {
                                        return Eigen::Vector3d(4 * std::sin(2 * kPi * 0.4 * t),
                                                               2 * std::cos(2 * kPi * 0.4 * t),
                                                               std::sin(2 * kPi * 0.8 * t));
                                    },
                                    {{QStringLiteral("A"), 6.0}});
    QString error;
    const auto a = assessRecording(rec, {}, &error);
    QVERIFY2(a, qPrintable(error));
    const QJsonObject json = assessmentJson(*a);
    const QJsonObject m = json.value(u"measures").toObject();
    for (const char *key :
         {"path_length_3d_mm", "path_length_horizontal_mm", "mean_velocity_3d_mm_s",
          "mean_velocity_horizontal_mm_s", "ellipse_area_95_mm2", "ellipsoid_volume_95_mm3",
          "mean_frequency_hz", "median_frequency_hz"})
        QVERIFY2(m.value(QLatin1String(key)).isDouble(), key);
    for (const char *key : {"rms_mm", "range_mm"})
        for (const char *axis : {"x", "y", "z"})
            QVERIFY2(m.value(QLatin1String(key)).toObject().value(QLatin1String(axis)).isDouble(),
                     key);
    // Every row the window and the report show is a key of the JSON, with the same value.
    for (const MeasureRow &row : measureRows(a->whole.measures)) {
        const QStringList parts = row.key.split(u'.');
        QJsonValue v = m.value(parts[0]);
        if (parts.size() == 2)
            v = v.toObject().value(parts[1]);
        QVERIFY2(v.isDouble(), qPrintable(row.key));
        QCOMPARE(v.toDouble(), row.value);
    }
    const QJsonArray phases = json.value(u"phases").toArray();
    QCOMPARE(phases.size(), 2);
    QCOMPARE(phases[0].toObject().value(u"to_event").toString(), QStringLiteral("A"));
    QVERIFY(phases[0].toObject().value(u"from_event").isNull());
    QVERIFY(phases[1].toObject().value(u"measures").toObject().contains(u"ellipse_area_95_mm2"));
    QCOMPARE(json.value(u"from_s").toDouble(), 0.0);
    QCOMPARE(json.value(u"filter").toObject().value(u"resample_hz").toDouble(), 25.0);
}

QTEST_GUILESS_MAIN(TestAssessment)
#include "tst_assessment.moc"
