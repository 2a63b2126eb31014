// Every planner code in the user's language (model/messages.h).
#include "model/messages.h"

#include "model/time_rounding.h"

#include "project_reader.h"

#include <QCoreApplication>

#include <cmath>

namespace bs {

namespace {

struct Messages
{
    Q_DECLARE_TR_FUNCTIONS(bs::Messages)
};

QString number(double value)
{
    return QString::number(value, 'g', 4);
}

//! A value and the limit it is compared with, with as many significant digits as it takes to
//! tell them apart (4 at least): "pinned at 28.05 s, before 28.05 s" would read as a
//! contradiction where the limit is 28.0502 s.
std::pair<QString, QString> apart(double value, double limit)
{
    int precision = 4;
    while (precision < 15 &&
           QString::number(value, 'g', precision) == QString::number(limit, 'g', precision))
        ++precision;
    return {QString::number(value, 'g', precision), QString::number(limit, 'g', precision)};
}

QString fixed(double value, int decimals)
{
    return QString::number(value, 'f', decimals);
}

//! A length outside the stroke with 1 decimal, or more where 1 would round it onto the stroke
//! ("500.0 mm is outside the stroke 500-800 mm" would read as a contradiction).
QString lengthOutside(double length, double strokeMin, double strokeMax)
{
    if (!std::isfinite(length))
        return detail::formatNumber(length);
    for (int decimals = 1; decimals < 6; ++decimals) {
        const QString text = fixed(length, decimals);
        const double shown = text.toDouble();
        if (shown < strokeMin || shown > strokeMax)
            return text;
    }
    return detail::formatNumber(length);
}

} // namespace

QString describeInputError(const planner::InputError &e)
{
    const auto n = number;
    const auto [value, limit] = apart(e.value, e.limit);
    using C = planner::InputError;
    switch (e.code) {
    case C::None:
        return {};
    case C::TooFewViaPoints:
        return Messages::tr("at least two via points are needed, got %1").arg(n(e.value));
    case C::StrokeOrder:
        return Messages::tr("stroke: the minimum must be below the maximum, got %1-%2 mm")
            .arg(value, limit);
    case C::VelocityLimit:
        return Messages::tr("velocity limit of cylinder %1 must be positive, got %2 mm/s")
            .arg(e.cylinder)
            .arg(n(e.value));
    case C::AccelerationLimit:
        return Messages::tr("acceleration limit of cylinder %1 must be positive, got %2 mm/s^2")
            .arg(e.cylinder)
            .arg(n(e.value));
    case C::MinSpeed:
        return Messages::tr("minimum speed of cylinder %1 must be positive, got %2 mm/s")
            .arg(e.cylinder)
            .arg(n(e.value));
    case C::StartVelocity:
        return Messages::tr("start velocity of cylinder %1 is %2 mm/s, beyond the limit %3 mm/s")
            .arg(e.cylinder)
            .arg(value, limit);
    case C::EndVelocity:
        return Messages::tr("end velocity of cylinder %1 is %2 mm/s, beyond the limit %3 mm/s")
            .arg(e.cylinder)
            .arg(value, limit);
    case C::StartAcceleration:
        return Messages::tr(
                   "start acceleration of cylinder %1 is %2 mm/s^2, beyond the limit %3 mm/s^2")
            .arg(e.cylinder)
            .arg(value, limit);
    case C::EndAcceleration:
        return Messages::tr(
                   "end acceleration of cylinder %1 is %2 mm/s^2, beyond the limit %3 mm/s^2")
            .arg(e.cylinder)
            .arg(value, limit);
    case C::ViaPointNotFinite:
        return Messages::tr("via point %1 has a length that is not a number").arg(e.viaPoint);
    case C::ViaPointOutsideStroke:
        return Messages::tr(
                   "via point %1, cylinder %2: length %3 mm is outside the stroke %4-%5 mm")
            .arg(e.viaPoint)
            .arg(e.cylinder)
            .arg(lengthOutside(e.value, e.limit, e.other), detail::formatNumber(e.limit),
                 detail::formatNumber(e.other));
    case C::TotalTimeNotPositive:
        return Messages::tr("total time must be a positive number of seconds, got %1 s")
            .arg(n(e.value));
    case C::TotalTimeBelowMinimum:
        return Messages::tr("total time %1 s is below T_min = %2 s, the least time in which "
                            "cylinder %3 can travel its path at its velocity limit (eq. (23))")
            .arg(value, limit)
            .arg(e.cylinder);
    case C::NegativeWeights:
        return Messages::tr(
                   "weights must be non-negative numbers, got time weight %1 and jerk weight %2")
            .arg(value, limit);
    case C::BothWeightsZero:
        return Messages::tr("time weight and jerk weight are both zero: nothing to optimise");
    case C::TimeWeightZero:
        return Messages::tr("time weight is zero: without a price on time the smoothest motion "
                            "is infinitely slow; give a positive time weight");
    case C::NoMotion:
        return Messages::tr(
            "the via points do not move any cylinder: a weighted plan has nothing to time");
    case C::Dwell:
        return Messages::tr("via points %1 and %2 are the same (a dwell): a minimum speed cannot "
                            "time a stop; use the fixed policy or remove the repeated via point")
            .arg(e.viaPoint)
            .arg(e.viaPoint + 1);
    case C::TimingCount:
        return Messages::tr("the timing has %1 entries for %2 via points: give one per via point "
                            "or none")
            .arg(value, limit);
    case C::ArrivalNotValid:
        return Messages::tr("via point %1: an arrival time must be a finite, non-negative number "
                            "of seconds (0 on the first via point), got %2 s")
            .arg(e.viaPoint)
            .arg(n(e.value));
    case C::PinOrder:
        return Messages::tr("via point %1 is pinned at %2 s, not after via point %3, which is "
                            "pinned at %4 s")
            .arg(e.viaPoint)
            .arg(n(e.value))
            .arg(e.otherViaPoint)
            .arg(n(e.limit));
    case C::PinBeforeVelocityBound:
        return Messages::tr("via point %1 is pinned at %2 s, before %3 s, the earliest arrival "
                            "cylinder %4 allows at its velocity limit (eq. (23))")
            .arg(e.viaPoint)
            .arg(value, limit)
            .arg(e.cylinder);
    case C::PinAfterTotalTime:
        return Messages::tr("via point %1 is pinned at %2 s, after the total time %3 s")
            .arg(e.viaPoint)
            .arg(value, limit);
    case C::LastPinNotTotalTime:
        return Messages::tr("via point %1 is the last one and is pinned at %2 s, but a fixed total "
                            "time reaches it at %3 s (the total time less its hold); clear the "
                            "pin or change the total time")
            .arg(e.viaPoint)
            .arg(value, limit);
    case C::PinOnEqual:
        return Messages::tr("via point %1: the equal policy does not optimise times, so it takes "
                            "no pinned arrival and no interval bounds; use the fixed policy")
            .arg(e.viaPoint);
    case C::HoldNotValid:
        return Messages::tr("via point %1: a hold must be a finite, non-negative number of "
                            "seconds, got %2 s")
            .arg(e.viaPoint)
            .arg(n(e.value));
    case C::HoldWhileMoving:
        return Messages::tr("via point %1 cannot be held: the boundary velocity or acceleration "
                            "of cylinder %2 there is %3, and a hold starts and ends at rest")
            .arg(e.viaPoint)
            .arg(e.cylinder)
            .arg(n(e.value));
    case C::HoldsExceedTotalTime:
        return Messages::tr("the holds add up to %1 s, which leaves no time to move within the "
                            "total time %2 s")
            .arg(value, limit);
    case C::IntervalBoundNotValid:
        return Messages::tr("via point %1: an interval bound must be a finite, non-negative number "
                            "of seconds on a via point that has a next one, got %2 s")
            .arg(e.viaPoint)
            .arg(n(e.value));
    case C::IntervalBoundsOrder:
        return Messages::tr("via point %1: the minimum interval %2 s is above the maximum "
                            "interval %3 s")
            .arg(e.viaPoint)
            .arg(value, limit);
    case C::MinIntervalAboveSpeedCap:
        return Messages::tr("via point %1: the minimum interval %2 s is above %3 s, the longest "
                            "interval the minimum speed allows (eq. (21))")
            .arg(e.viaPoint)
            .arg(value, limit);
    case C::PinsAndIntervalBounds:
        if (e.value < e.limit)
            return Messages::tr("via points %1 and %2 are pinned %3 s apart, but the minimum "
                                "intervals between them add up to %4 s")
                .arg(e.otherViaPoint)
                .arg(e.viaPoint)
                .arg(value, limit);
        return Messages::tr("via points %1 and %2 are pinned %3 s apart, but the maximum "
                            "intervals between them add up to only %4 s")
            .arg(e.otherViaPoint)
            .arg(e.viaPoint)
            .arg(value, limit);
    }
    return QString::fromStdString(e.message);
}

QString describeUnmetPin(const planner::UnmetPin &pin)
{
    if (!std::isfinite(pin.earliest))
        return Messages::tr("via point %1 is pinned at %2 s; no arrival within the limits was "
                            "found")
            .arg(pin.viaPoint + 1)
            .arg(fixed(pin.pinned, 2));
    return Messages::tr("via point %1 is pinned at %2 s; the earliest arrival within the limits "
                        "is %3 s")
        .arg(pin.viaPoint + 1)
        .arg(fixed(pin.pinned, 2), fixed(pin.earliest, 2));
}

QString quantityName(planner::Quantity quantity)
{
    switch (quantity) {
    case planner::Quantity::Position:
        return Messages::tr("position [mm]");
    case planner::Quantity::Velocity:
        return Messages::tr("velocity [mm/s]");
    case planner::Quantity::Acceleration:
        return Messages::tr("acceleration [mm/s^2]");
    case planner::Quantity::Interpolation:
        return Messages::tr("via point miss [mm]");
    case planner::Quantity::Continuity:
        return Messages::tr("continuity");
    case planner::Quantity::Boundary:
        return Messages::tr("boundary condition");
    case planner::Quantity::Timing:
        return Messages::tr("timing [s]");
    }
    return QString();
}

QString describeViolation(const planner::Violation &v)
{
    const QString t = fixed(v.time, 2);
    switch (v.quantity) {
    case planner::Quantity::Velocity:
        return Messages::tr("Cylinder %1 is too fast at t = %2 s: %3 mm/s, its velocity limit is "
                            "%4 mm/s.")
            .arg(v.cylinder + 1)
            .arg(t, fixed(std::abs(v.value), 1), fixed(v.limit, 1));
    case planner::Quantity::Acceleration:
        return Messages::tr("Cylinder %1 accelerates too hard at t = %2 s: %3 mm/s\u00b2, its "
                            "acceleration limit is %4 mm/s\u00b2.")
            .arg(v.cylinder + 1)
            .arg(t, fixed(std::abs(v.value), 1), fixed(v.limit, 1));
    case planner::Quantity::Position:
        return Messages::tr("Cylinder %1 leaves its stroke at t = %2 s: %3 mm, the stroke ends at "
                            "%4 mm.")
            .arg(v.cylinder + 1)
            .arg(t, fixed(v.value, 1), fixed(v.limit, 1));
    case planner::Quantity::Timing:
        return Messages::tr("The timing is not kept at t = %1 s: %2 s where %3 s was asked for.")
            .arg(t, fixed(v.value, 3), fixed(v.limit, 3));
    case planner::Quantity::Interpolation:
    case planner::Quantity::Continuity:
    case planner::Quantity::Boundary:
        break;
    }
    return Messages::tr("Cylinder %1 breaks a limit at t = %2 s: %3 against %4.")
        .arg(v.cylinder + 1)
        .arg(t, fixed(v.value, 3), fixed(v.limit, 3));
}

QString describePlanFailure(const planner::PlanResult &result)
{
    switch (result.status) {
    case planner::PlanStatus::Ok:
        return {};
    case planner::PlanStatus::InputError:
        return result.inputError ? describeInputError(result.inputError)
                                 : QString::fromStdString(result.message);
    case planner::PlanStatus::Cancelled:
        return Messages::tr("Planning was cancelled.");
    case planner::PlanStatus::Infeasible:
        break;
    }
    if (!result.unmetPins.empty())
        return Messages::tr("No plan within the limits: %1.")
            .arg(describeUnmetPin(result.unmetPins.front()));
    if (result.violations.empty())
        return Messages::tr("No plan within the limits: the spline system cannot be solved for "
                            "these intervals.");
    const QString worst = describeViolation(result.violations.front());
    if (!std::isfinite(result.minFeasibleTime))
        return Messages::tr("No plan within the limits. %1").arg(worst);
    // Rounded up as the window offers it: never below the time found feasible.
    const double offered = roundUpTime(result.minFeasibleTime);
    return Messages::tr("No plan within the limits. %1 The smallest total time with a feasible "
                        "plan is %2 s.")
        .arg(worst, fixed(offered, kTimeDecimals));
}

QString motionRuleText(MotionRule rule)
{
    switch (rule) {
    case MotionRule::BelowStrokeMinimum:
        return Messages::tr("is below the stroke minimum");
    case MotionRule::AboveStrokeMaximum:
        return Messages::tr("is above the stroke maximum");
    case MotionRule::AboveLimit:
        return Messages::tr("exceeds the limit");
    case MotionRule::FiniteDifferenceAboveLimit:
        return Messages::tr("(finite difference of the lengths) exceeds the limit");
    case MotionRule::MissesViaPoint:
        return Messages::tr("misses the via point");
    }
    return {};
}

QString motionQuantityName(const QString &key)
{
    // The keys are what --verify's JSON reports; only their names are translated.
    static const char *const names[][2] = {
        {"length", QT_TRANSLATE_NOOP("bs::Messages", "length")},
        {"velocity", QT_TRANSLATE_NOOP("bs::Messages", "velocity")},
        {"acceleration", QT_TRANSLATE_NOOP("bs::Messages", "acceleration")},
        {"time", QT_TRANSLATE_NOOP("bs::Messages", "time")},
        {"sample count", QT_TRANSLATE_NOOP("bs::Messages", "sample count")},
        {"duration", QT_TRANSLATE_NOOP("bs::Messages", "duration")},
        {"rotation", QT_TRANSLATE_NOOP("bs::Messages", "rotation")},
        {"length continuity", QT_TRANSLATE_NOOP("bs::Messages", "length continuity")},
        {"velocity continuity", QT_TRANSLATE_NOOP("bs::Messages", "velocity continuity")},
        {"acceleration continuity", QT_TRANSLATE_NOOP("bs::Messages", "acceleration continuity")},
        {"start velocity", QT_TRANSLATE_NOOP("bs::Messages", "start velocity")},
        {"end velocity", QT_TRANSLATE_NOOP("bs::Messages", "end velocity")},
        {"start acceleration", QT_TRANSLATE_NOOP("bs::Messages", "start acceleration")},
        {"end acceleration", QT_TRANSLATE_NOOP("bs::Messages", "end acceleration")},
    };
    for (const auto &[k, name] : names)
        if (key == QLatin1String(k))
            return Messages::tr(name);
    return key;
}

QString describeMotionViolation(const QString &where, const MotionViolation &v, const QString &rule)
{
    auto withUnit = [&v](double x) {
        const QString n = QString::number(x, 'g', 10);
        return v.unit.isEmpty() ? n : QStringLiteral("%1 %2").arg(n, v.unit);
    };
    const QString quantity = motionQuantityName(v.quantity);
    const QString value = withUnit(v.value), limit = withUnit(v.limit);
    const QString t = QString::number(v.time, 'f', 6);
    const bool timed = std::isfinite(v.time);
    if (timed && v.cylinder > 0)
        return Messages::tr("%1 at t = %2 s, cylinder %3: %4 %5 %6 %7")
            .arg(where, t)
            .arg(v.cylinder)
            .arg(quantity, value, rule, limit);
    if (timed)
        return Messages::tr("%1 at t = %2 s: %3 %4 %5 %6")
            .arg(where, t, quantity, value, rule, limit);
    if (v.cylinder > 0)
        return Messages::tr("%1, cylinder %2: %3 %4 %5 %6")
            .arg(where)
            .arg(v.cylinder)
            .arg(quantity, value, rule, limit);
    return Messages::tr("%1: %2 %3 %4 %5").arg(where, quantity, value, rule, limit);
}

} // namespace bs

namespace bs {

namespace {

//! A failed plan's first reason: its input error, or its worst violation.
QString planReason(const planner::InputError &error, const std::vector<planner::Violation> &v,
                   const std::string &message)
{
    if (error)
        return describeInputError(error);
    if (!v.empty())
        return describeViolation(v.front());
    return QString::fromStdString(message);
}

} // namespace

QString describeSessionFailure(planner::SessionResult::Problem problem,
                               const std::vector<planner::SegmentPlan> &plans,
                               const std::vector<Segment> &segments,
                               const planner::PlanResult &result)
{
    using Problem = planner::SessionResult::Problem;
    using SegmentProblem = planner::SegmentPlan::Problem;
    switch (problem) {
    case Problem::None:
        return {};
    case Problem::Cancelled:
        return Messages::tr("Planning was cancelled.");
    case Problem::NoSegments:
        return Messages::tr("The session has no segments.");
    case Problem::NothingMoves:
        return Messages::tr("The session only holds still: no segment moves the platform.");
    case Problem::FinalStop:
        return Messages::tr("The stop after the last segment cannot be planned: %1")
            .arg(planReason({}, result.violations, result.message));
    case Problem::Joined:
        return Messages::tr("The joined session breaks a limit: %1")
            .arg(planReason({}, result.violations, result.message));
    case Problem::Segment:
        break;
    }
    for (std::size_t i = 0; i < plans.size(); ++i) {
        const planner::SegmentPlan &p = plans[i];
        if (p.problem == SegmentProblem::None)
            continue;
        const QString name = i < segments.size() ? segments[i].name : QString();
        QString why;
        switch (p.problem) {
        case SegmentProblem::None:
            break;
        case SegmentProblem::Plan:
            why = planReason(p.inputError, p.violations, p.message);
            // A generated motion too large for the machine: the fit is the remedy.
            if (i < segments.size() && segments[i].kind != SegmentKind::ViaPoints &&
                segments[i].kind != SegmentKind::Hold && !segments[i].fitToLimits)
                why = Messages::tr("%1 (times from the segment's start; turn on fit to limits to "
                                   "play it at the largest amplitude the platform allows)")
                          .arg(why);
            break;
        case SegmentProblem::NoAmplitude:
            why = Messages::tr("the motion is impossible on this platform: even at 0.1 % of its "
                               "amplitude it breaks a limit.");
            break;
        case SegmentProblem::LeadIn:
            why = Messages::tr("its lead-in from the segment before cannot be planned: %1")
                      .arg(planReason(p.inputError, p.violations, p.message));
            break;
        case SegmentProblem::HoldNotValid:
            why = Messages::tr("a hold must last a positive number of seconds.");
            break;
        case SegmentProblem::SignalTooShort:
            why = Messages::tr("its motion is shorter than one sample.");
            break;
        }
        return Messages::tr("Segment %1 (\"%2\"): %3").arg(i + 1).arg(name, why);
    }
    return QString::fromStdString(result.message);
}

} // namespace bs
