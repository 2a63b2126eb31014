// From the document to the planner's input: inverse kinematics on the g-balance preset against
// the paper's Table 3, the stroke check, and the planner's input errors surfacing with the file.
#include "model/project.h"
#include "planner/plan.h"

#include <QTest>
#include <QtMath>

#include <cmath>

using namespace bs;

namespace {

const QString kSource = QStringLiteral("test.json");

// The paper's Table 3 (paper-data.json "joint_via_points_mm"): rows are via points, columns
// cylinders 1..6 [mm].
constexpr double kTable3[6][6] = {
    {657, 657, 657, 657, 657, 657}, {712, 634, 725, 657, 715, 585}, {702, 685, 729, 716, 701, 601},
    {724, 682, 760, 727, 711, 527}, {722, 660, 779, 711, 754, 541}, {733, 665, 755, 722, 699, 524},
};

QString example(const char *file)
{
    return QStringLiteral(BS_SOURCE_DIR "/assets/examples/") + QLatin1String(file);
}

//! The paper's joint-space example with the given via points and policy, built in code.
Project jointProject(std::vector<Row> rows, planner::PolicyKind kind, double totalTime)
{
    Project p;
    p.platform = *loadPreset(QStringLiteral("g-balance"));
    p.space = ViaPointSpace::Joint;
    p.viaPoints = std::move(rows);
    p.policy.kind = kind;
    p.policy.totalTime = totalTime;
    return p;
}

} // namespace

class PlanInputTest : public QObject
{
    Q_OBJECT

private slots:
    void table2GivesTable3();
    void table3ExampleHoldsThePapersValues();
    void jointRowsPassThroughUnchanged();
    void anglesAreDegrees();
    void unreachableViaPoint_data();
    void unreachableViaPoint();
    void lengthJustOutsideIsNotShownInside();
    void plannerErrorsNameTheFile_data();
    void plannerErrorsNameTheFile();
};

// The key acceptance test of the kinematics: Table 2's poses on the g-balance preset give all 36
// lengths of Table 3 after rounding.
void PlanInputTest::table2GivesTable3()
{
    QString error;
    const auto project = loadProject(example("paper-table2.json"), &error);
    QVERIFY2(project, qPrintable(error));
    QCOMPARE(project->space, ViaPointSpace::Workspace);
    const auto input = toPlanInput(*project, kSource, &error);
    QVERIFY2(input, qPrintable(error));
    QCOMPARE(input->viaPoints.size(), std::size_t(6));
    double worst = 0.0;
    for (int i = 0; i < 6; ++i) {
        for (int j = 0; j < planner::kCylinders; ++j) {
            const double length = input->viaPoints[i][j];
            worst = std::max(worst, std::abs(length - kTable3[i][j]));
            QVERIFY2(std::lround(length) == std::lround(kTable3[i][j]),
                     qPrintable(QStringLiteral("via point %1, cylinder %2: %3 mm, Table 3 says %4")
                                    .arg(i + 1)
                                    .arg(j + 1)
                                    .arg(length, 0, 'f', 2)
                                    .arg(kTable3[i][j])));
        }
    }
    // paper-data.json: the recovered geometry's largest error is 0.44 mm.
    QVERIFY2(worst < 0.45, qPrintable(QString::number(worst)));
}

void PlanInputTest::table3ExampleHoldsThePapersValues()
{
    QString error;
    const auto project = loadProject(example("paper-table3.json"), &error);
    QVERIFY2(project, qPrintable(error));
    QCOMPARE(project->space, ViaPointSpace::Joint);
    QCOMPARE(project->viaPoints.size(), std::size_t(6));
    for (int i = 0; i < 6; ++i) {
        for (int j = 0; j < planner::kCylinders; ++j)
            QCOMPARE(project->viaPoints[i][j], kTable3[i][j]);
    }
    QCOMPARE(project->policy.kind, planner::PolicyKind::Fixed);
    QCOMPARE(project->policy.totalTime, 8.0);
    QCOMPARE(project->virtualKnots, planner::VirtualKnots::Midpoint);
    QVERIFY(project->boundary.startVelocity == planner::CylinderValues{});
    QVERIFY(project->boundary.endVelocity == planner::CylinderValues{});
    QVERIFY(project->boundary.startAcceleration == planner::CylinderValues{});
    QVERIFY(project->boundary.endAcceleration == planner::CylinderValues{});
}

void PlanInputTest::jointRowsPassThroughUnchanged()
{
    QString error;
    auto project = loadProject(example("paper-table3.json"), &error);
    QVERIFY2(project, qPrintable(error));
    project->boundary.startVelocity = planner::uniform(1.5);
    project->virtualKnots = planner::VirtualKnots::Optimized;
    project->platform.limits.velocity[2] = 120;
    const auto input = toPlanInput(*project, kSource, &error);
    QVERIFY2(input, qPrintable(error));
    QCOMPARE(input->viaPoints.size(), project->viaPoints.size());
    for (std::size_t i = 0; i < input->viaPoints.size(); ++i)
        QVERIFY(input->viaPoints[i] == project->viaPoints[i]);
    QVERIFY(input->limits.velocity == project->platform.limits.velocity);
    QCOMPARE(input->limits.strokeMin, 500.0);
    QCOMPARE(input->limits.strokeMax, 800.0);
    QVERIFY(input->boundary.startVelocity == planner::uniform(1.5));
    QCOMPARE(input->policy.kind, planner::PolicyKind::Fixed);
    QCOMPARE(input->policy.totalTime, 8.0);
    QCOMPARE(input->virtualKnots, planner::VirtualKnots::Optimized);
}

void PlanInputTest::anglesAreDegrees()
{
    QString error;
    const auto project = loadProject(example("paper-table2.json"), &error);
    QVERIFY2(project, qPrintable(error));
    const auto input = toPlanInput(*project, kSource, &error);
    QVERIFY2(input, qPrintable(error));
    const Row &row = project->viaPoints[3];
    const planner::Pose pose{row[0],
                             row[1],
                             row[2],
                             row[3] * M_PI / 180.0,
                             row[4] * M_PI / 180.0,
                             row[5] * M_PI / 180.0};
    const auto expected = planner::legLengths(project->platform.geometry, pose);
    for (int j = 0; j < planner::kCylinders; ++j)
        QVERIFY(std::abs(input->viaPoints[3][j] - expected[j]) < 1e-9);
}

void PlanInputTest::unreachableViaPoint_data()
{
    QTest::addColumn<int>("space");
    QTest::addColumn<Row>("row");
    QTest::addColumn<double>("strokeMin");
    QTest::addColumn<QString>("message");

    QTest::newRow("joint, too long")
        << int(ViaPointSpace::Joint) << Row{657, 657, 812.44, 657, 657, 657} << 500.0
        << "test.json: via point 2, cylinder 3: length 812.4 mm is "
           "outside the stroke 500-800 mm";
    QTest::newRow("joint, too short")
        << int(ViaPointSpace::Joint) << Row{657, 657, 657, 657, 657, 450} << 500.0
        << "test.json: via point 2, cylinder 6: length 450.0 mm is "
           "outside the stroke 500-800 mm";
    // Lifting the platform by 300 mm stretches every leg beyond 800 mm: cylinder 1 is named first.
    QTest::newRow("workspace, lifted")
        << int(ViaPointSpace::Workspace) << Row{0, 0, 300, 0, 0, 0} << 500.0 << QString();
    // A tighter stroke override makes Table 2's via point 2 unreachable (cylinder 6: 585 mm).
    QTest::newRow("workspace, tight stroke")
        << int(ViaPointSpace::Workspace) << Row{15, 20, 15, 4, 5, 12} << 590.0 << QString();
}

void PlanInputTest::unreachableViaPoint()
{
    QFETCH(int, space);
    QFETCH(Row, row);
    QFETCH(double, strokeMin);
    QFETCH(QString, message);
    Project project =
        jointProject({Row{657, 657, 657, 657, 657, 657}, row}, planner::PolicyKind::Fixed, 8);
    project.space = ViaPointSpace(space);
    if (project.space == ViaPointSpace::Workspace)
        project.viaPoints[0] = Row{};
    project.platform.limits.strokeMin = strokeMin;
    if (message.isEmpty()) {
        // Work the expected message out with the kinematics directly.
        const planner::Pose pose = poseFromRow(row);
        const auto lengths = planner::legLengths(project.platform.geometry, pose);
        int j = 0;
        while (lengths[j] >= strokeMin && lengths[j] <= 800.0)
            ++j;
        QVERIFY(j < planner::kCylinders);
        message = QStringLiteral("test.json: via point 2, cylinder %1: length %2 mm is outside "
                                 "the stroke %3-800 mm")
                      .arg(j + 1)
                      .arg(lengths[j], 0, 'f', 1)
                      .arg(strokeMin);
        if (QTest::currentDataTag() == QByteArray("workspace, lifted"))
            QCOMPARE(j, 0);
        else
            QCOMPARE(j, 5);
    }
    QString error;
    QVERIFY(!toPlanInput(project, kSource, &error));
    QCOMPARE(error, message);
}

void PlanInputTest::lengthJustOutsideIsNotShownInside()
{
    // 499.96 mm rounds to "500.0", which would read as inside the stroke: more digits are shown.
    Project project =
        jointProject({Row{657, 657, 657, 657, 657, 657}, Row{499.96, 657, 657, 657, 657, 657}},
                     planner::PolicyKind::Fixed, 8);
    QString error;
    QVERIFY(!toPlanInput(project, kSource, &error));
    QCOMPARE(error, QStringLiteral("test.json: via point 2, cylinder 1: length 499.96 mm is "
                                   "outside the stroke 500-800 mm"));
}

// Checks that belong to the planner (planner::validateInput) come back through toPlanInput with
// the file's name in front.
void PlanInputTest::plannerErrorsNameTheFile_data()
{
    QTest::addColumn<int>("kind");
    QTest::addColumn<double>("totalTime");
    QTest::addColumn<int>("viaPoints");

    // Table 3 needs T_min = 1.93 s at 100 mm/s (cylinder 6 travels 193 mm), eq. (23).
    QTest::newRow("T below T_min") << int(planner::PolicyKind::Fixed) << 1.0 << 6;
    QTest::newRow("T zero") << int(planner::PolicyKind::Fixed) << 0.0 << 6;
    QTest::newRow("dwell under min_speed") << int(planner::PolicyKind::MinSpeed) << 0.0 << -1;
    QTest::newRow("one via point") << int(planner::PolicyKind::Fixed) << 8.0 << 1;
}

void PlanInputTest::plannerErrorsNameTheFile()
{
    QFETCH(int, kind);
    QFETCH(double, totalTime);
    QFETCH(int, viaPoints);
    std::vector<Row> rows;
    for (const auto &r : kTable3)
        rows.push_back(Row{r[0], r[1], r[2], r[3], r[4], r[5]});
    if (viaPoints < 0)
        rows.insert(rows.begin() + 2, rows[2]); // via points 3 and 4 are the same: a dwell
    else
        rows.resize(std::size_t(viaPoints));
    const Project project = jointProject(rows, planner::PolicyKind(kind), totalTime);

    planner::PlanInput direct;
    for (const Row &r : rows)
        direct.viaPoints.push_back(r);
    direct.limits = project.platform.limits;
    direct.policy = project.policy;
    const std::string expected = planner::validateInput(direct);
    QVERIFY2(!expected.empty(), "the planner accepts this input");

    QString error;
    QVERIFY(!toPlanInput(project, kSource, &error));
    QCOMPARE(error, kSource + QStringLiteral(": ") + QString::fromStdString(expected));
}

QTEST_GUILESS_MAIN(PlanInputTest)
#include "tst_plan_input.moc"
