#include "planner/spline.h"

#include "planner/layout.h"
#include "spline_problem.h"

#include <algorithm>
#include <cmath>

namespace bs::planner {

JointSpline::JointSpline(std::vector<double> knots, std::array<std::vector<double>, kCylinders> q,
                         std::array<std::vector<double>, kCylinders> m,
                         std::vector<int> viaPointOfKnot)
    : m_knots(std::move(knots))
    , m_q(std::move(q))
    , m_m(std::move(m))
    , m_via(std::move(viaPointOfKnot))
{
    if (!m_via.empty() || m_knots.size() < 4)
        return;
    // The paper's single move: knot 0 is via point 0, knots 1 and n-1 virtual, knot k via k-1.
    const std::size_t n = m_knots.size() - 1;
    m_via.resize(m_knots.size());
    for (std::size_t k = 0; k <= n; ++k)
        m_via[k] =
            k == 0 ? 0 : (k == 1 || k + 1 == n ? -1 : static_cast<int>(k == n ? n - 2 : k - 1));
}

bool JointSpline::isVirtualKnot(std::size_t knot) const
{
    return knot < m_via.size() && m_via[knot] < 0;
}

int JointSpline::viaPointOfKnot(std::size_t knot) const
{
    return knot < m_via.size() ? m_via[knot] : -1;
}

bool JointSpline::isHoldPiece(std::size_t piece) const
{
    return piece + 1 < m_via.size() && m_via[piece] >= 0 && m_via[piece] == m_via[piece + 1];
}

std::vector<double> JointSpline::arrivalTimes() const
{
    std::vector<double> times;
    for (std::size_t k = 0; k < m_via.size(); ++k)
        if (m_via[k] >= 0 && static_cast<std::size_t>(m_via[k]) == times.size())
            times.push_back(m_knots[k]);
    return times;
}

std::vector<Hold> JointSpline::holds() const
{
    std::vector<Hold> out;
    for (std::size_t i = 0; i + 1 < m_via.size(); ++i)
        if (isHoldPiece(i))
            out.push_back({m_via[i], m_knots[i], m_knots[i + 1]});
    return out;
}

std::size_t JointSpline::pieceAt(double t) const
{
    if (m_knots.size() < 2)
        return 0;
    const auto it = std::upper_bound(m_knots.begin(), m_knots.end(), t);
    const auto index = static_cast<std::size_t>(std::distance(m_knots.begin(), it));
    return std::clamp<std::size_t>(index == 0 ? 0 : index - 1, 0, pieceCount() - 1);
}

std::array<double, 4> JointSpline::coefficients(int cylinder, std::size_t piece) const
{
    // eq. (11)-(12) expanded in s = t - t_i.
    const double h = m_knots[piece + 1] - m_knots[piece];
    const double q0 = m_q[cylinder][piece], q1 = m_q[cylinder][piece + 1];
    const double m0 = m_m[cylinder][piece], m1 = m_m[cylinder][piece + 1];
    const double a = (m1 - m0) / (6.0 * h);
    const double b = m0 / 2.0;
    const double c = (q1 - q0) / h - h * (2.0 * m0 + m1) / 6.0;
    return {a, b, c, q0};
}

JointSpline::Sample JointSpline::evaluate(double t) const
{
    Sample s;
    if (empty())
        return s;
    const std::size_t i = pieceAt(t);
    const double u = t - m_knots[i];
    for (int j = 0; j < kCylinders; ++j) {
        const auto [a, b, c, d] = coefficients(j, i);
        s.position[j] = ((a * u + b) * u + c) * u + d;
        s.velocity[j] = (3.0 * a * u + 2.0 * b) * u + c;
        s.acceleration[j] = 6.0 * a * u + 2.0 * b;
        s.jerk[j] = 6.0 * a;
    }
    return s;
}

double JointSpline::jerkIntegral() const
{
    double total = 0.0;
    for (int j = 0; j < kCylinders; ++j) {
        for (std::size_t i = 0; i + 1 < m_knots.size(); ++i) {
            const double dm = m_m[j][i + 1] - m_m[j][i];
            total += dm * dm / (m_knots[i + 1] - m_knots[i]); // eq. (15)
        }
    }
    return total;
}

std::vector<double> midpointKnotIntervals(const std::vector<double> &realIntervals)
{
    const std::size_t k = realIntervals.size();
    if (k == 0)
        return {};
    if (k == 1) {
        const double third = realIntervals[0] / 3.0;
        return {third, third, third};
    }
    std::vector<double> h;
    h.reserve(k + 2);
    h.push_back(realIntervals.front() / 2.0); // eq. (9): t~1 = (t0 + t2) / 2
    h.push_back(realIntervals.front() / 2.0);
    for (std::size_t i = 1; i + 1 < k; ++i)
        h.push_back(realIntervals[i]);
    h.push_back(realIntervals.back() / 2.0); // t~(n-1) = (t(n-2) + t(n)) / 2
    h.push_back(realIntervals.back() / 2.0);
    return h;
}

std::vector<double> realIntervalsOf(const std::vector<double> &h)
{
    if (h.size() < 3)
        return {};
    if (h.size() == 3)
        return {h[0] + h[1] + h[2]};
    std::vector<double> real;
    real.reserve(h.size() - 2);
    real.push_back(h[0] + h[1]);
    for (std::size_t i = 2; i + 2 < h.size(); ++i)
        real.push_back(h[i]);
    real.push_back(h[h.size() - 2] + h[h.size() - 1]);
    return real;
}

std::optional<JointSpline> buildSpline(const std::vector<CylinderValues> &viaPoints,
                                       const std::vector<double> &h, const Boundary &boundary)
{
    if (viaPoints.size() < 2)
        return std::nullopt;
    return buildSpline(viaPoints, h, boundary, KnotLayout(viaPoints.size(), {}));
}

std::optional<JointSpline> buildSpline(const std::vector<CylinderValues> &viaPoints,
                                       const std::vector<double> &h, const Boundary &boundary,
                                       const KnotLayout &layout)
{
    if (viaPoints.size() < 2 || layout.viaCount() != viaPoints.size() ||
        h.size() != layout.pieceCount())
        return std::nullopt;
    detail::SplineSystem system(viaPoints, boundary, layout);
    system.h() = h;
    if (!system.solveAll())
        return std::nullopt;
    std::vector<double> knots(h.size() + 1, 0.0);
    for (std::size_t i = 0; i < h.size(); ++i)
        knots[i + 1] = knots[i] + h[i];
    return JointSpline(std::move(knots), system.positions(), system.accelerations(),
                       layout.viaOfKnot());
}

} // namespace bs::planner
