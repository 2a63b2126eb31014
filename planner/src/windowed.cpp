// The windowed solve for long scripts: block scaling and overlapping windows over one whole
// spline, each step kept only when the whole plan improves (section 4, for many via points).
#include "solver.h"

#include <algorithm>
#include <cmath>

namespace bs::planner::detail {

double Planner::globalWorst()
{
    double worst = -1.0, d[5];
    for (const auto &c : detail::limitConstraints(0, m_n, m_n))
        worst = std::max(worst, detail::limitValue(m_sys, c, m_in.limits, 0.0, d));
    return worst;
}

double Planner::globalObjective(PolicyKind kind) const
{
    double f = 0.0, d[5];
    for (std::size_t i = 0; i < m_n; ++i) {
        f += weightOfTime(kind) * m_sys.h()[i];
        for (int j = 0; j < kCylinders; ++j)
            f += weightOfJerk(kind) * detail::jerkTerm(m_sys.piece(j, i), d);
    }
    return f;
}

std::optional<Candidate> Planner::solveWindowed(PolicyKind kind, double total,
                                                std::vector<double> x)
{
    m_windowed = true;
    const std::size_t nv = x.size();
    const auto &opt = m_in.solver;
    const std::size_t w = static_cast<std::size_t>(std::max(opt.windowSize, 4));
    const std::size_t margin = static_cast<std::size_t>(std::max(opt.windowMargin, 1));
    const double hMin = minimumInterval(total);

    m_sys.h() = m_base.intervals(x, m_n);
    if (!m_sys.solveAll())
        return std::nullopt;
    double currentF = globalObjective(kind);
    double currentWorst = globalWorst();

    auto tryAccept = [&](const std::vector<double> &candidateX) {
        const auto saved = m_sys.h();
        m_sys.h() = m_base.intervals(candidateX, m_n);
        if (m_sys.solveAll()) {
            const double f = globalObjective(kind);
            const double worst = globalWorst();
            const bool feasible = worst <= 0.0, wasFeasible = currentWorst <= 0.0;
            if ((feasible && (!wasFeasible || f < currentF)) ||
                (!wasFeasible && worst < currentWorst)) {
                x = candidateX;
                currentF = f;
                currentWorst = worst;
                return true;
            }
        }
        m_sys.h() = saved;
        m_sys.solveAll();
        return false;
    };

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
        const double sweepStartF = currentF;
        // (1) Coarse: one scale factor per block of w variables. Each stretch with a given
        // moving time (a fixed T, the pins) keeps it: one equality per stretch over the blocks'
        // shares of it. Interval bounds become bounds on the factors when every variable is a
        // real interval; otherwise the coarse step is left out for bounded intervals.
        const bool bounded = !m_in.timing.empty() && !allFree(m_in.timing);
        if (kind != PolicyKind::MinSpeed && (m_base.perInterval() || !bounded)) {
            detail::Subproblem sp;
            sp.first = 0;
            sp.last = m_n;
            sp.limits = m_in.limits;
            sp.timeWeight = weightOfTime(kind);
            sp.jerkWeight = weightOfJerk(kind);
            for (std::size_t b0 = 0, g = 0; b0 < nv; b0 += w, ++g) {
                Direction col;
                double smallest = INFINITY, lo = 0.05, hi = 20.0;
                for (std::size_t v = b0; v < std::min(nv, b0 + w); ++v) {
                    for (const auto &[p, c] : m_base.columns[v]) {
                        col.push_back({p, c * x[v]});
                        smallest = std::min(smallest, c * x[v]);
                    }
                    if (m_base.perInterval()) {
                        const std::size_t k = m_base.realInterval[v];
                        lo = std::max(lo, intervalMin(k) / x[v]);
                        hi = std::min(hi, intervalMax(k) / x[v]);
                    }
                }
                sp.columns.push_back(col);
                sp.x0.push_back(1.0);
                sp.lower.push_back(std::max(lo, hMin / smallest));
                sp.upper.push_back(std::max(hi, sp.lower.back()));
            }
            for (const Stretch &st : m_stretches) {
                detail::LinearConstraint eq;
                for (std::size_t b0 = 0, g = 0; b0 < nv; b0 += w, ++g) {
                    double share = 0.0;
                    for (std::size_t v = b0; v < std::min(nv, b0 + w); ++v)
                        if (m_base.realInterval[v] >= st.first && m_base.realInterval[v] < st.last)
                            share += m_base.columnSum(v) * x[v];
                    if (share > 0.0)
                        eq.terms.push_back({g, share});
                }
                eq.bound = st.budget;
                if (!eq.terms.empty())
                    sp.equalities.push_back(eq);
            }
            const auto out = detail::optimize(m_sys, sp, hooks(), nlopt::LD_SLSQP,
                                              opt.maxEvaluations, opt.tolerance);
            if (out.cancelled || isCancelled()) {
                m_cancelled = true;
                return std::nullopt;
            }
            for (const auto *s : {&out.x, out.haveBest ? &out.best : nullptr}) {
                if (!s)
                    continue;
                std::vector<double> scaled = x;
                for (std::size_t v = 0; v < nv; ++v)
                    scaled[v] *= (*s)[v / w];
                tryAccept(scaled);
            }
            stepDone();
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
            // The region's outer accelerations are those of the current whole spline.
            m_sys.h() = m_base.intervals(x, m_n);
            m_sys.solveAll();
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
                if (tryAccept(merged))
                    break;
            }
            stepDone();
            if (end == nv)
                break;
        }
        if (sweepStartF - currentF <= 1e-6 * std::abs(sweepStartF))
            break;
    }
    return candidate(m_base.intervals(x, m_n), kind, "SLSQP (windowed)");
}

} // namespace bs::planner::detail
