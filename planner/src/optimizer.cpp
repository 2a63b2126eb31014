#include "optimizer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace bs::planner::detail {

namespace {

//! Constraints with g below this at the start (|value| under half its limit) are left out of the
//! SQP subproblem; every constraint is re-checked afterwards and the run repeated with the ones
//! that came close, so leaving them out never lets a violation through (screening, not dropping).
constexpr double kScreenBelow = -0.75;
//! Positions sit mostly in the middle half of the stroke, so only those in its outer 10 % are
//! screened in: g = (distance from the middle / half the stroke)^2 - 1 > 0.9^2 - 1.
constexpr double kScreenPositionBelow = -0.19;

double screenThreshold(const LimitConstraint &c)
{
    return c.kind == LimitConstraint::Position ? kScreenPositionBelow : kScreenBelow;
}
constexpr double kConstraintTol = 1e-8;
constexpr int kScreenRounds = 4;

class Runner
{
public:
    Runner(SplineSystem &system, const Subproblem &problem, const Hooks &hooks)
        : m_sys(system)
        , m_p(problem)
        , m_hooks(hooks)
        , m_nv(problem.columns.size())
    {
        m_scale.resize(m_nv);
        for (std::size_t v = 0; v < m_nv; ++v)
            m_scale[v] = std::max(std::abs(problem.x0[v]), 1e-6);
        for (const auto &col : problem.columns)
            for (const auto &[p, c] : col)
                m_touched.push_back(p);
        std::sort(m_touched.begin(), m_touched.end());
        m_touched.erase(std::unique(m_touched.begin(), m_touched.end()), m_touched.end());
        m_all = limitConstraints(problem.first, problem.last, system.pieceCount());
        m_pieceVariable.assign(system.pieceCount(), m_nv);
        for (std::size_t v = 0; v < m_nv; ++v)
            for (const auto &[p, c] : problem.columns[v])
                m_pieceVariable[p] = v;
    }

    //! The variable that sets the piece of c (of knot c.index's first piece for an
    //! acceleration), or m_nv for a piece no variable sets.
    std::size_t variableOf(const LimitConstraint &c) const
    {
        const std::size_t p =
            c.kind == LimitConstraint::Acceleration && c.index > 0 ? c.index - 1 : c.index;
        return p < m_pieceVariable.size() ? m_pieceVariable[p] : m_nv;
    }

    std::vector<double> toScaled(const std::vector<double> &x) const
    {
        std::vector<double> y(m_nv);
        for (std::size_t v = 0; v < m_nv; ++v)
            y[v] = x[v] / m_scale[v];
        return y;
    }
    std::vector<double> fromScaled(const std::vector<double> &y) const
    {
        std::vector<double> x(m_nv);
        for (std::size_t v = 0; v < m_nv; ++v)
            x[v] = y[v] * m_scale[v];
        return x;
    }

    //! Sets the intervals from x and re-solves the region; false if the system is singular.
    bool apply(const double *x)
    {
        auto &h = m_sys.h();
        for (std::size_t p : m_touched)
            h[p] = 0.0;
        for (std::size_t v = 0; v < m_nv; ++v)
            for (const auto &[p, c] : m_p.columns[v])
                h[p] += c * x[v];
        return m_sys.solve(m_p.first, m_p.last);
    }

    void setScreened(const std::vector<double> &x)
    {
        m_screened.clear();
        m_isScreened.assign(m_all.size(), 0);
        if (!apply(x.data()))
            return;
        double d[5];
        std::vector<std::pair<double, std::size_t>> near; // (g, index in m_all)
        for (std::size_t i = 0; i < m_all.size(); ++i) {
            const double g = limitValue(m_sys, m_all[i], m_p.limits, kLimitMargin, d);
            if (g > screenThreshold(m_all[i]))
                near.push_back({g, i});
        }
        if (m_p.screenPerVariable > 0) {
            // The nearest few of each kind per variable, nearest first.
            std::sort(near.begin(), near.end(), [](auto &l, auto &r) { return l.first > r.first; });
            std::vector<std::size_t> taken(3 * (m_nv + 1), 0);
            std::size_t kept = 0;
            for (const auto &entry : near) {
                const LimitConstraint &c = m_all[entry.second];
                std::size_t &count = taken[3 * variableOf(c) + static_cast<std::size_t>(c.kind)];
                if (count < m_p.screenPerVariable) {
                    ++count;
                    near[kept++] = entry;
                }
            }
            near.resize(kept);
            std::sort(near.begin(), near.end(),
                      [](auto &l, auto &r) { return l.second < r.second; });
        }
        for (const auto &[g, i] : near) {
            m_screened.push_back(m_all[i]);
            m_isScreened[i] = 1;
        }
        m_cacheValid = false;
    }

    //! Adds the constraints that are near or past their limit at x (only those past it, when the
    //! subproblem screens a few per variable); true if one added was past it.
    bool extendScreened(const std::vector<double> &x)
    {
        if (!apply(x.data()))
            return false;
        bool added = false, violated = false;
        double d[5];
        for (std::size_t i = 0; i < m_all.size(); ++i) {
            const double g = limitValue(m_sys, m_all[i], m_p.limits, kLimitMargin, d);
            if (g <= (m_p.screenPerVariable > 0 ? kConstraintTol : screenThreshold(m_all[i])))
                continue;
            if (!m_isScreened[i]) {
                m_screened.push_back(m_all[i]);
                m_isScreened[i] = 1;
                added = true;
                violated = violated || g > kConstraintTol;
            }
        }
        m_cacheValid = false;
        return added && violated;
    }

    std::size_t screenedCount() const { return m_screened.size(); }
    std::size_t upperCount() const { return m_p.upperBounds.size() + m_p.lowerBounds.size(); }

    void evaluate(const double *y, bool withGradient)
    {
        if (m_cacheValid && (m_cacheHasGradient || !withGradient) &&
            std::memcmp(y, m_cacheY.data(), m_nv * sizeof(double)) == 0)
            return;
        m_cacheY.assign(y, y + m_nv);
        m_cacheValid = true;
        m_cacheHasGradient = withGradient;
        std::vector<double> x(m_nv);
        for (std::size_t v = 0; v < m_nv; ++v)
            x[v] = y[v] * m_scale[v];
        const std::size_t ns = m_screened.size();
        m_g.assign(ns + upperCount(), 0.0);
        m_eq.assign(m_p.equalities.size(), 0.0);
        m_df.assign(m_nv, 0.0);
        m_dg.assign(m_g.size() * m_nv, 0.0);
        m_deq.assign(m_eq.size() * m_nv, 0.0);
        ++m_evaluations;
        const bool ok =
            detail::evaluate(m_sys, m_p, m_screened, x.data(), withGradient, m_eval, m_sens);
        if (!ok) {
            // A singular system (never seen for positive intervals): steer the solver away.
            m_f = 1e10;
            std::fill(m_g.begin(), m_g.end(), 1.0);
            return;
        }
        const double f = m_eval.objective;
        if (m_f0 <= 0.0)
            m_f0 = f > 0.0 ? f : 1.0;
        m_f = f;
        if (withGradient)
            m_df = m_eval.gradient;
        double worst = 0.0;
        for (std::size_t c = 0; c < ns; ++c) {
            const double g = m_eval.values[c];
            m_g[c] = g;
            worst = std::max(worst, std::sqrt(std::max(g + 1.0, 0.0)) - 1.0);
            if (withGradient)
                for (std::size_t v = 0; v < m_nv; ++v)
                    m_dg[c * m_nv + v] = m_eval.jacobian[c * m_nv + v] * m_scale[v];
        }
        auto linear = [&](const LinearConstraint &lc, double &value, double *grad) {
            double s = 0.0;
            for (const auto &[v, coef] : lc.terms) {
                s += coef * x[v];
                if (grad)
                    grad[v] = coef * m_scale[v] / lc.bound;
            }
            value = s / lc.bound - 1.0;
        };
        for (std::size_t u = 0; u < m_p.upperBounds.size(); ++u) {
            linear(m_p.upperBounds[u], m_g[ns + u],
                   withGradient ? &m_dg[(ns + u) * m_nv] : nullptr);
            worst = std::max(worst, m_g[ns + u]);
        }
        // sum >= bound as 1 - sum / bound <= 0.
        for (std::size_t l = 0; l < m_p.lowerBounds.size(); ++l) {
            const std::size_t row = ns + m_p.upperBounds.size() + l;
            double *grad = withGradient ? &m_dg[row * m_nv] : nullptr;
            linear(m_p.lowerBounds[l], m_g[row], grad);
            m_g[row] = -m_g[row];
            if (grad)
                for (std::size_t v = 0; v < m_nv; ++v)
                    grad[v] = -grad[v];
            worst = std::max(worst, m_g[row]);
        }
        double eqWorst = 0.0;
        for (std::size_t e = 0; e < m_eq.size(); ++e) {
            linear(m_p.equalities[e], m_eq[e], withGradient ? &m_deq[e * m_nv] : nullptr);
            eqWorst = std::max(eqWorst, std::abs(m_eq[e]));
        }
        worst = std::max(worst, eqWorst);
        if (worst <= 1e-7 && (!m_haveBest || f < m_bestObjective)) {
            m_haveBest = true;
            m_bestObjective = f;
            m_best = x;
        }
        m_worst = worst;
        if (m_hooks.onEvaluation)
            m_hooks.onEvaluation(f, worst);
    }

    static double objective(unsigned n, const double *y, double *grad, void *data)
    {
        auto *self = static_cast<Runner *>(data);
        if (self->m_hooks.cancel && self->m_hooks.cancel->load(std::memory_order_relaxed)) {
            self->m_cancelled = true;
            self->m_opt->force_stop();
        }
        self->evaluate(y, grad != nullptr);
        if (grad) {
            for (unsigned v = 0; v < n; ++v)
                grad[v] = self->m_df[v] * self->m_scale[v] / self->m_f0;
        }
        return self->m_f / self->m_f0;
    }

    static void inequalities(unsigned m, double *result, unsigned n, const double *y, double *grad,
                             void *data)
    {
        auto *self = static_cast<Runner *>(data);
        self->evaluate(y, grad != nullptr);
        std::copy(self->m_g.begin(), self->m_g.begin() + m, result);
        if (grad)
            std::copy(self->m_dg.begin(), self->m_dg.begin() + std::size_t{m} * n, grad);
    }

    static void equalitiesFn(unsigned m, double *result, unsigned n, const double *y, double *grad,
                             void *data)
    {
        auto *self = static_cast<Runner *>(data);
        self->evaluate(y, grad != nullptr);
        std::copy(self->m_eq.begin(), self->m_eq.begin() + m, result);
        if (grad)
            std::copy(self->m_deq.begin(), self->m_deq.begin() + std::size_t{m} * n, grad);
    }

    nlopt::opt *m_opt = nullptr;
    bool m_cancelled = false;
    int m_evaluations = 0;
    bool m_haveBest = false;
    double m_bestObjective = std::numeric_limits<double>::infinity();
    std::vector<double> m_best;
    double m_f0 = 0.0;

private:
    SplineSystem &m_sys;
    const Subproblem &m_p;
    const Hooks &m_hooks;
    std::size_t m_nv;
    std::vector<double> m_scale;
    std::vector<std::size_t> m_touched;
    std::vector<LimitConstraint> m_all, m_screened;
    std::vector<char> m_isScreened;           // per entry of m_all
    std::vector<std::size_t> m_pieceVariable; // per piece of the region: its variable, or m_nv
    SplineSystem::Sensitivity m_sens;
    Evaluation m_eval;
    bool m_cacheValid = false, m_cacheHasGradient = false;
    std::vector<double> m_cacheY;
    double m_f = 0.0, m_worst = 0.0;
    std::vector<double> m_df, m_g, m_dg, m_eq, m_deq;
};

} // namespace

bool evaluate(SplineSystem &system, const Subproblem &p,
              const std::vector<LimitConstraint> &constraints, const double *x, bool withGradient,
              Evaluation &out, SplineSystem::Sensitivity &sens)
{
    const std::size_t nv = p.columns.size();
    auto &h = system.h();
    for (const auto &col : p.columns)
        for (const auto &[piece, c] : col)
            h[piece] = 0.0;
    for (std::size_t v = 0; v < nv; ++v)
        for (const auto &[piece, c] : p.columns[v])
            h[piece] += c * x[v];
    out.ok = system.solve(p.first, p.last);
    out.gradient.assign(nv, 0.0);
    out.values.assign(constraints.size(), 1.0);
    out.jacobian.assign(constraints.size() * nv, 0.0);
    if (!out.ok)
        return false;
    if (withGradient)
        system.sensitivities(p.first, p.last, p.columns, sens);
    // Which variables reach each piece (through the accelerations: the pieces between their
    // knots [from, to], whose derivatives are zero at both ends), and which set its interval
    // directly (their column's entries).
    const std::size_t pieces = p.last - p.first;
    auto &reachStart = out.reachStart, &reach = out.reach, &termStart = out.termStart;
    auto &fill = out.fill;
    auto &terms = out.terms;
    if (withGradient) {
        // Buckets per piece of the region: `visit(v, add)` calls add(piece, entry) for each
        // entry of variable v; start[i]..start[i + 1] index piece i's entries in `items`.
        auto bucket = [&](auto &start, auto &items, auto visit) {
            start.assign(pieces + 1, 0);
            for (std::size_t v = 0; v < nv; ++v)
                visit(v, [&](std::size_t piece, const auto &) { ++start[piece - p.first + 1]; });
            for (std::size_t i = 0; i < pieces; ++i)
                start[i + 1] += start[i];
            items.resize(start.back());
            fill.assign(start.begin(), start.end() - 1);
            for (std::size_t v = 0; v < nv; ++v)
                visit(v, [&](std::size_t piece, const auto &entry) {
                    items[fill[piece - p.first]++] = entry;
                });
        };
        bucket(reachStart, reach, [&](std::size_t v, auto add) {
            for (std::size_t i = std::max(p.first, sens.from[v]); i < std::min(p.last, sens.to[v]);
                 ++i)
                add(i, v);
        });
        bucket(termStart, terms, [&](std::size_t v, auto add) {
            for (const auto &[piece, c] : p.columns[v])
                if (piece >= p.first && piece < p.last)
                    add(piece, std::pair<std::size_t, double>{v, c});
        });
    }
    // Chain rule for a piece-local function with partials d over (q0, q1, m0, m1, h): adds
    // weight * d(function)/dx_v to out[v] for every variable v.
    auto chain = [&](int j, std::size_t piece, const double d[5], double weight, double *outRow) {
        const std::size_t i = piece - p.first;
        for (std::size_t r = reachStart[i]; r < reachStart[i + 1]; ++r) {
            const std::size_t v = reach[r];
            // The piece lies within the variable's knots: its derivatives are stored for both ends.
            const std::size_t k = piece - sens.from[v];
            const double *dq = sens.dq[v][j].data() + k, *dm = sens.dm[v][j].data() + k;
            outRow[v] += weight * (d[0] * dq[0] + d[1] * dq[1] + d[2] * dm[0] + d[3] * dm[1]);
        }
        for (std::size_t t = termStart[i]; t < termStart[i + 1]; ++t)
            outRow[terms[t].first] += weight * d[4] * terms[t].second;
    };
    // Objective: timeWeight * sum h + jerkWeight * J (eq. (15), (20)).
    double f = 0.0, d[5];
    for (std::size_t i = p.first; i < p.last; ++i) {
        f += p.timeWeight * h[i];
        for (int j = 0; j < kCylinders; ++j) {
            f += p.jerkWeight * jerkTerm(system.piece(j, i), d);
            if (withGradient)
                chain(j, i, d, p.jerkWeight, out.gradient.data());
        }
    }
    if (withGradient && p.timeWeight != 0.0)
        for (std::size_t v = 0; v < nv; ++v)
            for (const auto &[piece, c] : p.columns[v])
                out.gradient[v] += p.timeWeight * c;
    out.objective = f;
    // Limit constraints, eq. (16)-(19), normalised.
    for (std::size_t c = 0; c < constraints.size(); ++c) {
        const auto &lc = constraints[c];
        out.values[c] = limitValue(system, lc, p.limits, kLimitMargin, d);
        if (!withGradient)
            continue;
        double *row = &out.jacobian[c * nv];
        if (lc.kind == LimitConstraint::Acceleration) {
            // M at knot k: every variable that reaches piece k reaches the knot.
            const std::size_t i = std::min(lc.index, p.last - 1) - p.first;
            for (std::size_t r = reachStart[i]; r < reachStart[i + 1]; ++r)
                row[reach[r]] =
                    d[2] * sens.dm[reach[r]][lc.cylinder][lc.index - sens.from[reach[r]]];
        } else {
            chain(lc.cylinder, lc.index, d, 1.0, row);
        }
    }
    return true;
}

double positionValue(const PieceState &p, const Limits &limits, double margin, double d[5])
{
    // The stroke as a band around its middle; the constraint is ((Q - mid) / half)^2 - 1 <= 0.
    const double mid = 0.5 * (limits.strokeMax + limits.strokeMin);
    const double half = 0.5 * (limits.strokeMax - limits.strokeMin) * (1.0 - margin);
    // Candidates: the piece ends, and the zeros of v(s) = c + 2 b s + 3 a s^2 inside it, where
    // the gradient is the partial derivative at fixed s (envelope theorem: v(s*) = 0).
    const double h = p.h;
    const double a = (p.m1 - p.m0) / (6.0 * h), b = p.m0 / 2.0;
    const double c = (p.q1 - p.q0) / h - h * (2.0 * p.m0 + p.m1) / 6.0;
    double bestQ = p.q0;
    double grad[5] = {1.0, 0.0, 0.0, 0.0, 0.0};
    auto consider = [&](double q, const double g[5]) {
        if (std::abs(q - mid) > std::abs(bestQ - mid)) {
            bestQ = q;
            std::copy(g, g + 5, grad);
        }
    };
    const double atEnd[5] = {0.0, 1.0, 0.0, 0.0, 0.0};
    consider(p.q1, atEnd);
    double roots[2];
    int count = 0;
    const double A = 3.0 * a, B = 2.0 * b, C = c;
    if (std::abs(A) > 1e-300) {
        const double disc = B * B - 4.0 * A * C;
        if (disc >= 0.0) {
            const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
            roots[count++] = q / A;
            if (q != 0.0)
                roots[count++] = C / q;
        }
    } else if (std::abs(B) > 1e-300) {
        roots[count++] = -C / B;
    }
    for (int r = 0; r < count; ++r) {
        const double s = roots[r];
        if (!(s > 0.0 && s < h))
            continue;
        const double q = ((a * s + b) * s + c) * s + p.q0;
        const double s2 = s * s, s3 = s2 * s;
        // dQ/dz at fixed s for Q = a s^3 + b s^2 + c s + q0, with a, b, c of eq. (12).
        const double g[5] = {
            1.0 - s / h,
            s / h,
            -s3 / (6.0 * h) + s2 / 2.0 - s * h / 3.0,
            s3 / (6.0 * h) - s * h / 6.0,
            -s3 * (p.m1 - p.m0) / (6.0 * h * h) +
                s * (-(p.q1 - p.q0) / (h * h) - (2.0 * p.m0 + p.m1) / 6.0),
        };
        consider(q, g);
    }
    const double u = (bestQ - mid) / half;
    for (int t = 0; t < 5; ++t)
        d[t] = 2.0 * u / half * grad[t];
    return u * u - 1.0;
}

double positionBound(const PieceState &p, const Limits &limits, double margin)
{
    const double mid = 0.5 * (limits.strokeMax + limits.strokeMin);
    const double half = 0.5 * (limits.strokeMax - limits.strokeMin) * (1.0 - margin);
    const double reach = std::max(std::abs(p.q0 - mid), std::abs(p.q1 - mid)) +
                         0.125 * p.h * p.h * std::max(std::abs(p.m0), std::abs(p.m1));
    const double u = reach / half;
    return u * u - 1.0;
}

std::vector<LimitConstraint> limitConstraints(std::size_t first, std::size_t last, std::size_t n)
{
    std::vector<LimitConstraint> list;
    for (int j = 0; j < kCylinders; ++j) {
        for (std::size_t k = std::max<std::size_t>(first + 1, 1); k < last && k < n; ++k)
            list.push_back({LimitConstraint::Acceleration, j, k});
        for (std::size_t i = first; i < last; ++i) {
            list.push_back({LimitConstraint::Velocity, j, i});
            list.push_back({LimitConstraint::Position, j, i});
        }
    }
    return list;
}

double limitValue(const SplineSystem &system, const LimitConstraint &c, const Limits &limits,
                  double margin, double d[5])
{
    if (c.kind == LimitConstraint::Acceleration) {
        const double ac = limits.acceleration[c.cylinder] * (1.0 - margin);
        const double m = system.m(c.cylinder, c.index);
        d[0] = d[1] = d[3] = d[4] = 0.0;
        d[2] = 2.0 * m / (ac * ac);
        return m * m / (ac * ac) - 1.0; // eq. (19)
    }
    if (c.kind == LimitConstraint::Position)
        return positionValue(system.piece(c.cylinder, c.index), limits, margin, d);
    // eq. (18): the largest |v| on the piece is at an end or at the interior extremum.
    const double vc = limits.velocity[c.cylinder] * (1.0 - margin);
    const PieceState p = system.piece(c.cylinder, c.index);
    double ds[5], de[5], dx[5];
    const double vs = velocityAtStart(p, ds);
    const double ve = velocityAtEnd(p, de);
    double best = vs;
    const double *bd = ds;
    if (std::abs(ve) > std::abs(best)) {
        best = ve;
        bd = de;
    }
    if (p.m0 * p.m1 < 0.0) {
        const double vx = velocityExtremum(p, dx);
        if (std::abs(vx) > std::abs(best)) {
            best = vx;
            bd = dx;
        }
    }
    for (int t = 0; t < 5; ++t)
        d[t] = 2.0 * best / (vc * vc) * bd[t];
    return best * best / (vc * vc) - 1.0;
}

Outcome optimize(SplineSystem &system, const Subproblem &problem, const Hooks &hooks,
                 nlopt::algorithm algorithm, int maxEvaluations, double tolerance)
{
    Outcome out;
    Runner runner(system, problem, hooks);
    const std::size_t nv = problem.columns.size();
    std::vector<double> start = problem.x0;
    if (problem.equalities.size() > nv) {
        // More anchors than variables: nothing is left to choose (NLopt refuses the problem).
        out.x = start;
        out.failure = "more equality constraints than variables";
        runner.apply(out.x.data());
        return out;
    }
    runner.setScreened(start);
    for (int round = 0; round < kScreenRounds; ++round) {
        const bool auglag = algorithm == nlopt::LD_AUGLAG || algorithm == nlopt::AUGLAG_EQ;
        nlopt::opt opt(algorithm, static_cast<unsigned>(nv));
        nlopt::opt local(nlopt::LD_LBFGS, static_cast<unsigned>(nv));
        runner.m_opt = &opt;
        std::vector<double> lo(nv), hi(nv);
        for (std::size_t v = 0; v < nv; ++v) {
            const double s = std::max(std::abs(problem.x0[v]), 1e-6);
            lo[v] = problem.lower[v] / s;
            hi[v] = problem.upper[v] / s;
        }
        opt.set_lower_bounds(lo);
        opt.set_upper_bounds(hi);
        opt.set_min_objective(&Runner::objective, &runner);
        const unsigned ni = static_cast<unsigned>(runner.screenedCount() + runner.upperCount());
        if (ni > 0)
            opt.add_inequality_mconstraint(&Runner::inequalities, &runner,
                                           std::vector<double>(ni, kConstraintTol));
        if (!problem.equalities.empty())
            opt.add_equality_mconstraint(
                &Runner::equalitiesFn, &runner,
                std::vector<double>(problem.equalities.size(), kConstraintTol));
        opt.set_xtol_rel(tolerance);
        opt.set_ftol_rel(tolerance);
        opt.set_maxeval(maxEvaluations);
        if (auglag) {
            local.set_xtol_rel(tolerance);
            local.set_ftol_rel(tolerance);
            local.set_maxeval(maxEvaluations);
            opt.set_local_optimizer(local);
        }
        std::vector<double> y = runner.toScaled(start);
        for (std::size_t v = 0; v < nv; ++v)
            y[v] = std::clamp(y[v], lo[v], hi[v]);
        double fy = 0.0;
        try {
            out.code = opt.optimize(y, fy);
        } catch (const nlopt::forced_stop &) {
            out.code = nlopt::FORCED_STOP;
        } catch (const nlopt::roundoff_limited &) {
            out.code = nlopt::ROUNDOFF_LIMITED;
            out.failure = "roundoff limited";
        } catch (const std::exception &e) {
            out.code = nlopt::FAILURE;
            out.failure = e.what();
        }
        out.x = runner.fromScaled(y);
        if (runner.m_cancelled) {
            out.cancelled = true;
            break;
        }
        // Anything left out of the subproblem that came close? Then run again with it.
        const std::vector<double> &from = runner.m_haveBest ? runner.m_best : out.x;
        if (!runner.extendScreened(out.x))
            break;
        start = from;
    }
    out.evaluations = runner.m_evaluations;
    out.haveBest = runner.m_haveBest;
    out.best = runner.m_best;
    out.bestObjective = runner.m_bestObjective;
    runner.apply(out.x.data());
    return out;
}

} // namespace bs::planner::detail
