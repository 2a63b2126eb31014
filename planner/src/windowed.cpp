// The windowed solve for long scripts: block scaling and overlapping windows over one whole
// spline, each step kept only when the whole plan improves (section 4, for many via points).
#include "solver.h"

#include <algorithm>
#include <cmath>

namespace bs::planner::detail {

namespace {
//! Blocks in one coarse step: beyond this they go in windows (see the coarse step).
constexpr std::size_t kCoarseWindow = 64;
//! Limits of each kind the coarse step's solver sees per block at first: a block's factor
//! stretches its pieces alike, so its nearest limit stands for the rest of its kind, and the
//! ones found broken join in the next round (optimize()). Seeing all of them made its dense
//! SQP cost O(limits * blocks^2) a step: 4000 limits at 5000 via points.
constexpr std::size_t kCoarseScreen = 1;
} // namespace

std::optional<Candidate> Planner::solveWindowed(PolicyKind kind, double total,
                                                std::vector<double> x)
{
    m_windowed = true;
    const std::size_t nv = x.size();
    const auto &opt = m_in.solver;
    const std::size_t w = static_cast<std::size_t>(std::max(opt.windowSize, 4));
    const std::size_t margin = static_cast<std::size_t>(std::max(opt.windowMargin, 1));
    const double hMin = minimumInterval(total);

    // Which variable sets each piece (the columns partition the moving pieces; hold pieces have
    // none), so that a piece's interval follows from the variables alone.
    std::vector<long> pieceVar(m_n, -1);
    std::vector<double> pieceCoef(m_n, 0.0);
    for (std::size_t v = 0; v < nv; ++v)
        for (const auto &[p, c] : m_base.columns[v]) {
            pieceVar[p] = static_cast<long>(v);
            pieceCoef[p] = c;
        }
    auto intervalOf = [&](const std::vector<double> &vars, std::size_t p) {
        return m_base.holdLengths[p] +
               (pieceVar[p] >= 0 ? pieceCoef[p] * vars[static_cast<std::size_t>(pieceVar[p])]
                                 : 0.0);
    };

    // The plan's objective and its worst limit, piece by piece: piece i carries its time and
    // jerk terms, its velocity and stroke limits and the acceleration limit of knot i (knots
    // 1..n-1): every term of the objective and every limit of the whole spline once.
    std::vector<double> pieceF(m_n), pieceG(m_n);
    auto measure = [&](std::size_t i, double &f, double &g) {
        double d[5];
        f = weightOfTime(kind) * m_sys.h()[i];
        for (int j = 0; j < kCylinders; ++j)
            f += weightOfJerk(kind) * detail::jerkTerm(m_sys.piece(j, i), d);
        g = pieceWorst(i);
    };
    double currentF = 0.0, currentWorst = -1.0;
    // The whole spline solved afresh and measured: at the start and after every sweep.
    auto resync = [&] {
        m_sys.h() = m_base.intervals(x, m_n);
        if (!m_sys.solveAll())
            return false;
        currentF = 0.0;
        currentWorst = -1.0;
        for (std::size_t i = 0; i < m_n; ++i) {
            measure(i, pieceF[i], pieceG[i]);
            currentF += pieceF[i];
            currentWorst = std::max(currentWorst, pieceG[i]);
        }
        return true;
    };
    if (!resync())
        return std::nullopt;

    // A step changes the variables of some pieces [p0, p1); what it can change of the plan is
    // the region of knots [a, b] SplineSystem::kReach beyond (further out it moves the
    // accelerations by less than their rounding, and each sweep ends with a whole solve). The
    // region is saved before the step runs (the optimiser overwrites the intervals and
    // accelerations of its own region) and put back if the step is not kept.
    struct Region
    {
        std::size_t a = 0, b = 0;
        std::vector<double> h, f, g;
        std::array<std::vector<double>, kCylinders> q, m;
    };
    auto save = [&](std::size_t p0, std::size_t p1) {
        Region r;
        r.a = p0 > SplineSystem::kReach ? p0 - SplineSystem::kReach : 0;
        r.b = std::min(m_n, p1 + SplineSystem::kReach);
        const auto from = static_cast<long>(r.a), to = static_cast<long>(r.b);
        r.h.assign(m_sys.h().begin() + from, m_sys.h().begin() + to);
        r.f.assign(pieceF.begin() + from, pieceF.begin() + to);
        r.g.assign(pieceG.begin() + from, pieceG.begin() + to);
        for (int j = 0; j < kCylinders; ++j) {
            r.q[j].assign(m_sys.positions()[j].begin() + from,
                          m_sys.positions()[j].begin() + to + 1);
            r.m[j].assign(m_sys.accelerations()[j].begin() + from,
                          m_sys.accelerations()[j].begin() + to + 1);
        }
        return r;
    };
    auto restore = [&](const Region &r) {
        std::copy(r.h.begin(), r.h.end(), m_sys.h().begin() + static_cast<long>(r.a));
        for (int j = 0; j < kCylinders; ++j)
            m_sys.restoreKnots(j, r.a, r.q[j], r.m[j]);
    };
    // Judges the variables `candidateX` (equal to x outside the region): the region re-solved
    // and re-measured, kept when the whole plan got better without breaking a limit (or, from an
    // infeasible plan, broke its limits less), else the region put back as it was.
    auto tryAccept = [&](const std::vector<double> &candidateX, const Region &r) {
        for (std::size_t p = r.a; p < r.b; ++p)
            m_sys.h()[p] = intervalOf(candidateX, p);
        if (m_sys.solve(r.a, r.b)) {
            double delta = 0.0, worst = -1.0;
            std::vector<double> f(r.b - r.a), g(r.b - r.a);
            for (std::size_t i = r.a; i < r.b; ++i) {
                measure(i, f[i - r.a], g[i - r.a]);
                delta += f[i - r.a] - r.f[i - r.a];
                worst = std::max(worst, g[i - r.a]);
            }
            for (std::size_t i = 0; i < m_n; ++i)
                if (i < r.a || i >= r.b)
                    worst = std::max(worst, pieceG[i]);
            const bool feasible = worst <= 0.0, wasFeasible = currentWorst <= 0.0;
            if ((feasible && (!wasFeasible || delta < 0.0)) ||
                (!wasFeasible && worst < currentWorst)) {
                x = candidateX;
                currentF += delta;
                currentWorst = worst;
                std::copy(f.begin(), f.end(), pieceF.begin() + static_cast<long>(r.a));
                std::copy(g.begin(), g.end(), pieceG.begin() + static_cast<long>(r.a));
                return true;
            }
        }
        restore(r);
        return false;
    };

    // A probe of the shortest-time search asks only whether its time is feasible: it stops at
    // the first step that makes the plan feasible. A plan of that time takes the same steps up
    // to there, and no step it keeps breaks a limit again, so it is feasible too.
    auto feasibleProbe = [&] { return m_probing && currentWorst <= 0.0; };

    // The first sweep is the first solve: its share done is its steps done (the coarse step and
    // the windows) over their number.
    const std::size_t stride = std::max<std::size_t>(w / 2, 1);
    const double sweepSteps =
        2.0 + static_cast<double>(nv > w ? (nv - w + stride - 1) / stride : 0);
    double stepsDone = 0.0;
    auto stepDone = [&] {
        stepsDone += 1.0;
        m_sweepShare = std::min(1.0, stepsDone / sweepSteps);
    };
    for (int sweep = 0; sweep < opt.windowSweeps; ++sweep) {
        if (isCancelled())
            return std::nullopt;
        if (sweep > 0)
            startRefining();
        const double sweepStartF = currentF, sweepStartWorst = currentWorst;
        // (1) Coarse: one scale factor per block of variables. Each stretch with a given
        // moving time (a fixed T, the pins) keeps it: one equality per stretch over the blocks'
        // shares of it. Interval bounds become bounds on the factors when every variable is a
        // real interval; otherwise the coarse step is left out for bounded intervals.
        const bool bounded = !m_in.timing.empty() && !allFree(m_in.timing);
        if (kind != PolicyKind::MinSpeed && (m_base.perInterval() || !bounded)) {
            // Blocks never go across the end of a stretch, so that each stretch's budget is its
            // own blocks' business.
            auto stretchOf = [&](std::size_t v) {
                for (std::size_t i = 0; i < m_stretches.size(); ++i)
                    if (m_base.realInterval[v] >= m_stretches[i].first &&
                        m_base.realInterval[v] < m_stretches[i].last)
                        return static_cast<int>(i);
                return -1;
            };
            // Levels of blocks: blocks of w variables, and while they are more than one
            // coarse window holds, blocks of w of those, and so on; the coarsest goes first, so
            // that time moves across the whole plan before it is shared out within each block.
            std::vector<std::size_t> levels{w};
            while ((nv + levels.back() - 1) / levels.back() > kCoarseWindow)
                levels.push_back(levels.back() * w);
            for (auto level = levels.rbegin(); level != levels.rend() && !feasibleProbe();
                 ++level) {
                const std::size_t blockSize = *level;
                std::vector<std::size_t> blockOf(nv, 0);
                std::vector<int> blockStretch;
                for (std::size_t v = 0, inBlock = 0; v < nv; ++v) {
                    const int st = stretchOf(v);
                    if (v == 0 || inBlock == blockSize || st != blockStretch.back()) {
                        blockStretch.push_back(st);
                        inBlock = 0;
                    }
                    blockOf[v] = blockStretch.size() - 1;
                    ++inBlock;
                }
                // The blocks in windows of at most kCoarseWindow, half a window apart, each keeping
                // the share of its stretches' time it holds (the whole budget when it holds the
                // whole stretch): one dense SQP over every block costs O(blocks^3) a step, over 200
                // blocks at 5000 via points.
                const std::size_t blocks = blockStretch.size();
                const std::size_t coarseStride = kCoarseWindow / 2;
                for (std::size_t g0 = 0; g0 < blocks; g0 += coarseStride) {
                    if (isCancelled())
                        return std::nullopt;
                    const std::size_t g1 = std::min(blocks, g0 + kCoarseWindow);
                    const bool all = g0 == 0 && g1 == blocks;
                    detail::Subproblem sp;
                    sp.limits = m_in.limits;
                    sp.timeWeight = weightOfTime(kind);
                    sp.jerkWeight = weightOfJerk(kind);
                    sp.screenPerVariable = kCoarseScreen;
                    const std::size_t nb = g1 - g0;
                    std::vector<Direction> cols(nb);
                    std::vector<double> smallest(nb, INFINITY), lo(nb, 0.05), hi(nb, 20.0),
                        share(nb, 0.0);
                    std::size_t pFirst = m_n, pLast = 0;
                    for (std::size_t v = 0; v < nv; ++v) {
                        if (blockOf[v] < g0 || blockOf[v] >= g1)
                            continue;
                        const std::size_t g = blockOf[v] - g0;
                        for (const auto &[p, c] : m_base.columns[v]) {
                            cols[g].push_back({p, c * x[v]});
                            smallest[g] = std::min(smallest[g], c * x[v]);
                            pFirst = std::min(pFirst, p);
                            pLast = std::max(pLast, p);
                        }
                        share[g] += m_base.columnSum(v) * x[v];
                        if (m_base.perInterval()) {
                            const std::size_t k = m_base.realInterval[v];
                            lo[g] = std::max(lo[g], intervalMin(k) / x[v]);
                            hi[g] = std::min(hi[g], intervalMax(k) / x[v]);
                        }
                    }
                    sp.first = all || pFirst <= margin + 1 ? 0 : pFirst - margin;
                    sp.last = all || pLast + 1 + margin + 1 >= m_n ? m_n : pLast + 1 + margin;
                    for (std::size_t g = 0; g < nb; ++g) {
                        sp.columns.push_back(cols[g]);
                        sp.x0.push_back(1.0);
                        sp.lower.push_back(std::max(lo[g], hMin / smallest[g]));
                        sp.upper.push_back(std::max(hi[g], sp.lower.back()));
                    }
                    for (std::size_t i = 0; i < m_stretches.size(); ++i) {
                        detail::LinearConstraint eq;
                        double held = 0.0;
                        for (std::size_t g = 0; g < nb; ++g)
                            if (blockStretch[g0 + g] == static_cast<int>(i)) {
                                eq.terms.push_back({g, share[g]});
                                held += share[g];
                            }
                        const bool whole =
                            (g0 == 0 || blockStretch[g0 - 1] != static_cast<int>(i)) &&
                            (g1 == blocks || blockStretch[g1] != static_cast<int>(i));
                        eq.bound = whole ? m_stretches[i].budget : held;
                        if (!eq.terms.empty())
                            sp.equalities.push_back(eq);
                    }
                    Region region = all ? save(0, m_n) : save(pFirst, pLast + 1);
                    const std::vector<double> before = x;
                    const auto out = detail::optimize(m_sys, sp, hooks(), nlopt::LD_SLSQP,
                                                      opt.maxEvaluations, opt.tolerance);
                    if (out.cancelled || isCancelled()) {
                        m_cancelled = true;
                        return std::nullopt;
                    }
                    for (const auto *s : {&out.x, out.haveBest ? &out.best : nullptr}) {
                        if (!s)
                            continue;
                        std::vector<double> scaled = before;
                        for (std::size_t v = 0; v < nv; ++v)
                            if (blockOf[v] >= g0 && blockOf[v] < g1)
                                scaled[v] *= (*s)[blockOf[v] - g0];
                        if (tryAccept(scaled, region))
                            region = all ? save(0, m_n) : save(pFirst, pLast + 1);
                    }
                    if (g1 == blocks || feasibleProbe())
                        break;
                }
            }
            stepDone();
            if (feasibleProbe())
                break;
        }
        // (2) Fine: overlapping windows, half a window apart.
        for (std::size_t begin = 0; begin < nv; begin += stride) {
            if (isCancelled())
                return std::nullopt;
            const std::size_t end = std::min(nv, begin + w);
            std::size_t pFirst = m_n, pLast = 0;
            detail::Subproblem sp;
            for (std::size_t v = begin; v < end; ++v) {
                sp.columns.push_back(m_base.columns[v]);
                for (const auto &[p, c] : m_base.columns[v]) {
                    pFirst = std::min(pFirst, p);
                    pLast = std::max(pLast, p);
                }
                sp.x0.push_back(x[v]);
                sp.lower.push_back(m_base.lowerBound(v, hMin));
                sp.upper.push_back(1e3 * total + 1e3);
            }
            sp.first = pFirst > margin + 1 ? pFirst - margin : 0;
            sp.last = pLast + 1 + margin + 1 < m_n ? pLast + 1 + margin : m_n;
            sp.limits = m_in.limits;
            sp.timeWeight = weightOfTime(kind);
            sp.jerkWeight = weightOfJerk(kind);
            const auto local = [begin](std::size_t v) { return v - begin; };
            addStretches(sp, begin, end, x, local);
            addIntervalBounds(sp, begin, end, local);
            if (kind == PolicyKind::MinSpeed)
                addCaps(sp, begin, end, local);
            // The region's outer accelerations are those of the current whole spline, which
            // every judged step leaves solved.
            const Region region = save(pFirst, pLast + 1);
            const auto out = detail::optimize(m_sys, sp, hooks(), nlopt::LD_SLSQP,
                                              opt.maxEvaluations, opt.tolerance);
            if (out.cancelled || isCancelled()) {
                m_cancelled = true;
                return std::nullopt;
            }
            for (const auto *s : {out.haveBest ? &out.best : nullptr, &out.x}) {
                if (!s)
                    continue;
                std::vector<double> merged = x;
                std::copy(s->begin(), s->end(), merged.begin() + static_cast<long>(begin));
                if (tryAccept(merged, region))
                    break;
            }
            stepDone();
            if (end == nv || feasibleProbe())
                break;
        }
        if (!resync())
            return std::nullopt;
        if (feasibleProbe())
            break;
        // Sweeps go on while they pay: a feasible plan until a sweep gains less than 1e-8 of
        // its objective (the gain shrinks by a steady factor from sweep to sweep, so what is
        // left is of the order of the last gain), an infeasible one while a sweep still cuts
        // its worst violation by a hundredth (a probe of the search, by half: one that is still
        // far from feasible after a sweep gives way to a longer time; stopping probes after one
        // infeasible sweep found 507.15 s where 503.66 s plans, at 1000 via points).
        if (currentWorst <= 0.0
                ? sweepStartWorst <= 0.0 && sweepStartF - currentF <= 1e-8 * std::abs(sweepStartF)
                : sweepStartWorst - currentWorst <= (m_probing ? 0.5 : 0.01) * sweepStartWorst)
            break;
    }
    return candidate(m_base.intervals(x, m_n), kind, "SLSQP (windowed)");
}

} // namespace bs::planner::detail
