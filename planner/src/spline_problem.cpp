#include "spline_problem.h"

#include <lapacke.h>

#include <cmath>
#include <numeric>

namespace bs::planner::detail {

SplineSystem::SplineSystem(const std::vector<CylinderValues> &viaPoints, const Boundary &boundary)
    : SplineSystem(viaPoints, boundary, KnotLayout(viaPoints.size(), {}))
{}

SplineSystem::SplineSystem(const std::vector<CylinderValues> &viaPoints, const Boundary &boundary,
                           const KnotLayout &layout)
    : m_layout(layout)
    , m_n(layout.pieceCount())
    , m_virtualOf(layout.knotCount(), -1)
    , m_h(layout.knotIntervals(std::vector<double>(viaPoints.size() - 1, 1.0)))
{
    for (std::size_t v = 0; v < layout.virtuals().size(); ++v)
        m_virtualOf[layout.virtuals()[v].knot] = static_cast<int>(v);
    for (std::size_t m = 0; m < layout.moves().size(); ++m)
        m_moveBoundary.push_back(layout.moveBoundary(m, boundary));
    const auto &via = layout.viaOfKnot();
    for (int j = 0; j < kCylinders; ++j) {
        m_q[j].assign(m_n + 1, 0.0);
        m_m[j].assign(m_n + 1, 0.0); // a rest knot has M = 0
        for (std::size_t k = 0; k <= m_n; ++k)
            if (via[k] >= 0)
                m_q[j][k] = viaPoints[static_cast<std::size_t>(via[k])][j];
        for (std::size_t m = 0; m < layout.moves().size(); ++m) {
            const auto &move = layout.moves()[m];
            m_m[j][move.firstKnot] = m_moveBoundary[m].startAcceleration[j]; // eq. (10)
            m_m[j][move.lastKnot] = m_moveBoundary[m].endAcceleration[j];
        }
    }
}

void SplineSystem::virtualRule(int j, std::size_t k, double &alpha, double &beta) const
{
    // eq. (9), at the start or the end of the move the virtual knot belongs to.
    const KnotLayout::Virtual &r = virtualAt(k);
    const Boundary &b = m_moveBoundary[r.move];
    const double h = m_h[r.owner];
    if (r.atStart)
        alpha = m_q[j][r.anchor] + h * b.startVelocity[j] + h * h / 3.0 * b.startAcceleration[j];
    else
        alpha = m_q[j][r.anchor] - h * b.endVelocity[j] + h * h / 3.0 * b.endAcceleration[j];
    beta = h * h / 6.0;
}

double SplineSystem::virtualRuleDerivative(int j, std::size_t k) const
{
    const KnotLayout::Virtual &r = virtualAt(k);
    const Boundary &b = m_moveBoundary[r.move];
    const double h = m_h[r.owner];
    if (r.atStart)
        return b.startVelocity[j] + 2.0 * h / 3.0 * b.startAcceleration[j] + h / 3.0 * m_m[j][k];
    return -b.endVelocity[j] + 2.0 * h / 3.0 * b.endAcceleration[j] + h / 3.0 * m_m[j][k];
}

bool SplineSystem::factorize(std::size_t a, std::size_t b, Factors &f) const
{
    const std::size_t r = b - a - 1;
    f.dl.assign(r > 1 ? r - 1 : 1, 0.0);
    f.du.assign(r > 1 ? r - 1 : 1, 0.0);
    f.du2.assign(r > 2 ? r - 2 : 1, 0.0);
    f.d.assign(r, 0.0);
    f.ipiv.assign(r, 0);
    auto affine = [&](std::size_t k) { return isVirtual(k) && a < k && k < b; };
    auto beta = [&](std::size_t k) {
        if (!affine(k))
            return 0.0;
        const double hk = m_h[virtualAt(k).owner];
        return hk * hk / 6.0;
    };
    for (std::size_t i = a + 1; i < b; ++i) {
        const std::size_t row = i - a - 1;
        if (isFixed(i)) {
            f.d[row] = 1.0; // M_i = its given value, coupled to nothing
            continue;
        }
        const double hp = m_h[i - 1], hi = m_h[i];
        // eq. (13) multiplied by (h_{i-1} + h_i), with q_k = alpha + beta M_k substituted.
        const double cPrev = -6.0 / hp, cSelf = 6.0 / hi + 6.0 / hp, cNext = -6.0 / hi;
        f.d[row] = 2.0 * (hp + hi) + cSelf * beta(i);
        if (i - 1 > a && !isFixed(i - 1))
            f.dl[row - 1] = hp + cPrev * beta(i - 1);
        if (i + 1 < b && !isFixed(i + 1))
            f.du[row] = hi + cNext * beta(i + 1);
    }
    // The _work entry points: LAPACKE's own NaN scans of every argument cost 2-3 % of a long
    // plan, and every h is checked finite above and every M after the solve.
    return LAPACKE_dgttrf_work(static_cast<lapack_int>(r), f.dl.data(), f.d.data(), f.du.data(),
                               f.du2.data(), f.ipiv.data()) == 0;
}

bool SplineSystem::factorize(std::size_t a, std::size_t b)
{
    m_factorA = a;
    m_factorB = b;
    return factorize(a, b, m_factors);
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
    // A knot whose M is known: the region's ends and the ends of every move.
    auto held = [&](std::size_t k) { return k == a || k == b || isFixed(k); };
    std::vector<double> rhs(r * kCylinders);
    for (int j = 0; j < kCylinders; ++j) {
        for (std::size_t i = a + 1; i < b; ++i) {
            double &value = rhs[static_cast<std::size_t>(j) * r + (i - a - 1)];
            if (isFixed(i)) {
                value = m_m[j][i];
                continue;
            }
            const double hp = m_h[i - 1], hi = m_h[i];
            const double c[3] = {-6.0 / hp, 6.0 / hi + 6.0 / hp, -6.0 / hi};
            value = 0.0;
            for (int t = 0; t < 3; ++t) {
                const std::size_t k = i - 1 + static_cast<std::size_t>(t);
                double alpha = m_q[j][k], beta = 0.0;
                if (affine(k))
                    virtualRule(j, k, alpha, beta);
                value -= c[t] * alpha;
            }
            if (held(i - 1))
                value -= hp * m_m[j][i - 1];
            if (held(i + 1))
                value -= hi * m_m[j][i + 1];
        }
    }
    const auto info = LAPACKE_dgttrs_work(
        LAPACK_COL_MAJOR, 'N', static_cast<lapack_int>(r), kCylinders, m_factors.dl.data(),
        m_factors.d.data(), m_factors.du.data(), m_factors.du2.data(), m_factors.ipiv.data(),
        rhs.data(), static_cast<lapack_int>(r));
    if (info != 0)
        return false;
    for (int j = 0; j < kCylinders; ++j) {
        for (std::size_t i = a + 1; i < b; ++i) {
            if (isFixed(i))
                continue;
            const double mi = rhs[static_cast<std::size_t>(j) * r + (i - a - 1)];
            if (!std::isfinite(mi))
                return false;
            m_m[j][i] = mi;
        }
        for (const auto &v : m_layout.virtuals()) {
            if (affine(v.knot)) {
                double alpha = 0.0, beta = 0.0;
                virtualRule(j, v.knot, alpha, beta);
                m_q[j][v.knot] = alpha + beta * m_m[j][v.knot];
            }
        }
    }
    return true;
}

void SplineSystem::sensitivities(std::size_t a, std::size_t b,
                                 const std::vector<Direction> &directions, Sensitivity &out)
{
    const std::size_t nd = directions.size();
    out.from.assign(nd, a);
    out.to.assign(nd, a);
    out.dq.resize(nd);
    out.dm.resize(nd);
    // Each direction's own knots: its pieces inside the region and kReach knots on each side,
    // widened past a virtual knot (whose position hangs on its neighbour's interval) so that
    // the knots held at their ends are ordinary ones.
    std::vector<std::size_t> whole;
    for (std::size_t d = 0; d < nd; ++d) {
        std::size_t lo = b, hi = a;
        for (const auto &[p, coef] : directions[d])
            if (p >= a && p < b) {
                lo = std::min(lo, p);
                hi = std::max(hi, p + 1);
            }
        if (lo >= hi || b < a + 2) {
            for (int j = 0; j < kCylinders; ++j) {
                out.dq[d][j].assign(1, 0.0);
                out.dm[d][j].assign(1, 0.0);
            }
            continue; // nothing of the region moves
        }
        std::size_t from = lo > a + kReach ? lo - kReach : a;
        std::size_t to = std::min(b, hi + kReach);
        while (from > a && isVirtual(from))
            --from;
        while (to < b && isVirtual(to))
            ++to;
        out.from[d] = from;
        out.to[d] = to;
        if (from == a && to == b) {
            whole.push_back(d);
            continue;
        }
        if (factorize(from, to, m_localFactors))
            solveSensitivities(from, to, m_localFactors, directions, {d}, out);
    }
    if (!whole.empty()) {
        // The factors are those of the last solve() on this region.
        if (m_factorA != a || m_factorB != b)
            factorize(a, b);
        solveSensitivities(a, b, m_factors, directions, whole, out);
    }
}

void SplineSystem::solveSensitivities(std::size_t a, std::size_t b, const Factors &f,
                                      const std::vector<Direction> &directions,
                                      const std::vector<std::size_t> &which, Sensitivity &out)
{
    const std::size_t span = b - a + 1;
    const std::size_t nd = which.size();
    for (std::size_t d : which) {
        for (int j = 0; j < kCylinders; ++j) {
            out.dq[d][j].assign(span, 0.0);
            out.dm[d][j].assign(span, 0.0);
        }
    }
    if (b < a + 2 || nd == 0)
        return;
    const std::size_t r = b - a - 1;
    auto affine = [&](std::size_t k) { return isVirtual(k) && a < k && k < b; };
    // Right-hand sides: -(dr/dh . direction) at fixed M, per direction and cylinder. The rows of
    // fixed knots (M_k = value) do not depend on h.
    auto &rhs = m_rhs;
    rhs.assign(r * kCylinders * nd, 0.0);
    for (std::size_t d = 0; d < nd; ++d)
        for (int j = 0; j < kCylinders; ++j)
            residualDerivative(a, b, directions[which[d]], j, [&](std::size_t i, double value) {
                rhs[(d * kCylinders + static_cast<std::size_t>(j)) * r + (i - a - 1)] += value;
            });
    LAPACKE_dgttrs_work(LAPACK_COL_MAJOR, 'N', static_cast<lapack_int>(r),
                        static_cast<lapack_int>(kCylinders * nd), f.dl.data(), f.d.data(),
                        f.du.data(), f.du2.data(), f.ipiv.data(), rhs.data(),
                        static_cast<lapack_int>(r));
    for (std::size_t d = 0; d < nd; ++d) {
        const std::size_t dir = which[d];
        for (int j = 0; j < kCylinders; ++j) {
            const double *col = &rhs[(d * kCylinders + static_cast<std::size_t>(j)) * r];
            for (std::size_t i = a + 1; i < b; ++i)
                out.dm[dir][j][i - a] = col[i - a - 1];
            for (std::size_t i = a + 1; i < b; ++i) {
                if (!affine(i))
                    continue;
                double along = 0.0;
                for (const auto &[p, coef] : directions[dir])
                    if (p == virtualAt(i).owner)
                        along += coef;
                const double hk = m_h[virtualAt(i).owner];
                out.dq[dir][j][i - a] =
                    along * virtualRuleDerivative(j, i) + hk * hk / 6.0 * out.dm[dir][j][i - a];
            }
        }
    }
}

template <class Add>
void SplineSystem::residualDerivative(std::size_t a, std::size_t b, const Direction &direction,
                                      int j, Add add) const
{
    auto affine = [&](std::size_t k) { return isVirtual(k) && a < k && k < b; };
    auto addRow = [&](std::size_t i, double value) {
        if (i > a && i < b && !isFixed(i))
            add(i, -value);
    };
    const auto &q = m_q[j];
    const auto &m = m_m[j];
    for (const auto &[p, coef] : direction) {
        if (p < a || p >= b)
            continue; // outside the region: held fixed
        const double hp = m_h[p];
        // Row i = p, where h_p is h_i: d/dh_i [2 h_i M_i + h_i M_{i+1} - 6 dq/h_i].
        addRow(p, coef * (2.0 * m[p] + m[p + 1] + 6.0 * (q[p + 1] - q[p]) / (hp * hp)));
        // Row i = p+1, where h_p is h_{i-1}.
        addRow(p + 1, coef * (m[p] + 2.0 * m[p + 1] - 6.0 * (q[p + 1] - q[p]) / (hp * hp)));
        // Through the virtual positions of eq. (9), which hang on their owner pieces.
        for (const std::size_t k : {p, p + 1}) {
            if (!affine(k) || virtualAt(k).owner != p)
                continue;
            const double dqk = coef * virtualRuleDerivative(j, k);
            // q_k enters rows k-1 (as q_{i+1}), k (as q_i) and k+1 (as q_{i-1}).
            addRow(k - 1, -6.0 / m_h[k - 1] * dqk);
            addRow(k, (6.0 / m_h[k] + 6.0 / m_h[k - 1]) * dqk);
            addRow(k + 1, -6.0 / m_h[k] * dqk);
        }
    }
}

bool SplineSystem::adjointGradient(const Partials &f, const std::vector<Direction> &columns,
                                   std::vector<double> &gradient)
{
    const std::size_t a = 0, b = m_n;
    gradient.assign(columns.size(), 0.0);
    if (b < a + 2)
        return false;
    if (m_factorA != a || m_factorB != b)
        if (!factorize(a, b))
            return false;
    const std::size_t r = b - a - 1;
    auto affine = [&](std::size_t k) { return isVirtual(k) && a < k && k < b; };
    // The adjoint of eq. (13): A^T lambda = df/dM, where a virtual knot's position
    // q_k = alpha + beta M_k (eq. (9)) carries df/dq_k into M_k. Then
    // df/dx = df/dx at fixed M + lambda . (-dr/dh . column), the right-hand sides of
    // sensitivities() dotted with lambda instead of solved for.
    auto &lambda = m_rhs;
    lambda.assign(r * kCylinders, 0.0);
    for (int j = 0; j < kCylinders; ++j)
        for (std::size_t i = a + 1; i < b; ++i) {
            if (isFixed(i))
                continue;
            double g = f.m[j][i];
            if (affine(i)) {
                const double hk = m_h[virtualAt(i).owner];
                g += hk * hk / 6.0 * f.q[j][i];
            }
            lambda[static_cast<std::size_t>(j) * r + (i - a - 1)] = g;
        }
    if (LAPACKE_dgttrs_work(LAPACK_COL_MAJOR, 'T', static_cast<lapack_int>(r), kCylinders,
                            m_factors.dl.data(), m_factors.d.data(), m_factors.du.data(),
                            m_factors.du2.data(), m_factors.ipiv.data(), lambda.data(),
                            static_cast<lapack_int>(r)) != 0)
        return false;
    for (std::size_t v = 0; v < columns.size(); ++v) {
        double g = 0.0;
        for (const auto &[p, coef] : columns[v]) {
            g += coef * f.h[p];
            // A virtual position moves with its owner's interval at fixed M.
            for (int j = 0; j < kCylinders; ++j)
                for (const std::size_t k : {p, p + 1})
                    if (affine(k) && virtualAt(k).owner == p)
                        g += coef * virtualRuleDerivative(j, k) * f.q[j][k];
        }
        for (int j = 0; j < kCylinders; ++j) {
            const double *l = &lambda[static_cast<std::size_t>(j) * r];
            residualDerivative(a, b, columns[v], j,
                               [&](std::size_t i, double value) { g += l[i - a - 1] * value; });
        }
        gradient[v] = g;
    }
    return std::isfinite(std::accumulate(gradient.begin(), gradient.end(), 0.0));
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
