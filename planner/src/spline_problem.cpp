#include "spline_problem.h"

#include <lapacke.h>

#include <cmath>

namespace bs::planner::detail {

SplineSystem::SplineSystem(const std::vector<CylinderValues> &viaPoints, const Boundary &boundary)
    : m_n(viaPoints.size() + 1)
    , m_boundary(boundary)
    , m_h(m_n, 1.0)
{
    const std::size_t viaCount = viaPoints.size();
    for (int j = 0; j < kCylinders; ++j) {
        m_realQ[j].resize(viaCount);
        for (std::size_t v = 0; v < viaCount; ++v)
            m_realQ[j][v] = viaPoints[v][j];
        m_q[j].assign(m_n + 1, 0.0);
        m_m[j].assign(m_n + 1, 0.0);
        // Real knots: 0 -> via 0, n -> last via, 2..n-2 -> via 1..m-2.
        m_q[j][0] = m_realQ[j].front();
        m_q[j][m_n] = m_realQ[j].back();
        for (std::size_t k = 2; k + 2 <= m_n; ++k)
            m_q[j][k] = m_realQ[j][k - 1];
        m_m[j][0] = boundary.startAcceleration[j]; // eq. (10)
        m_m[j][m_n] = boundary.endAcceleration[j];
    }
}

void SplineSystem::virtualRule(int j, std::size_t k, double &alpha, double &beta) const
{
    // eq. (9)
    if (k == 1) {
        const double h0 = m_h[0];
        alpha = m_q[j][0] + h0 * m_boundary.startVelocity[j] +
                h0 * h0 / 3.0 * m_boundary.startAcceleration[j];
        beta = h0 * h0 / 6.0;
    } else {
        const double hl = m_h[m_n - 1];
        alpha = m_q[j][m_n] - hl * m_boundary.endVelocity[j] +
                hl * hl / 3.0 * m_boundary.endAcceleration[j];
        beta = hl * hl / 6.0;
    }
}

double SplineSystem::virtualRuleDerivative(int j, std::size_t k) const
{
    if (k == 1) {
        const double h0 = m_h[0];
        return m_boundary.startVelocity[j] + 2.0 * h0 / 3.0 * m_boundary.startAcceleration[j] +
               h0 / 3.0 * m_m[j][1];
    }
    const double hl = m_h[m_n - 1];
    return -m_boundary.endVelocity[j] + 2.0 * hl / 3.0 * m_boundary.endAcceleration[j] +
           hl / 3.0 * m_m[j][m_n - 1];
}

bool SplineSystem::factorize(std::size_t a, std::size_t b)
{
    const std::size_t r = b - a - 1;
    m_dl.assign(r > 1 ? r - 1 : 1, 0.0);
    m_du.assign(r > 1 ? r - 1 : 1, 0.0);
    m_du2.assign(r > 2 ? r - 2 : 1, 0.0);
    m_d.assign(r, 0.0);
    m_ipiv.assign(r, 0);
    auto affine = [&](std::size_t k) { return isVirtual(k) && a < k && k < b; };
    auto beta = [&](std::size_t k) {
        if (!affine(k))
            return 0.0;
        const double hk = k == 1 ? m_h[0] : m_h[m_n - 1];
        return hk * hk / 6.0;
    };
    for (std::size_t i = a + 1; i < b; ++i) {
        const std::size_t row = i - a - 1;
        const double hp = m_h[i - 1], hi = m_h[i];
        // eq. (13) multiplied by (h_{i-1} + h_i), with q_k = alpha + beta M_k substituted.
        const double cPrev = -6.0 / hp, cSelf = 6.0 / hi + 6.0 / hp, cNext = -6.0 / hi;
        m_d[row] = 2.0 * (hp + hi) + cSelf * beta(i);
        if (i - 1 > a)
            m_dl[row - 1] = hp + cPrev * beta(i - 1);
        if (i + 1 < b)
            m_du[row] = hi + cNext * beta(i + 1);
    }
    const auto info = LAPACKE_dgttrf(static_cast<lapack_int>(r), m_dl.data(), m_d.data(),
                                     m_du.data(), m_du2.data(), m_ipiv.data());
    m_factorA = a;
    m_factorB = b;
    return info == 0;
}

bool SplineSystem::solve(std::size_t a, std::size_t b)
{
    for (std::size_t i = a; i < b; ++i) {
        if (!(m_h[i] > 0.0) || !std::isfinite(m_h[i]))
            return false;
    }
    if (b < a + 2)
        return true;
    if (!factorize(a, b))
        return false;
    const std::size_t r = b - a - 1;
    auto affine = [&](std::size_t k) { return isVirtual(k) && a < k && k < b; };
    std::vector<double> rhs(r * kCylinders);
    for (int j = 0; j < kCylinders; ++j) {
        for (std::size_t i = a + 1; i < b; ++i) {
            const double hp = m_h[i - 1], hi = m_h[i];
            const double c[3] = {-6.0 / hp, 6.0 / hi + 6.0 / hp, -6.0 / hi};
            double value = 0.0;
            for (int t = 0; t < 3; ++t) {
                const std::size_t k = i - 1 + static_cast<std::size_t>(t);
                double alpha = m_q[j][k], beta = 0.0;
                if (affine(k))
                    virtualRule(j, k, alpha, beta);
                value -= c[t] * alpha;
            }
            if (i - 1 == a)
                value -= hp * m_m[j][a];
            if (i + 1 == b)
                value -= hi * m_m[j][b];
            rhs[static_cast<std::size_t>(j) * r + (i - a - 1)] = value;
        }
    }
    const auto info = LAPACKE_dgttrs(LAPACK_COL_MAJOR, 'N', static_cast<lapack_int>(r), kCylinders,
                                     m_dl.data(), m_d.data(), m_du.data(), m_du2.data(),
                                     m_ipiv.data(), rhs.data(), static_cast<lapack_int>(r));
    if (info != 0)
        return false;
    for (int j = 0; j < kCylinders; ++j) {
        for (std::size_t i = a + 1; i < b; ++i) {
            const double mi = rhs[static_cast<std::size_t>(j) * r + (i - a - 1)];
            if (!std::isfinite(mi))
                return false;
            m_m[j][i] = mi;
        }
        for (std::size_t k : {std::size_t{1}, m_n - 1}) {
            if (affine(k)) {
                double alpha = 0.0, beta = 0.0;
                virtualRule(j, k, alpha, beta);
                m_q[j][k] = alpha + beta * m_m[j][k];
            }
        }
    }
    return true;
}

void SplineSystem::sensitivities(std::size_t a, std::size_t b,
                                 const std::vector<Direction> &directions, Sensitivity &out)
{
    const std::size_t span = b - a + 1;
    const std::size_t nd = directions.size();
    out.dq.resize(nd);
    out.dm.resize(nd);
    for (std::size_t d = 0; d < nd; ++d) {
        for (int j = 0; j < kCylinders; ++j) {
            out.dq[d][j].assign(span, 0.0);
            out.dm[d][j].assign(span, 0.0);
        }
    }
    if (b < a + 2 || nd == 0)
        return;
    const std::size_t r = b - a - 1;
    auto affine = [&](std::size_t k) { return isVirtual(k) && a < k && k < b; };
    // Right-hand sides: -(dr/dh . direction) at fixed M, per direction and cylinder.
    std::vector<double> rhs(r * kCylinders * nd, 0.0);
    auto addRow = [&](std::size_t d, int j, std::size_t i, double value) {
        if (i > a && i < b)
            rhs[(d * kCylinders + static_cast<std::size_t>(j)) * r + (i - a - 1)] -= value;
    };
    for (std::size_t d = 0; d < nd; ++d) {
        for (const auto &[p, coef] : directions[d]) {
            if (p < a || p >= b)
                continue; // outside the region: held fixed
            const double hp = m_h[p];
            for (int j = 0; j < kCylinders; ++j) {
                const auto &q = m_q[j];
                const auto &m = m_m[j];
                // Row i = p, where h_p is h_i: d/dh_i [2 h_i M_i + h_i M_{i+1} - 6 dq/h_i].
                addRow(d, j, p,
                       coef * (2.0 * m[p] + m[p + 1] + 6.0 * (q[p + 1] - q[p]) / (hp * hp)));
                // Row i = p+1, where h_p is h_{i-1}.
                addRow(d, j, p + 1,
                       coef * (m[p] + 2.0 * m[p + 1] - 6.0 * (q[p + 1] - q[p]) / (hp * hp)));
                // Through the virtual positions of eq. (9), which hang on h_0 and h_{n-1}.
                for (std::size_t k : {std::size_t{1}, m_n - 1}) {
                    const bool owns = (k == 1 && p == 0) || (k == m_n - 1 && p == m_n - 1);
                    if (!owns || !affine(k))
                        continue;
                    const double dqk = coef * virtualRuleDerivative(j, k);
                    // q_k enters rows k-1 (as q_{i+1}), k (as q_i) and k+1 (as q_{i-1}).
                    if (k >= 1)
                        addRow(d, j, k - 1, -6.0 / m_h[k - 1] * dqk);
                    addRow(d, j, k, (6.0 / m_h[k] + 6.0 / m_h[k - 1]) * dqk);
                    addRow(d, j, k + 1, -6.0 / m_h[k] * dqk);
                }
            }
        }
    }
    // The factors are those of the last solve() on this region.
    if (m_factorA != a || m_factorB != b)
        factorize(a, b);
    LAPACKE_dgttrs(LAPACK_COL_MAJOR, 'N', static_cast<lapack_int>(r),
                   static_cast<lapack_int>(kCylinders * nd), m_dl.data(), m_d.data(), m_du.data(),
                   m_du2.data(), m_ipiv.data(), rhs.data(), static_cast<lapack_int>(r));
    for (std::size_t d = 0; d < nd; ++d) {
        for (int j = 0; j < kCylinders; ++j) {
            const double *col = &rhs[(d * kCylinders + static_cast<std::size_t>(j)) * r];
            for (std::size_t i = a + 1; i < b; ++i)
                out.dm[d][j][i - a] = col[i - a - 1];
            for (std::size_t k : {std::size_t{1}, m_n - 1}) {
                if (!affine(k))
                    continue;
                const std::size_t owner = k == 1 ? 0 : m_n - 1;
                double along = 0.0;
                for (const auto &[p, coef] : directions[d])
                    if (p == owner)
                        along += coef;
                const double hk = m_h[owner];
                out.dq[d][j][k - a] =
                    along * virtualRuleDerivative(j, k) + hk * hk / 6.0 * out.dm[d][j][k - a];
            }
        }
    }
}

double velocityAtStart(const PieceState &p, double d[5])
{
    // eq. (18), first line
    const double dq = p.q1 - p.q0;
    d[0] = -1.0 / p.h;
    d[1] = 1.0 / p.h;
    d[2] = -p.h / 3.0;
    d[3] = -p.h / 6.0;
    d[4] = -dq / (p.h * p.h) - (2.0 * p.m0 + p.m1) / 6.0;
    return dq / p.h - p.h * (2.0 * p.m0 + p.m1) / 6.0;
}

double velocityAtEnd(const PieceState &p, double d[5])
{
    // eq. (18), second line
    const double dq = p.q1 - p.q0;
    d[0] = -1.0 / p.h;
    d[1] = 1.0 / p.h;
    d[2] = p.h / 6.0;
    d[3] = p.h / 3.0;
    d[4] = -dq / (p.h * p.h) + (p.m0 + 2.0 * p.m1) / 6.0;
    return dq / p.h + p.h * (p.m0 + 2.0 * p.m1) / 6.0;
}

double velocityExtremum(const PieceState &p, double d[5])
{
    const double v0 = velocityAtStart(p, d);
    if (!(p.m0 * p.m1 < 0.0))
        return v0;
    // eq. (17)-(18): v* = v(t_i) - M_i^2 h / (2 (M_{i+1} - M_i)), written with D = M_{i+1} - M_i.
    const double D = p.m1 - p.m0;
    const double m0sq = p.m0 * p.m0;
    d[2] += -p.h * (2.0 * p.m0 * D + m0sq) / (2.0 * D * D);
    d[3] += p.h * m0sq / (2.0 * D * D);
    d[4] += -m0sq / (2.0 * D);
    return v0 - m0sq * p.h / (2.0 * D);
}

double jerkTerm(const PieceState &p, double d[5])
{
    const double D = p.m1 - p.m0;
    d[0] = 0.0;
    d[1] = 0.0;
    d[2] = -2.0 * D / p.h;
    d[3] = 2.0 * D / p.h;
    d[4] = -D * D / (p.h * p.h);
    return D * D / p.h;
}

} // namespace bs::planner::detail
