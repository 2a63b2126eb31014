// The estimated centre of gravity of eq. (24)-(25) (issue 13): joints whose limb centres and
// weighted sum are worked out by hand in this file (never the code's own output), the
// normalisation of the weights, the segment tables and the weights that are refused.
#include "planner/body_cog.h"

#include <QTest>

#include <cmath>
#include <limits>
#include <random>

using namespace bs::planner;

namespace {

constexpr double kTol = 1e-9; //!< [mm]: rounding of sums of a few products of ~1e3 mm

void setJoint(BodyFrame &frame, Joint joint, double x, double y, double z)
{
    frame.joints[static_cast<std::size_t>(joint)] = Eigen::Vector3d(x, y, z);
}

//! A standing body 200 mm wide, the knees bent 20 mm outwards-forwards on the left and
//! backwards on the right:
//!   left  hip (100, 100, 900), knee (120, 100, 500), ankle (100, 100, 80)
//!   right hip (100, -100, 900), knee (80, -100, 500), ankle (100, -100, 80)
BodyFrame handFrame()
{
    BodyFrame frame;
    setJoint(frame, Joint::LeftHip, 100, 100, 900);
    setJoint(frame, Joint::RightHip, 100, -100, 900);
    setJoint(frame, Joint::LeftKnee, 120, 100, 500);
    setJoint(frame, Joint::RightKnee, 80, -100, 500);
    setJoint(frame, Joint::LeftAnkle, 100, 100, 80);
    setJoint(frame, Joint::RightAnkle, 100, -100, 80);
    return frame;
}

bool near(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double tol)
{
    return (a - b).cwiseAbs().maxCoeff() <= tol;
}

QByteArray text(const Eigen::Vector3d &v)
{
    return QByteArray::number(v.x(), 'g', 12) + ", " + QByteArray::number(v.y(), 'g', 12) + ", " +
           QByteArray::number(v.z(), 'g', 12);
}

} // namespace

class TestBodyCog : public QObject
{
    Q_OBJECT

private slots:
    void limbCentresByHand();
    void centreOfGravityByHand();
    void defaultWeightsByHand();
    void oneLimbAloneIsItsCentre();
    void bodyMovedAsOneMovesItsCentreAsMuch();
    void doublingEveryWeightChangesNothing();
    void segmentTables();
    void invalidWeights();
};

void TestBodyCog::limbCentresByHand()
{
    // eq. (24) with the paper's 0.39 and 0.42:
    //   left thigh  = (100, 100, 900) + 0.39 (20, 0, -400)  = (107.8, 100, 744)
    //   right thigh = (100, -100, 900) + 0.39 (-20, 0, -400) = (92.2, -100, 744)
    //   left calf   = (120, 100, 500) + 0.42 (-20, 0, -420)  = (111.6, 100, 323.6)
    //   right calf  = (80, -100, 500) + 0.42 (20, 0, -420)   = (88.4, -100, 323.6)
    const auto centres = limbCentres(handFrame(), kPaperFractions);
    const std::array<Eigen::Vector3d, kLimbs> expected{
        Eigen::Vector3d(107.8, 100, 744), Eigen::Vector3d(92.2, -100, 744),
        Eigen::Vector3d(111.6, 100, 323.6), Eigen::Vector3d(88.4, -100, 323.6)};
    for (int i = 0; i < kLimbs; ++i)
        QVERIFY2(near(centres[i], expected[i], kTol),
                 "limb " + QByteArray::number(i) + ": " + text(centres[i]));
}

void TestBodyCog::centreOfGravityByHand()
{
    // eq. (25) with mu = 1, 2, 3, 4, normalised to 0.1, 0.2, 0.3, 0.4:
    //   x = 0.1 * 107.8 + 0.2 * 92.2 + 0.3 * 111.6 + 0.4 * 88.4 = 10.78 + 18.44 + 33.48 + 35.36
    //     = 98.06
    //   y = 0.1 * 100 - 0.2 * 100 + 0.3 * 100 - 0.4 * 100 = -20
    //   z = (0.1 + 0.2) * 744 + (0.3 + 0.4) * 323.6 = 223.2 + 226.52 = 449.72
    LimbWeights weights;
    weights.mu = {1, 2, 3, 4};
    QVERIFY(weights.valid());
    const auto share = weights.normalised();
    QCOMPARE_LE(std::abs(share[0] - 0.1), 1e-15);
    QCOMPARE_LE(std::abs(share[3] - 0.4), 1e-15);
    const Eigen::Vector3d q = centreOfGravity(handFrame(), kPaperFractions, weights);
    QVERIFY2(near(q, Eigen::Vector3d(98.06, -20, 449.72), kTol), text(q).constData());
}

void TestBodyCog::defaultWeightsByHand()
{
    // de Leva's mass fractions, thigh 0.1416 and shank 0.0433 on both sides (sum 0.3698): the
    // body is symmetric in y and in x about 100, so x = 100, y = 0 and
    //   z = (2 * 0.1416 * 744 + 2 * 0.0433 * 323.6) / 0.3698 = (210.7008 + 28.02376) / 0.3698
    const LimbWeights weights;
    QCOMPARE(weights.mu, (std::array<double, kLimbs>{0.1416, 0.1416, 0.0433, 0.0433}));
    const Eigen::Vector3d q = centreOfGravity(handFrame(), kPaperFractions, weights);
    const double z = (210.7008 + 28.02376) / 0.3698; // 645.5505...
    QVERIFY2(near(q, Eigen::Vector3d(100, 0, z), kTol), text(q).constData());
    QVERIFY(std::abs(q.z() - 645.5505) < 1e-3);
}

void TestBodyCog::oneLimbAloneIsItsCentre()
{
    // A weight of zero is allowed while the sum is positive: the centre is then the one limb's.
    LimbWeights weights;
    weights.mu = {0, 0, 0, 5};
    QVERIFY(weights.valid());
    const Eigen::Vector3d q = centreOfGravity(handFrame(), kPaperFractions, weights);
    QVERIFY2(near(q, Eigen::Vector3d(88.4, -100, 323.6), kTol), text(q).constData());
}

void TestBodyCog::bodyMovedAsOneMovesItsCentreAsMuch()
{
    // The weights sum to 1 after normalisation, whatever they were: a body translated by d moves
    // its centre by d, for the default weights and for weights summing to far more or less than 1.
    std::mt19937 random(20261216);
    std::uniform_real_distribution<double> offset(-500.0, 500.0);
    std::uniform_real_distribution<double> weight(0.0, 30.0);
    for (int trial = 0; trial < 50; ++trial) {
        const Eigen::Vector3d d(offset(random), offset(random), offset(random));
        LimbWeights weights;
        if (trial % 2 == 1)
            weights.mu = {weight(random), weight(random), weight(random), weight(random) + 0.1};
        BodyFrame moved = handFrame();
        for (Eigen::Vector3d &p : moved.joints)
            p += d;
        for (const SegmentFractions &fractions : {kPaperFractions, kDeLevaFractions}) {
            const Eigen::Vector3d before = centreOfGravity(handFrame(), fractions, weights);
            const Eigen::Vector3d after = centreOfGravity(moved, fractions, weights);
            QVERIFY2(near(after - before, d, kTol), "trial " + QByteArray::number(trial) +
                                                        ": moved by " + text(after - before) +
                                                        ", expected " + text(d));
        }
    }
}

void TestBodyCog::doublingEveryWeightChangesNothing()
{
    LimbWeights weights;
    weights.mu = {1, 2, 3, 4};
    LimbWeights doubled;
    doubled.mu = {2, 4, 6, 8};
    LimbWeights tiny;
    tiny.mu = {1e-6, 2e-6, 3e-6, 4e-6};
    const Eigen::Vector3d q = centreOfGravity(handFrame(), kDeLevaFractions, weights);
    QVERIFY(near(centreOfGravity(handFrame(), kDeLevaFractions, doubled), q, 1e-12));
    QVERIFY(near(centreOfGravity(handFrame(), kDeLevaFractions, tiny), q, kTol));
}

void TestBodyCog::segmentTables()
{
    QCOMPARE(kPaperFractions.thigh, 0.39);
    QCOMPARE(kPaperFractions.calf, 0.42);
    QCOMPARE(kDeLevaFractions.thigh, 0.4095);
    QCOMPARE(kDeLevaFractions.calf, 0.4459);
    QCOMPARE(SegmentFractions{}, kPaperFractions); // the paper's is the default
    // A straight vertical leg: hip at 1000 mm, knee at 600 mm, ankle at 200 mm. de Leva's thigh
    // centre lies 0.4095 * 400 = 163.8 mm below the hip (z = 836.2), the shank's
    // 0.4459 * 400 = 178.36 mm below the knee (z = 421.64).
    BodyFrame frame;
    for (const Joint hip : {Joint::LeftHip, Joint::RightHip})
        setJoint(frame, hip, 0, 0, 1000);
    for (const Joint knee : {Joint::LeftKnee, Joint::RightKnee})
        setJoint(frame, knee, 0, 0, 600);
    for (const Joint ankle : {Joint::LeftAnkle, Joint::RightAnkle})
        setJoint(frame, ankle, 0, 0, 200);
    const auto centres = limbCentres(frame, kDeLevaFractions);
    QVERIFY(std::abs(centres[int(Limb::LeftThigh)].z() - 836.2) < kTol);
    QVERIFY(std::abs(centres[int(Limb::RightThigh)].z() - 836.2) < kTol);
    QVERIFY(std::abs(centres[int(Limb::LeftCalf)].z() - 421.64) < kTol);
    QVERIFY(std::abs(centres[int(Limb::RightCalf)].z() - 421.64) < kTol);
}

void TestBodyCog::invalidWeights()
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const std::array<std::array<double, kLimbs>, 6> refused{{
        {0, 0, 0, 0},        // no weight at all
        {1, 1, 1, -0.5},     // negative, though the sum is positive
        {1, nan, 1, 1},      // not a number
        {1, inf, 1, 1},      // infinite
        {-1, -1, -1, -1},    // all negative
        {1e308, 1e308, 0, 0} // the sum overflows
    }};
    for (const auto &mu : refused) {
        LimbWeights weights;
        weights.mu = mu;
        QVERIFY2(!weights.valid(), QByteArray::number(mu[0]) + " " + QByteArray::number(mu[1]) +
                                       " " + QByteArray::number(mu[2]) + " " +
                                       QByteArray::number(mu[3]));
    }
    QVERIFY(LimbWeights{}.valid());
}

QTEST_APPLESS_MAIN(TestBodyCog)
#include "tst_body_cog.moc"
