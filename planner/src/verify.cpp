// Deliberately independent of the optimiser: it reads only the finished spline's knots, positions
// and accelerations, forms the cubic coefficients of eq. (8) and bounds every quantity in closed
// form (roots of the derivative), so a mistake in the constraint code cannot hide here.
#include "planner/verify.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace bs::planner {

namespace {

//! Relative excess of |value| over limit (0 when within, with the rounding tolerance).
double excess(double value, double limit)
{
    const double over = std::abs(value) - limit * (1.0 + kVerifyRelTol);
    return over > 0.0 ? over / limit : 0.0;
}

//! Points of [0, h] where a polynomial with derivative coefficients (A s^2 + B s + C) can have an
//! extremum: the ends and the real roots inside.
void criticalPoints(double A, double B, double C, double h, std::vector<double> &out)
{
    out.assign({0.0, h});
    if (std::abs(A) < 1e-300) {
        if (std::abs(B) > 1e-300) {
            const double s = -C / B;
            if (s > 0.0 && s < h)
                out.push_back(s);
        }
        return;
    }
    const double disc = B * B - 4.0 * A * C;
    if (disc < 0.0)
        return;
    const double sq = std::sqrt(disc);
    // Numerically stable pair of roots.
    const double qv = -0.5 * (B + std::copysign(sq, B));
    for (double s : {qv / A, qv != 0.0 ? C / qv : 0.0}) {
        if (s > 0.0 && s < h)
            out.push_back(s);
    }
}

} // namespace

Verification verify(const JointSpline &spline, const std::vector<CylinderValues> &viaPoints,
                    const Limits &limits, const Boundary &boundary)
{
    Verification v;
    struct Found
    {
        Violation violation;
        double relative;
    };
    std::vector<Found> found;
    auto report = [&](int j, double t, Quantity q, double value, double limit, double rel) {
        found.push_back({{j, t, q, value, limit}, rel});
    };
    const auto &knots = spline.knots();
    const std::size_t n = spline.pieceCount();
    // The knots pass the via points in order, each once, or twice around a hold piece.
    bool ordered = n >= 3 && viaPoints.size() >= 2;
    for (std::size_t k = 0, next = 0; ordered && k <= n; ++k) {
        const int via = spline.viaPointOfKnot(k);
        if (via < 0)
            continue;
        if (static_cast<std::size_t>(via) == next)
            ++next;
        else if (!(k > 0 && spline.isHoldPiece(k - 1)))
            ordered = false;
        if (k == n)
            ordered = ordered && next == viaPoints.size();
    }
    if (!ordered) {
        report(0, 0.0, Quantity::Interpolation, static_cast<double>(n), 0.0, 1.0);
        v.violations.push_back(found.front().violation);
        return v;
    }
    // Tolerances for identities that hold exactly in real arithmetic: positions agree to 1e-9 of
    // the stroke, velocities/accelerations at joins and ends to 1e-9 of their limits.
    const double posTol = 1e-9 * std::max(1.0, limits.strokeMax);
    std::vector<double> crit;
    for (int j = 0; j < kCylinders; ++j) {
        const double vc = limits.velocity[j], ac = limits.acceleration[j];
        double vmax = 0.0, amax = 0.0;
        double pmin = INFINITY, pmax = -INFINITY;
        for (std::size_t i = 0; i < n; ++i) {
            const double h = knots[i + 1] - knots[i];
            if (!(h > 0.0)) {
                report(j, knots[i], Quantity::Continuity, h, 0.0, 1.0);
                continue;
            }
            // Named copies, not a structured binding: the lambdas below capture them, which
            // C++20 allows only from Clang 16 on.
            const std::array<double, 4> coef = spline.coefficients(j, i);
            const double a = coef[0], b = coef[1], c = coef[2], d = coef[3];
            auto pos = [&](double s) { return ((a * s + b) * s + c) * s + d; };
            auto vel = [&](double s) { return (3.0 * a * s + 2.0 * b) * s + c; };
            auto acc = [&](double s) { return 6.0 * a * s + 2.0 * b; };
            // Position extremes: roots of the velocity 3a s^2 + 2b s + c.
            // A knot is the end of one piece and the start of the next: it is reported once,
            // as the start, except at the very end of the motion.
            const bool lastPiece = i + 1 == n;
            auto reportHere = [&](double s) { return s < h || lastPiece; };
            criticalPoints(3.0 * a, 2.0 * b, c, h, crit);
            for (double s : crit) {
                const double p = pos(s);
                pmin = std::min(pmin, p);
                pmax = std::max(pmax, p);
                if (reportHere(s) &&
                    (p < limits.strokeMin - posTol || p > limits.strokeMax + posTol)) {
                    const double lim = p < limits.strokeMin ? limits.strokeMin : limits.strokeMax;
                    report(j, knots[i] + s, Quantity::Position, p, lim,
                           std::abs(p - lim) / (limits.strokeMax - limits.strokeMin));
                }
            }
            // Velocity extremes: ends and the root of the acceleration 6a s + 2b (eq. (17)).
            criticalPoints(0.0, 6.0 * a, 2.0 * b, h, crit);
            for (double s : crit) {
                const double vel_s = vel(s);
                vmax = std::max(vmax, std::abs(vel_s));
                if (const double e = excess(vel_s, vc); e > 0.0 && reportHere(s))
                    report(j, knots[i] + s, Quantity::Velocity, vel_s, vc, e);
            }
            // Acceleration is linear on a piece: its ends bound it (eq. (19)).
            for (double s : {0.0, h}) {
                const double acc_s = acc(s);
                amax = std::max(amax, std::abs(acc_s));
                if (const double e = excess(acc_s, ac); e > 0.0 && reportHere(s))
                    report(j, knots[i] + s, Quantity::Acceleration, acc_s, ac, e);
            }
            // C0, C1, C2 at the join with the next piece.
            if (i + 1 < n) {
                const auto [a2, b2, c2, d2] = spline.coefficients(j, i + 1);
                if (std::abs(pos(h) - d2) > posTol)
                    report(j, knots[i + 1], Quantity::Continuity, pos(h) - d2, 0.0, 1.0);
                if (std::abs(vel(h) - c2) > 1e-9 * vc)
                    report(j, knots[i + 1], Quantity::Continuity, vel(h) - c2, 0.0, 1.0);
                if (std::abs(acc(h) - 2.0 * b2) > 1e-9 * ac)
                    report(j, knots[i + 1], Quantity::Continuity, acc(h) - 2.0 * b2, 0.0, 1.0);
            }
        }
        // The via points are passed at their knots; a hold piece stands still: no velocity,
        // acceleration or jerk at all (its cubic is the constant of its via point).
        for (std::size_t i = 0; i < n; ++i) {
            if (!spline.isHoldPiece(i))
                continue;
            const auto [a, b, c, d] = spline.coefficients(j, i);
            const double h = knots[i + 1] - knots[i];
            if (std::abs(c) > 1e-9 * vc || std::abs(2.0 * b) > 1e-9 * ac ||
                std::abs(6.0 * a) * h > 1e-9 * ac)
                report(j, knots[i], Quantity::Continuity, std::max(std::abs(c), std::abs(2.0 * b)),
                       0.0, 1.0);
        }
        for (std::size_t k = 0; k <= n; ++k) {
            if (spline.isVirtualKnot(k))
                continue;
            const auto via = static_cast<std::size_t>(spline.viaPointOfKnot(k));
            const double p = spline.positions(j)[k];
            const double at =
                k < n ? spline.coefficients(j, k)[3] : spline.evaluate(knots[n]).position[j];
            if (std::abs(p - viaPoints[via][j]) > posTol ||
                std::abs(at - viaPoints[via][j]) > posTol)
                report(j, knots[k], Quantity::Interpolation, at, viaPoints[via][j], 1.0);
        }
        // Boundary conditions, eq. (10).
        const auto first = spline.coefficients(j, 0);
        const auto last = spline.coefficients(j, n - 1);
        const double hl = knots[n] - knots[n - 1];
        const double endV = (3.0 * last[0] * hl + 2.0 * last[1]) * hl + last[2];
        const double endA = 6.0 * last[0] * hl + 2.0 * last[1];
        const double vTol = 1e-9 * vc, aTol = 1e-9 * ac;
        if (std::abs(first[2] - boundary.startVelocity[j]) > vTol)
            report(j, knots[0], Quantity::Boundary, first[2], boundary.startVelocity[j], 1.0);
        if (std::abs(2.0 * first[1] - boundary.startAcceleration[j]) > aTol)
            report(j, knots[0], Quantity::Boundary, 2.0 * first[1], boundary.startAcceleration[j],
                   1.0);
        if (std::abs(endV - boundary.endVelocity[j]) > vTol)
            report(j, knots[n], Quantity::Boundary, endV, boundary.endVelocity[j], 1.0);
        if (std::abs(endA - boundary.endAcceleration[j]) > aTol)
            report(j, knots[n], Quantity::Boundary, endA, boundary.endAcceleration[j], 1.0);
        v.maxVelocity[j] = vmax;
        v.maxAcceleration[j] = amax;
        v.minPosition[j] = pmin;
        v.maxPosition[j] = pmax;
    }
    std::stable_sort(found.begin(), found.end(),
                     [](const Found &x, const Found &y) { return x.relative > y.relative; });
    for (const auto &f : found)
        v.violations.push_back(f.violation);
    v.worstExcess = found.empty() ? 0.0 : found.front().relative;
    v.ok = v.violations.empty();
    return v;
}

Verification verify(const JointSpline &spline, const PlanInput &input)
{
    Verification v = verify(spline, input.viaPoints, input.limits, input.boundary);
    // The timing, from the knots alone: every pin met to 1e-9 s, every hold as long as asked
    // and at its via point, every interval within its bounds (1e-9 s and 1e-9 relative for the
    // rounding of summing the knot intervals).
    const auto &knots = spline.knots();
    const std::vector<double> arrival = spline.arrivalTimes();
    const std::vector<Hold> holds = spline.holds();
    std::vector<Violation> found;
    auto tol = [](double t) { return 1e-9 * std::max(1.0, std::abs(t)); };
    for (std::size_t i = 0; i < input.timing.size() && i < arrival.size(); ++i) {
        const ViaPointTiming &t = input.timing[i];
        if (t.pinned() && std::abs(arrival[i] - t.arrival) > tol(t.arrival))
            found.push_back({0, t.arrival, Quantity::Timing, arrival[i], t.arrival});
        double held = 0.0;
        for (const Hold &h : holds)
            if (h.viaPoint == static_cast<int>(i))
                held += h.end - h.start;
        if (std::abs(held - t.hold) > tol(t.hold))
            found.push_back({0, arrival[i], Quantity::Timing, held, t.hold});
        if (i + 1 < arrival.size()) {
            const double interval = arrival[i + 1] - arrival[i] - held;
            if (interval < t.minInterval - tol(t.minInterval))
                found.push_back({0, arrival[i], Quantity::Timing, interval, t.minInterval});
            if (interval > t.maxInterval + tol(t.maxInterval))
                found.push_back({0, arrival[i], Quantity::Timing, interval, t.maxInterval});
        }
    }
    const PolicyKind kind = input.policy.kind;
    if ((kind == PolicyKind::Fixed || kind == PolicyKind::Equal) && !knots.empty() &&
        std::abs(spline.totalTime() - input.policy.totalTime) > tol(input.policy.totalTime))
        found.push_back(
            {0, spline.totalTime(), Quantity::Timing, spline.totalTime(), input.policy.totalTime});
    if (!found.empty()) {
        v.violations.insert(v.violations.end(), found.begin(), found.end());
        v.worstExcess = std::max(v.worstExcess, 1.0);
        v.ok = false;
    }
    return v;
}

} // namespace bs::planner
