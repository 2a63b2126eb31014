// Newton's method on the whole problem for long scripts: the reduced Hessian of eq. (15) in the
// intervals is banded in effect and every limit is local to a piece, so a step costs O(n)
// (section 4, for many via points; docs/planner.md). The limits that the optimum without them
// breaks are held by an augmented Lagrangian.
#include "solver.h"

#include <lapacke.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace bs::planner::detail {

namespace {

//! Half-bandwidth of the Hessian kept while limits are held (and of its storage). Its entries fall
//! by about 2 - sqrt(3) = 0.27 per knot (the decay of the inverse of eq. (13)), so those left out
//! are below 0.27^9 = 8e-6 of the diagonal: they slow Newton's convergence to that linear rate,
//! never its answer, which is where the exact gradient vanishes.
constexpr std::size_t kBand = 8;
//! The half-bandwidth of the Hessians made by differences while no limit is held: 7 gradients
//! each instead of 17. Far from the optimum, where most Hessians are made, the entries left out
//! matter less than how far the quadratic model is off anyway; near it they slow the stale
//! steps' linear convergence (the decrement falls by about 0.4 a step, against about 0.14 with
//! the full band), which costs a few gradients. Over the runs measured (1000 to 5000 via points,
//! six scripts each, both policies) the gradients halved. A band of 2 took a little fewer but is
//! next to a cliff: with a band of 1, half of those runs did not converge. The terms of the
//! augmented Lagrangian need the full band (gaussNewton() adds theirs over it): their curvature
//! is concentrated on one piece, and with a band of 3 or 5 its inner problems converged slowly
//! or not at all.
constexpr std::size_t kObjectiveBand = 3;
//! After this many of them in one run, the full band: a script whose stale steps contract just
//! above kContraction with the narrow band would otherwise make one every step until
//! kMaxHessians (measured runs made 4 to 8).
constexpr int kMaxNarrowHessians = 12;
//! The barrier's (the shortest time's) half-bandwidth: near a limit its term's curvature,
//! 1 / g^2, is many orders of magnitude above its neighbours', and reaches that much further
//! before 0.27 per knot makes it small (band 8 converged linearly there, at 0.9 a step).
constexpr std::size_t kBarrierBand = 12;
//! New Hessians, and steps, of one (inner) problem before it counts as unfinished.
constexpr int kMaxHessians = 40;
constexpr int kMaxSteps = 200;
//! Finite-difference step for the Hessian, relative to each variable: about the square root of
//! the gradient's relative rounding (1e-14), which balances rounding against truncation.
constexpr double kStep = 1e-7;
//! The augmented Lagrangian's aim inside each limit it holds (relative, as kLimitMargin), what
//! it accepts of a limit past that aim, its first penalty (relative to the objective) and its
//! outer iterations.
constexpr double kAim = kLimitMargin;
constexpr double kAimTolerance = 0.5 * kLimitMargin;
constexpr double kRho = 10.0;
//! How far the penalty may grow before a limit still broken means no plan keeps them.
constexpr double kRhoGrowth = 1e4;
constexpr int kMaxOuter = 30;
//! How near its limit (in the normalised value g) a limit is held from the start of a run from
//! a plan that keeps every limit.
constexpr double kNearLimit = 0.05;
//! Newton's decrement, relative to the objective, at which a problem counts as solved.
constexpr double kTolerance = 1e-12;
//! An inner problem of the augmented Lagrangian that runs out of Hessians or steps with its
//! decrement (at its last Hessian by differences) below this has stalled at its terms' kinks rather
//! than stopped short: where hundreds of limits bind, some term switches at nearly every step, each
//! step needs a new Hessian, and the decrement hovers at 1e-11 to 1e-10. The outer iterations may
//! settle on it (below). Before, such runs never settled: 30 outer iterations and then the windows,
//! 168 000 gradients for a 5000-point script at 0.45 s per interval, against 6400 now.
constexpr double kStalled = 1e-9;
//! How little the augmented Lagrangian's value may move over an inner problem for the outer
//! iterations to settle, relative: a stalled inner problem still creeps on by about 5e-10 of
//! the objective. Both are three orders below the 1e-6 the plans are asked to be within.
constexpr double kSettled = 1e-9;
//! How far above the shortest time the barrier's last point may be, relative: m / t.
constexpr double kBarrierGap = 5e-4;
//! The barrier's first t, times m / T: its first centre lies about 1 / 10 of T from the shortest
//! time, near the start (at t = m / T it lies far beyond, and the way there and back cost 30 %
//! more).
constexpr double kBarrierStart = 10.0;
//! At most this many held limits for a Gauss-Newton Hessian (each costs an adjoint solve).
constexpr std::size_t kGaussNewtonTerms = 32;
//! A stale Hessian is kept while each step shrinks the decrement at least this much.
constexpr double kContraction = 0.5;
//! The secant pairs kept on top of the banded factors (limited-memory BFGS), and the decrement,
//! relative to the value minimised, below which steps give them: nearer the optimum the model is
//! close to quadratic, and pairs from farther out describe curvature the iterate has left.
//! Not in the augmented Lagrangian's inner problems: their terms switch on and off from one
//! step to the next, and pairs across such a kink mislead (on scripts where hundreds of limits
//! bind they took up to 50 % more gradients). The shortest time's barrier, smooth, takes them. Over
//! 32 scripts each of 1000 and 5000 via points under both policies the pairs took the gradients
//! down by 9-14 %; with 2 or 6 pairs, or from 1e-2 or 1e-4, within a few percent of that.
constexpr std::size_t kSecantPairs = 4;
constexpr double kSecantBelow = 1e-3;

} // namespace

std::optional<Candidate> Planner::solveNewton(PolicyKind kind, double total, std::vector<double> x,
                                              bool &settled, NewtonRun run,
                                              std::vector<double> *shortest)
{
    const bool fromFeasible = run == NewtonRun::FromFeasible;
    const bool barrier = run == NewtonRun::ShortestTime;
    settled = false;
    const std::size_t nv = x.size();
    const double wT = weightOfTime(kind), wJ = weightOfJerk(kind);
    const double hMin = minimumInterval(total);
    std::vector<double> lower(nv);
    for (std::size_t v = 0; v < nv; ++v)
        lower[v] = m_base.lowerBound(v, hMin);
    // The stretches' times (the total time, the pins) as equalities A x = b.
    detail::Subproblem sp;
    if (!barrier) // the shortest time has no anchors (scaling applies only without pins)
        addStretches(sp, 0, nv, x, [](std::size_t v) { return v; });
    const std::size_t ns = sp.equalities.size();

    // The worst limit of the current iterate (measured once a step): for the progress reports,
    // the best feasible iterate and a probe's answer.
    double worst = 0.0;
    bool probeAnswered = false; // a probe's iterate kept every limit
    double objective = 0.0;     // of the last evaluation, without the penalties
    // The best iterate that kept every limit (kLimitMargin inside), for a run that does not
    // converge.
    std::vector<double> bestFeasible;
    double bestObjective = std::numeric_limits<double>::infinity();
    // The limits the augmented Lagrangian holds, with their multipliers, and its penalty.
    struct Term
    {
        LimitConstraint c;
        double lambda = 0.0;
    };
    std::vector<Term> terms;
    // Which terms are active (g_k + lambda_k / rho > 0) at the last point evaluated, and at x.
    std::vector<char> activeNow, activeAtX;
    double rho = 1.0;
    // The shortest-time problem's barrier parameter t (rho holds it too, so that a new t means
    // a new Hessian), and every limit with its logarithmic barrier.
    double barrierT = 0.0;
    const auto all = limitConstraints(0, m_n, m_n);
    SplineSystem::Partials f;
    for (int j = 0; j < kCylinders; ++j) {
        f.q[j].resize(m_n + 1);
        f.m[j].resize(m_n + 1);
    }
    f.h.resize(m_n);
    // Adds coef times a limit's partials d (over q0, q1, m0, m1, h of its piece) to f.
    auto addPartials = [&](const LimitConstraint &c, double coef, const double d[5]) {
        const int j = c.cylinder;
        const std::size_t i = c.index;
        if (c.kind == LimitConstraint::Acceleration) {
            f.m[j][i] += coef * d[2];
            return;
        }
        f.q[j][i] += coef * d[0];
        f.q[j][i + 1] += coef * d[1];
        f.m[j][i] += coef * d[2];
        f.m[j][i + 1] += coef * d[3];
        f.h[i] += coef * d[4];
    };
    // The objective timeWeight * sum h + jerkWeight * J (eq. (15), (20)) at xv, and its gradient.
    auto evaluate = [&](const std::vector<double> &xv, std::vector<double> &gradient,
                        double &value) {
        if (isCancelled())
            return false;
        m_sys.h() = m_base.intervals(xv, m_n);
        if (!m_sys.solveAll())
            return false;
        for (int j = 0; j < kCylinders; ++j) {
            std::fill(f.q[j].begin(), f.q[j].end(), 0.0);
            std::fill(f.m[j].begin(), f.m[j].end(), 0.0);
        }
        objective = 0.0;
        double d[5];
        if (barrier) {
            // min T subject to every limit, by t T - sum_k log(-g_k) (Boyd and Vandenberghe,
            // Convex Optimization, 11.2): defined only where every limit is kept kAim inside.
            for (std::size_t i = 0; i < m_n; ++i) {
                objective += m_sys.h()[i];
                f.h[i] = barrierT;
            }
            value = barrierT * objective;
            for (const LimitConstraint &c : all) {
                const double gk = limitValue(m_sys, c, m_in.limits, kAim, d);
                if (!(gk < 0.0))
                    return false;
                value -= std::log(-gk);
                addPartials(c, -1.0 / gk, d);
            }
        } else {
            for (std::size_t i = 0; i < m_n; ++i) {
                objective += wT * m_sys.h()[i];
                f.h[i] = wT;
                for (int j = 0; j < kCylinders; ++j) {
                    objective += wJ * jerkTerm(m_sys.piece(j, i), d);
                    f.q[j][i] += wJ * d[0];
                    f.q[j][i + 1] += wJ * d[1];
                    f.m[j][i] += wJ * d[2];
                    f.m[j][i + 1] += wJ * d[3];
                    f.h[i] += wJ * d[4];
                }
            }
            value = objective;
        }
        // The augmented Lagrangian's terms (rho / 2) (max(0, g_k + lambda_k / rho)^2 -
        // (lambda_k / rho)^2) for the limits it holds (none in the first solve): Powell, Hestenes
        // and Rockafellar's form, whose value at a solution is the objective's (lambda_k g_k = 0
        // there) whatever rho, so that the outer iterations can compare values across a new rho.
        activeNow.assign(terms.size(), 0);
        for (std::size_t k = 0; k < terms.size(); ++k) {
            const Term &t = terms[k];
            const double gk = limitValue(m_sys, t.c, m_in.limits, kAim, d);
            const double shift = t.lambda / rho, sk = gk + shift;
            value -= 0.5 * rho * shift * shift;
            if (!(sk > 0.0))
                continue;
            activeNow[k] = 1;
            value += 0.5 * rho * sk * sk;
            addPartials(t.c, rho * sk, d);
        }
        if (!m_sys.adjointGradient(f, m_base.columns, gradient) || !std::isfinite(value))
            return false;
        hooks().onEvaluation(value, worst);
        return true;
    };

    const std::size_t band = std::min(barrier ? kBarrierBand : kBand, nv - 1);
    const std::size_t ldab = band + 1;
    std::size_t kd = band;        // the half-bandwidth of hess
    std::size_t factorsKd = band; // and of its factors
    int narrowHessians = 0;       // made with kObjectiveBand
    std::vector<double> g(nv), gp(nv), xp(nv), hess(ldab * nv), d(nv), w(nv * ns);
    std::vector<double> trial(nv), gt(nv);
    std::vector<double> factors, schur;
    // Secant pairs (s, y) of the steps taken since the factors were made (newest last), with
    // 1 / s.y.
    struct SecantPair
    {
        std::vector<double> s, y;
        double rho = 0.0;
    };
    std::vector<SecantPair> pairs;
    auto solveH = [&](double *rhs, std::size_t columns) {
        return LAPACKE_dpbtrs_work(LAPACK_COL_MAJOR, 'L', static_cast<lapack_int>(nv),
                                   static_cast<lapack_int>(factorsKd),
                                   static_cast<lapack_int>(columns), factors.data(),
                                   static_cast<lapack_int>(ldab), rhs,
                                   static_cast<lapack_int>(nv)) == 0;
    };
    auto measureWorst = [&] {
        worst = -1.0;
        for (std::size_t i = 0; i < m_n; ++i)
            worst = std::max(worst, pieceWorst(i));
    };
    double value = 0.0;
    // Keeps the iterate x (just evaluated and measured) if it is the best one yet that keeps
    // every limit; true when that answers a probe.
    auto noteIterate = [&] {
        if (worst <= -kLimitMargin && objective < bestObjective) {
            bestObjective = objective;
            bestFeasible = x;
        }
        if (m_probing && !barrier && worst <= -kLimitMargin)
            probeAnswered = true;
        return probeAnswered;
    };
    // The Hessian's Cholesky factors and, for the stretches, W = H^-1 A^T and the Cholesky factors
    // of S = A W, kept from one iteration to the next (and from one inner problem of the
    // augmented Lagrangian to the next while its penalty and terms stay and no term they hold as
    // active is off: new multipliers may switch one off, and factors with its rho grad g grad g^T
    // would make the decrement much too small along grad g, so that a first step could claim
    // convergence): a stale Hessian costs one gradient a step instead of 2 kd + 2 (Shamanskii's
    // modification of Newton's method).
    bool haveFactors = false;
    double factorsRho = 0.0;
    std::size_t factorsTerms = 0;
    std::vector<char> factorsActive;
    std::vector<double> hessObjective; // the last Hessian made without terms held
    // The factors of hess.
    auto factorize = [&]() -> bool {
        double diagonal = 0.0;
        for (std::size_t v = 0; v < nv; ++v)
            diagonal = std::max(diagonal, std::abs(hess[v * ldab]));
        // (2) Its Cholesky factors, shifted by a multiple of the identity until they exist.
        double shift = 0.0;
        bool factored = false;
        for (int attempt = 0; attempt < 16 && !factored; ++attempt) {
            factors = hess;
            for (std::size_t v = 0; v < nv; ++v)
                factors[v * ldab] += shift;
            factored = LAPACKE_dpbtrf_work(LAPACK_COL_MAJOR, 'L', static_cast<lapack_int>(nv),
                                           static_cast<lapack_int>(kd), factors.data(),
                                           static_cast<lapack_int>(ldab)) == 0;
            shift = shift == 0.0 ? 1e-10 * diagonal : 10.0 * shift;
        }
        if (!factored)
            return false;
        factorsKd = kd;
        // (3) For the stretches: W = H^-1 A^T and the factors of S = A W (one row per stretch).
        if (ns > 0) {
            std::fill(w.begin(), w.end(), 0.0);
            for (std::size_t k = 0; k < ns; ++k)
                for (const auto &[v, coef] : sp.equalities[k].terms)
                    w[k * nv + v] = coef;
            if (!solveH(w.data(), ns))
                return false;
            schur.assign(ns * ns, 0.0);
            for (std::size_t k = 0; k < ns; ++k)
                for (const auto &[v, coef] : sp.equalities[k].terms)
                    for (std::size_t l = 0; l < ns; ++l)
                        schur[l * ns + k] += coef * w[l * nv + v];
            if (LAPACKE_dpotrf(LAPACK_COL_MAJOR, 'L', static_cast<lapack_int>(ns), schur.data(),
                               static_cast<lapack_int>(ns)) != 0)
                return false;
        }
        haveFactors = true;
        pairs.clear();
        factorsRho = rho;
        factorsTerms = terms.size();
        factorsActive = activeAtX;
        return true;
    };
    // Computes the banded Hessian at x (whose gradient is g) and its factors.
    auto refresh = [&]() -> bool {
        haveFactors = false;
        const bool narrow = terms.empty() && !barrier && narrowHessians < kMaxNarrowHessians;
        narrowHessians += narrow ? 1 : 0;
        kd = narrow ? std::min(kObjectiveBand, band) : band;
        const std::size_t groups = 2 * kd + 1;
        // (1) The banded Hessian by differences of the gradient, 2 kd + 1 gradients at once
        // (Curtis, Powell and Reid): variables that far apart do not share a row of the band.
        std::fill(hess.begin(), hess.end(), 0.0);
        std::vector<double> full(nv * groups, 0.0); // H(u, v) for |u - v| <= kd, by (u, v-u)
        for (std::size_t c = 0; c < std::min(groups, nv); ++c) {
            // Forwards, or where that leaves the barrier's domain (a limit reached), backwards.
            bool evaluated = false;
            for (const double sign : {1.0, -1.0}) {
                xp = x;
                for (std::size_t v = c; v < nv; v += groups)
                    xp[v] += sign * kStep * std::max(std::abs(x[v]), hMin);
                double vp = 0.0;
                if ((evaluated = evaluate(xp, gp, vp)) || !barrier || m_cancelled)
                    break;
            }
            if (!evaluated)
                return false;
            for (std::size_t v = c; v < nv; v += groups) {
                const double step = xp[v] - x[v];
                const std::size_t u0 = v >= kd ? v - kd : 0, u1 = std::min(nv, v + kd + 1);
                for (std::size_t u = u0; u < u1; ++u)
                    full[u * groups + (v + kd - u)] = (gp[u] - g[u]) / step;
            }
        }
        // Symmetrised into LAPACK's lower band storage: AB(1 + u - v, v) = H(u, v), u >= v.
        for (std::size_t v = 0; v < nv; ++v)
            for (std::size_t u = v; u < std::min(nv, v + kd + 1); ++u)
                hess[v * ldab + (u - v)] =
                    0.5 * (full[u * groups + (v + kd - u)] + full[v * groups + (u + kd - v)]);
        if (terms.empty() && !barrier)
            hessObjective = hess; // the objective's own, for gaussNewton()
        return factorize();
    };
    // A Hessian without differences for a problem whose held limits are few: the objective's
    // last one plus, for each term of the augmented Lagrangian that is active, rho grad g grad g^T
    // (Gauss-Newton; the term's rho s_k times the curvature of g_k is left out), each grad g_k by
    // one adjoint solve. It stands in for the first new Hessian of an inner problem; when its
    // steps do not contract, the next one is made by differences.
    auto gaussNewton = [&]() -> bool {
        if (barrier || hessObjective.empty() || terms.empty() || terms.size() > kGaussNewtonTerms)
            return false;
        m_sys.h() = m_base.intervals(x, m_n);
        if (!m_sys.solveAll())
            return false;
        hess = hessObjective;
        kd = band;
        double dk[5];
        for (const Term &t : terms) {
            const double gk = limitValue(m_sys, t.c, m_in.limits, kAim, dk);
            if (!(gk + t.lambda / rho > 0.0))
                continue;
            for (int j = 0; j < kCylinders; ++j) {
                std::fill(f.q[j].begin(), f.q[j].end(), 0.0);
                std::fill(f.m[j].begin(), f.m[j].end(), 0.0);
            }
            std::fill(f.h.begin(), f.h.end(), 0.0);
            addPartials(t.c, 1.0, dk);
            if (!m_sys.adjointGradient(f, m_base.columns, gp))
                return false;
            for (std::size_t v = 0; v < nv; ++v)
                for (std::size_t u = v; u < std::min(nv, v + band + 1); ++u)
                    hess[v * ldab + (u - v)] += rho * gp[u] * gp[v];
        }
        return factorize();
    };
    // b - A x for one stretch's equality.
    auto residual = [&](const LinearConstraint &eq) {
        double ax = 0.0;
        for (const auto &[v, coef] : eq.terms)
            ax += coef * x[v];
        return eq.bound - ax;
    };
    // The stretches' residual correction: v -= W S^-1 (A v - r), r = b - A x (with v = H^-1 rhs,
    // the step that keeps the equalities; with r = 0, the projection P = H^-1 - W S^-1 W^T).
    auto project = [&](std::vector<double> &v, bool withResidual) -> bool {
        if (ns == 0)
            return true;
        std::vector<double> y(ns, 0.0);
        for (std::size_t k = 0; k < ns; ++k) {
            const auto &eq = sp.equalities[k];
            double av = 0.0;
            for (const auto &[u, coef] : eq.terms)
                av += coef * v[u];
            y[k] = av - (withResidual ? residual(eq) : 0.0);
        }
        if (LAPACKE_dpotrs(LAPACK_COL_MAJOR, 'L', static_cast<lapack_int>(ns), 1, schur.data(),
                           static_cast<lapack_int>(ns), y.data(), static_cast<lapack_int>(ns)) != 0)
            return false;
        for (std::size_t k = 0; k < ns; ++k)
            for (std::size_t u = 0; u < nv; ++u)
                v[u] -= w[k * nv + u] * y[k];
        return true;
    };
    // Whether x keeps the stretches' equalities to rounding (1e-12 of each budget).
    auto onStretches = [&] {
        for (const auto &eq : sp.equalities)
            if (std::abs(residual(eq)) > 1e-12 * std::max(std::abs(eq.bound), 1.0))
                return false;
        return true;
    };
    // The step d at x: H d + A^T y = -g with A d = b - A x, by the Schur complement, with H^-1
    // corrected by the secant pairs of the steps since H was made (the limited-memory BFGS update
    // of H^-1 by the two-loop recursion, Nocedal and Wright, Numerical Optimization, algorithm
    // 7.4, with the banded factors' projected inverse as its start).
    std::vector<double> alphas;
    auto direction = [&]() -> bool {
        const std::size_t np = pairs.size();
        d = g;
        alphas.assign(np, 0.0);
        for (std::size_t i = np; i-- > 0;) {
            const SecantPair &p = pairs[i];
            alphas[i] = p.rho * std::inner_product(p.s.begin(), p.s.end(), d.begin(), 0.0);
            for (std::size_t v = 0; v < nv; ++v)
                d[v] -= alphas[i] * p.y[v];
        }
        if (!solveH(d.data(), 1) || (np > 0 && !project(d, false)))
            return false;
        for (std::size_t i = 0; i < np; ++i) {
            const SecantPair &p = pairs[i];
            const double beta = p.rho * std::inner_product(p.y.begin(), p.y.end(), d.begin(), 0.0);
            for (std::size_t v = 0; v < nv; ++v)
                d[v] += (alphas[i] - beta) * p.s[v];
        }
        for (double &dv : d)
            dv = -dv;
        return project(d, true);
    };
    // The share of the run's stage each minimize() reports, about 12 steps for the whole. (A run
    // without the barrier: the first solve half of it, each inner problem of the augmented
    // Lagrangian half of what is left, so that the bar moves on through a long one.)
    double shareFrom = 0.0, shareTo = 1.0;
    // Newton's method from x on the current objective.
    enum class NewtonOutcome
    {
        Converged,
        Stalled, //!< out of Hessians or steps with the decrement below kStalled
        Unfinished,
        Failed
    };
    // Whether a term the factors hold as active is inactive at x. (One that became active only
    // makes the decrement too large, which costs steps and the contraction test catches.)
    auto switchedOff = [&] {
        for (std::size_t k = 0; k < factorsActive.size() && k < activeAtX.size(); ++k)
            if (factorsActive[k] && !activeAtX[k])
                return true;
        return false;
    };
    // Newton's decrement at the last Hessian by differences of minimize(), relative to the
    // objective, and what running out of Hessians or steps with it means.
    double endDecrement = 0.0;
    auto outOfBudget = [&] {
        return endDecrement <= kStalled ? NewtonOutcome::Stalled : NewtonOutcome::Unfinished;
    };
    auto minimize = [&]() -> NewtonOutcome {
        endDecrement = std::numeric_limits<double>::infinity();
        pairs.clear();
        if (!evaluate(x, g, value))
            return NewtonOutcome::Failed;
        activeAtX = activeNow;
        measureWorst();
        if (noteIterate())
            return NewtonOutcome::Converged;
        // The decrement of the last step taken: a stale Hessian is kept while each step shrinks it
        // by kContraction, a rate at which one gradient a step beats a new Hessian.
        double lastDecrement = std::numeric_limits<double>::infinity();
        bool forceFresh = false;
        int it = 0;
        for (int hessians = 0; it < kMaxSteps;) {
            m_sweepShare = shareFrom + (shareTo - shareFrom) * std::min(1.0, (it + 1.0) / 12.0);
            const bool stale = haveFactors && !forceFresh && factorsRho == rho &&
                               factorsTerms == terms.size() && !switchedOff();
            bool model = false;
            if (!stale) {
                if (++hessians > kMaxHessians)
                    return outOfBudget();
                // The first of an inner problem by Gauss-Newton where that applies.
                model = hessians == 1 && !forceFresh && gaussNewton();
                if (!model && !refresh())
                    return NewtonOutcome::Failed;
            }
            if (!direction())
                return NewtonOutcome::Failed;
            // (4) A line search that keeps every interval at least hMin (never reaching it: a
            // bound that would be reached is one this method does not handle) and the objective
            // falling.
            double alpha = 1.0;
            for (std::size_t v = 0; v < nv; ++v)
                if (d[v] < 0.0)
                    alpha = std::min(alpha, 0.5 * (x[v] - lower[v]) / -d[v]);
            // Newton's decrement -g.d / 2 estimates how far the objective is above the optimum
            // (Boyd and Vandenberghe, Convex Optimization, 9.5.1): done when that is kTolerance
            // of it. With a stale Hessian H~ it is g.H~^-1 g / 2 (with the secant pairs, g.Hk g / 2
            // for their corrected inverse Hk), an estimate within the spread of the eigenvalues
            // of H~^-1 H.
            const double slope = std::inner_product(g.begin(), g.end(), d.begin(), 0.0);
            const double decrement = -0.5 * slope;
            if (!stale && !model) // (Gauss-Newton leaves the terms' own curvature out)
                endDecrement = decrement / std::abs(value);
            if (stale &&
                !(decrement <= kContraction * lastDecrement && slope < 0.0 && alpha > 0.0)) {
                forceFresh = true; // the stale Hessian no longer contracts: a new one, same x
                continue;
            }
            forceFresh = false;
            if (!(alpha > 0.0))
                break; // an interval at its smallest already: a bound this method does not hold
            if (decrement <= kTolerance * std::abs(value))
                return NewtonOutcome::Converged;
            bool stepped = false;
            double trialValue = 0.0;
            const double firstAlpha = alpha;
            for (int halving = 0; halving < 40; ++halving, alpha *= 0.5) {
                for (std::size_t v = 0; v < nv; ++v)
                    trial[v] = x[v] + alpha * d[v];
                if (!evaluate(trial, gt, trialValue)) {
                    if (m_cancelled)
                        return NewtonOutcome::Failed;
                    continue;
                }
                if (trialValue <= value + 1e-4 * alpha * slope) {
                    stepped = true;
                    break;
                }
            }
            if (!stepped) {
                if (!stale)
                    break;
                forceFresh = true; // the stale Hessian's step failed: a new one, same x
                continue;
            }
            ++it;
            // A step the stale Hessian had to shorten: its model is off, a new one next step.
            forceFresh = stale && alpha < firstAlpha;
            lastDecrement = decrement;
            // (A pair needs a step within the equalities, A s = 0: x keeps them up to rounding.)
            if (terms.empty() && decrement <= kSecantBelow * std::abs(value) && onStretches()) {
                std::vector<double> sv(nv), yv(nv);
                for (std::size_t v = 0; v < nv; ++v) {
                    sv[v] = trial[v] - x[v];
                    yv[v] = gt[v] - g[v];
                }
                const double sy = std::inner_product(sv.begin(), sv.end(), yv.begin(), 0.0);
                const double ss = std::inner_product(sv.begin(), sv.end(), sv.begin(), 0.0);
                const double yy = std::inner_product(yv.begin(), yv.end(), yv.begin(), 0.0);
                if (sy > 1e-10 * std::sqrt(ss * yy)) { // curvature above rounding
                    if (pairs.size() == kSecantPairs)
                        pairs.erase(pairs.begin());
                    pairs.push_back({std::move(sv), std::move(yv), 1.0 / sy});
                }
            }
            x = trial;
            g = gt;
            value = trialValue;
            activeAtX = activeNow; // (the trial was the last point evaluated)
            measureWorst();        // of the trial, the last spline solved
            if (noteIterate())
                return NewtonOutcome::Converged;
        }
        return it >= kMaxSteps ? outOfBudget() : NewtonOutcome::Unfinished;
    };
    // Not converged: the best plan met that keeps every limit, if there was one.
    auto unsettled = [&]() -> std::optional<Candidate> {
        if (bestFeasible.empty() || m_cancelled)
            return std::nullopt;
        return candidate(m_base.intervals(bestFeasible, m_n), kind,
                         "Newton (banded Hessian, not converged)");
    };
    std::vector<char> held(all.size(), 0);
    double dd[5];
    // Holds every limit not yet held whose value (aimed kAim inside) is above `above`; returns
    // the largest value, and in `added` whether any was new.
    auto holdLimits = [&](double above, bool &added) {
        double violation = 0.0;
        added = false;
        for (std::size_t k = 0; k < all.size(); ++k) {
            const double gk = limitValue(m_sys, all[k], m_in.limits, kAim, dd);
            violation = std::max(violation, gk);
            if (gk > above && !held[k]) {
                held[k] = 1;
                added = true;
                terms.push_back({all[k], 0.0});
            }
        }
        return violation;
    };
    if (barrier) {
        // The central path from t = kBarrierStart m / T (m limits), t ten times larger each time,
        // to where m / t, which bounds how far its point is above the shortest time (the duality
        // gap, Boyd and Vandenberghe 11.2.2), is kBarrierGap of T.
        if (!evaluate(x, g, value))
            return std::nullopt; // a start that does not keep every limit
        const double m = static_cast<double>(all.size());
        barrierT = kBarrierStart * m / objective;
        // Progress: the first centre is the first solve, the others refine it, a share each.
        const double centres =
            1.0 + std::ceil(std::log10(m / (kBarrierGap * objective) / barrierT));
        bool last = false;
        for (int centre = 0; !last; ++centre) {
            const double enough = m / (kBarrierGap * objective);
            last = barrierT >= enough;
            rho = barrierT;
            if (centre == 1)
                startRefining();
            const double refining = std::max(centres - 1.0, 1.0);
            shareFrom = centre == 0 ? 0.0 : std::min(1.0, (centre - 1.0) / refining);
            shareTo = centre == 0 ? 1.0 : std::min(1.0, centre / refining);
            const NewtonOutcome centred = minimize();
            if (centred == NewtonOutcome::Failed)
                return std::nullopt;
            // The gap bounds the distance from the optimum only at a centre.
            settled = last && centred == NewtonOutcome::Converged;
            barrierT = std::min(10.0 * barrierT, std::max(enough, barrierT));
            if (!last && !evaluate(x, g, value))
                return std::nullopt;
        }
        if (shortest)
            *shortest = x;
        return std::nullopt;
    }
    if (fromFeasible) {
        // From a plan that keeps every limit (the shortest-time shape scaled): the objective
        // with the limits within kNearLimit of theirs held from the start (its optimum without
        // them lies far away, beyond them).
        if (!evaluate(x, g, value))
            return unsettled();
        measureWorst();
        noteIterate();
    } else {
        shareTo = 0.5;
        if (minimize() != NewtonOutcome::Converged)
            return unsettled();
    }
    // Where a limit is broken: the augmented Lagrangian (Nocedal and Wright, Numerical
    // Optimization, 17.4) over the limits found broken so far, each aimed kAim inside, with
    // Newton's method for each inner problem, from where the last one ended.
    // (From a shape the limits are held before the objective was minimised once.)
    double previous = fromFeasible ? std::numeric_limits<double>::infinity() : value;
    double lastViolation = std::numeric_limits<double>::infinity();
    double rhoFirst = 0.0, rhoUsed = 0.0;
    // An inner problem left unfinished (out of Hessians or steps short of a solution, or a step
    // that cannot be taken) still moved the iterate and the multipliers' estimates on, so the
    // outer iterations go on; only a finished one (converged, or stalled at its terms' kinks)
    // settles.
    // From a feasible plan nothing has been minimised yet.
    bool innerConverged = !fromFeasible;
    for (int outer = 0; outer < kMaxOuter; ++outer) {
        if (m_cancelled)
            return std::nullopt;
        m_sys.h() = m_base.intervals(x, m_n);
        if (!m_sys.solveAll())
            return unsettled();
        bool added = false;
        const double violation = holdLimits(fromFeasible && outer == 0 ? -kNearLimit : 0.0, added);
        // A probe of the shortest-time search asks only whether its time is feasible: the first
        // iterate that keeps every limit kLimitMargin inside answers it. A whole run with the
        // same time takes the same steps up to there and keeps that iterate as its best
        // feasible one, so the time a probe found feasible plans.
        settled = probeAnswered ||
                  (innerConverged &&
                   (terms.empty() || (violation <= kAimTolerance &&
                                      std::abs(previous - value) <= kSettled * std::abs(value))));
        if (settled)
            break;
        if (outer == 0)
            rho = rhoFirst = kRho * std::max(std::abs(value), 1e-300);
        else if (violation > kAimTolerance && violation > 0.25 * lastViolation)
            rho *= 10.0; // (a violation within the tolerance needs no larger penalty)
        // A penalty 10^4 times its first that still leaves a limit broken: no plan of this time
        // keeps them, as far as this method finds.
        if (rho > kRhoGrowth * rhoFirst)
            return unsettled();
        // (A start that keeps every limit has none to compare the next with.)
        lastViolation = violation > 0.0 ? violation : std::numeric_limits<double>::infinity();
        // The multipliers from the inner problem just solved (the first one had no penalty).
        if (outer > 0)
            for (Term &t : terms) {
                const double gk = limitValue(m_sys, t.c, m_in.limits, kAim, dd);
                t.lambda = std::max(0.0, t.lambda + rhoUsed * gk);
            }
        rhoUsed = rho;
        previous = value;
        shareFrom = 1.0 - std::pow(0.5, outer + 1.0);
        shareTo = 1.0 - std::pow(0.5, outer + 2.0);
        const NewtonOutcome inner = minimize();
        if (inner == NewtonOutcome::Failed)
            return unsettled();
        innerConverged = inner == NewtonOutcome::Converged || inner == NewtonOutcome::Stalled;
    }
    if (!settled)
        return unsettled();
    m_sweepShare = 1.0;
    Candidate plan = candidate(m_base.intervals(x, m_n), kind, "Newton (banded Hessian)");
    if (!plan.verification.ok) {
        // Its own limits met, the independent check not (it also checks continuity, timing and
        // the ends): the windows get their turn, with the best iterate that passed as a rival.
        settled = false;
        return unsettled();
    }
    return plan;
}

} // namespace bs::planner::detail
