// The whole-problem solve of section 4 (SLSQP with a restart and an augmented-Lagrangian
// fallback), the candidates it compares and the progress it reports.
#include "solver.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace bs::planner::detail {

void ProgressTracker::report(PlanStage stage, double local, double objective, double worst,
                             const std::function<JointSpline()> &iterate)
{
    ++m_evaluations;
    if (!m_callback)
        return;
    // A plan's own stages share the run before the search: the first solve its first 60 %, the
    // refining the rest; a probe's stages share the probe's part of the search.
    double overall = 0.0;
    local = std::clamp(local, 0.0, 1.0);
    const double withinPlan = stage == PlanStage::FirstSolve ? 0.6 * local : 0.6 + 0.4 * local;
    if (m_probing) {
        stage = PlanStage::ShortestTimeSearch;
        const double search = m_probeFrom + (m_probeTo - m_probeFrom) * withinPlan;
        overall = m_searchFrom + (1.0 - m_searchFrom) * search;
    } else {
        overall = m_searchFrom * withinPlan;
    }
    m_stage = std::max(m_stage, stage);
    m_fraction = std::max(m_fraction, overall);
    Progress p;
    p.stage = m_stage;
    p.evaluation = m_evaluations;
    p.fraction = m_fraction;
    p.objective = objective;
    p.worstViolation = worst;
    if (!m_probing)
        p.iterate = iterate;
    m_callback(p);
}

void ProgressTracker::beginProbe(double from, double to)
{
    m_probing = true;
    m_probeFrom = from;
    m_probeTo = to;
}

std::vector<double> minSpeedCaps(const PlanInput &in)
{
    std::vector<double> caps;
    for (std::size_t i = 0; i + 1 < in.viaPoints.size(); ++i) {
        double cap = 0.0;
        for (int j = 0; j < kCylinders; ++j)
            cap = std::max(cap, std::abs(in.viaPoints[i + 1][j] - in.viaPoints[i][j]) /
                                    in.limits.minSpeed[j]);
        caps.push_back(cap);
    }
    return caps;
}

Planner::Planner(const PlanInput &in, ProgressTracker &progress, const std::atomic<bool> *cancel,
                 bool probing)
    : m_in(in)
    , m_layout(in.viaPoints.size(), in.timing)
    , m_probing(probing)
    , m_progress(progress)
    , m_cancel(cancel)
    , m_sys(in.viaPoints, in.boundary, m_layout)
    , m_realCount(in.viaPoints.size() - 1)
    , m_n(m_layout.pieceCount())
    , m_base(m_layout, in.virtualKnots == VirtualKnots::Midpoint)
{}

std::vector<Stretch> Planner::stretchesFor(PolicyKind kind, double total) const
{
    // The anchors: the start, every pin and, for a fixed total time, the end (the last via
    // point is reached at T less its own hold).
    struct Anchor
    {
        std::size_t via;
        double time;
    };
    std::vector<Anchor> anchors{{0, 0.0}};
    const auto &timing = m_in.timing;
    for (std::size_t v = 1; v < timing.size(); ++v)
        if (timing[v].pinned())
            anchors.push_back({v, timing[v].arrival});
    const std::size_t last = m_in.viaPoints.size() - 1;
    if ((kind == PolicyKind::Fixed || kind == PolicyKind::Equal) && anchors.back().via != last)
        anchors.push_back({last, total - (last < timing.size() ? timing[last].hold : 0.0)});
    std::vector<Stretch> out;
    for (std::size_t a = 0; a + 1 < anchors.size(); ++a) {
        Stretch st{anchors[a].via, anchors[a + 1].via, anchors[a + 1].time - anchors[a].time};
        for (std::size_t v = st.first; v < st.last && v < timing.size(); ++v)
            st.budget -= timing[v].hold;
        out.push_back(st);
    }
    return out;
}

double Planner::intervalMin(std::size_t k) const
{
    if (k >= m_in.timing.size() || !(m_in.timing[k].minInterval > 0.0))
        return 0.0;
    return m_in.timing[k].minInterval * (1.0 + 1e-7);
}

double Planner::intervalMax(std::size_t k) const
{
    if (k >= m_in.timing.size() || std::isinf(m_in.timing[k].maxInterval))
        return std::numeric_limits<double>::infinity();
    return std::max(m_in.timing[k].maxInterval * (1.0 - 1e-7), intervalMin(k));
}

Candidate Planner::candidate(const std::vector<double> &h, PolicyKind kind, std::string algorithm)
{
    Candidate c;
    c.h = h;
    c.algorithm = std::move(algorithm);
    c.verification.worstExcess = std::numeric_limits<double>::infinity();
    // The total time (eq. (22)) and the pins are part of the input: a solver's answer is scaled
    // onto every anchor exactly, stretch by stretch (within its tolerance, 1e-8, when it met
    // them; further off when it stopped short, which the verification below then judges, so
    // that an infeasible plan still comes back with its violations).
    for (const Stretch &st : m_stretches) {
        double sum = 0.0;
        for (std::size_t p = 0; p < c.h.size(); ++p) {
            const int k = m_layout.intervalOfPiece(p);
            if (k >= static_cast<int>(st.first) && k < static_cast<int>(st.last))
                sum += c.h[p];
        }
        const double ratio = st.budget / sum;
        if (!(ratio > 0.0) || !std::isfinite(ratio))
            return c;
        for (std::size_t p = 0; p < c.h.size(); ++p) {
            const int k = m_layout.intervalOfPiece(p);
            if (k >= static_cast<int>(st.first) && k < static_cast<int>(st.last))
                c.h[p] *= ratio;
        }
    }
    if (auto spline = buildSpline(m_in.viaPoints, c.h, m_in.boundary, m_layout)) {
        c.spline = std::move(*spline);
        c.verification = verify(c.spline, m_in);
        c.objective = weightOfTime(kind) * c.spline.totalTime() +
                      weightOfJerk(kind) * c.spline.jerkIntegral();
    }
    return c;
}

bool Planner::better(const Candidate &a, const std::optional<Candidate> &b)
{
    if (a.spline.empty())
        return false;
    if (!b || b->spline.empty())
        return true;
    if (a.verification.ok != b->verification.ok)
        return a.verification.ok;
    if (a.verification.ok)
        return a.objective < b->objective;
    // Neither keeps the limits: prefer the one that breaks them least.
    return a.verification.worstExcess < b->verification.worstExcess;
}

std::vector<double> Planner::equalIntervals(double moving) const
{
    return m_layout.knotIntervals(
        std::vector<double>(m_realCount, moving / static_cast<double>(m_realCount)));
}

double Planner::startingTotalTime(PolicyKind kind)
{
    const double tRef = std::max(minimumTotalTime(m_in.viaPoints, m_in.limits), 1e-3);
    const auto ref = buildSpline(m_in.viaPoints, equalIntervals(tRef), m_in.boundary, m_layout);
    if (!ref)
        return 2.0 * tRef;
    const auto ver = verify(*ref, m_in.viaPoints, m_in.limits, m_in.boundary);
    double s = 1.0;
    for (int j = 0; j < kCylinders; ++j) {
        s = std::max(s, ver.maxVelocity[j] / m_in.limits.velocity[j]);
        s = std::max(s, std::sqrt(ver.maxAcceleration[j] / m_in.limits.acceleration[j]));
    }
    double t = tRef * s * 1.05;
    if (kind == PolicyKind::Weighted) {
        // argmin of alpha T + beta J(T) with J(T) = J_ref (T_ref / T)^5.
        const double a = m_in.policy.timeWeight, b = m_in.policy.jerkWeight;
        const double jRef = ref->jerkIntegral();
        if (b > 0.0 && jRef > 0.0)
            t = std::max(t, std::pow(5.0 * b * jRef * std::pow(tRef, 5.0) / a, 1.0 / 6.0));
    }
    return t;
}

detail::Hooks Planner::hooks()
{
    detail::Hooks hk;
    hk.cancel = m_cancel;
    hk.onEvaluation = [this](double objective, double worst) {
        ++m_evaluations;
        ++m_stageEvaluations;
        // How far through its stage the run is: the first whole-problem solve by its evaluation
        // budget, the first windowed sweep by its windows; refining has no known end, so its
        // share approaches 1 as evaluations accumulate.
        const double budget = std::max(m_in.solver.maxEvaluations, 1);
        double local = 0.0;
        if (m_stage == PlanStage::FirstSolve)
            local =
                m_windowed || m_newton ? m_sweepShare : std::min(1.0, m_stageEvaluations / budget);
        else if (m_newton) // the shortest time's later centres (newton.cpp)
            local = m_sweepShare;
        else
            local = m_stageEvaluations / (m_stageEvaluations + budget);
        m_progress.report(m_stage, local, objective, worst, [this] { return currentIterate(); });
    };
    return hk;
}

void Planner::startRefining()
{
    if (m_stage == PlanStage::Refining)
        return;
    m_stage = PlanStage::Refining;
    m_stageEvaluations = 0;
}

JointSpline Planner::currentIterate() const
{
    const auto &h = m_sys.h();
    std::vector<double> knots(h.size() + 1, 0.0);
    for (std::size_t i = 0; i < h.size(); ++i)
        knots[i + 1] = knots[i] + h[i];
    auto accelerations = m_sys.accelerations();
    const PolicyKind kind = m_in.policy.kind;
    if ((kind == PolicyKind::Fixed || kind == PolicyKind::Equal) && knots.back() > 0.0) {
        // A solver's step need not keep sum h = T (eq. (22)) until it converges. Scaling time
        // by s = T / sum h keeps the positions and divides the accelerations by s^2: the same
        // motion, C2 as before, drawn over the document's time span.
        const double s = m_in.policy.totalTime / knots.back();
        for (double &t : knots)
            t *= s;
        for (auto &perCylinder : accelerations)
            for (double &m : perCylinder)
                m /= s * s;
    }
    return JointSpline(std::move(knots), m_sys.positions(), std::move(accelerations),
                       m_layout.viaOfKnot());
}

bool Planner::isCancelled()
{
    if (m_cancel && m_cancel->load())
        m_cancelled = true;
    return m_cancelled;
}

detail::Subproblem Planner::fullProblem(PolicyKind kind, const std::vector<double> &x0)
{
    detail::Subproblem sp;
    sp.first = 0;
    sp.last = m_n;
    sp.columns = m_base.columns;
    sp.x0 = x0;
    sp.limits = m_in.limits;
    sp.timeWeight = weightOfTime(kind);
    sp.jerkWeight = weightOfJerk(kind);
    const double scale = std::accumulate(x0.begin(), x0.end(), 0.0);
    for (std::size_t v = 0; v < x0.size(); ++v) {
        sp.lower.push_back(m_base.lowerBound(v, minimumInterval(scale)));
        sp.upper.push_back(1e3 * scale + 1e3);
    }
    // The stretches carry the total time and the pins.
    const auto self = [](std::size_t v) { return v; };
    addStretches(sp, 0, x0.size(), x0, self);
    addIntervalBounds(sp, 0, x0.size(), self);
    if (kind == PolicyKind::MinSpeed)
        addCaps(sp, 0, x0.size(), self);
    return sp;
}

std::vector<double> Planner::initialVariables(PolicyKind kind, double moving)
{
    std::vector<double> real;
    if (kind == PolicyKind::MinSpeed) {
        real = m_caps;
        for (double &r : real)
            r *= 1.0 - 1e-6;
    } else {
        real.assign(m_realCount, moving / static_cast<double>(m_realCount));
    }
    fitTiming(real);
    return m_base.variables(real);
}

void Planner::fitTiming(std::vector<double> &real) const
{
    // Into the interval bounds, then each stretch scaled onto its budget (which may carry an
    // interval a little past its bound again: the optimiser starts from there).
    for (std::size_t k = 0; k < real.size(); ++k)
        real[k] = std::clamp(real[k], intervalMin(k), std::max(intervalMin(k), intervalMax(k)));
    for (const Stretch &st : m_stretches) {
        double sum = 0.0;
        for (std::size_t k = st.first; k < st.last; ++k)
            sum += real[k];
        if (sum > 0.0)
            for (std::size_t k = st.first; k < st.last; ++k)
                real[k] *= st.budget / sum;
    }
}

std::optional<Candidate> Planner::solveFull(PolicyKind kind, const std::vector<double> &x0)
{
    std::optional<Candidate> best;
    auto consider = [&](const std::vector<double> &x, const std::string &algorithm) {
        Candidate c = candidate(m_base.intervals(x, m_n), kind, algorithm);
        if (better(c, best))
            best = std::move(c);
    };
    struct Attempt
    {
        nlopt::algorithm algorithm;
        const char *name;
        int evaluations;
    };
    // The restart begins where the motion needs time: each real interval in proportion to
    // the time its busiest cylinder needs at full speed. The last resort is NLopt's
    // augmented Lagrangian with L-BFGS steps, which treats the limits as penalties and so
    // moves differently from SQP from an infeasible start (MMA/CCSA were tried too: their
    // dual subproblem grows with the number of limits and took seconds here).
    const int budget = m_in.solver.maxEvaluations;
    const Attempt attempts[] = {
        {nlopt::LD_SLSQP, "SLSQP", budget},
        {nlopt::LD_SLSQP, "SLSQP (restarted)", budget},
        {nlopt::LD_AUGLAG, "AUGLAG+LBFGS", std::max(budget / 6, 100)},
    };
    std::vector<double> start = x0;
    for (const auto &attempt : attempts) {
        if (attempt.evaluations == 0)
            break;
        auto sp = fullProblem(kind, start);
        const auto out = detail::optimize(m_sys, sp, hooks(), attempt.algorithm,
                                          attempt.evaluations, m_in.solver.tolerance);
        if (out.cancelled || isCancelled()) {
            m_cancelled = true;
            return best;
        }
        consider(out.x, attempt.name);
        if (out.haveBest)
            consider(out.best, attempt.name);
        startRefining(); // what follows the first attempt refines it
        const bool converged = out.code > 0 && out.code != nlopt::MAXEVAL_REACHED;
        if ((best && best->verification.ok && converged) || m_probing)
            break;
        // Restart from the best feasible point so far, else from a different allocation.
        if (best && best->verification.ok)
            start = baseFromIntervals(best->h);
        else
            start = travelProportional(kind, x0);
    }
    return best;
}

std::vector<double> Planner::travelProportional(PolicyKind kind,
                                                const std::vector<double> &x0) const
{
    if (kind == PolicyKind::MinSpeed)
        return x0;
    std::vector<double> real = travelAtFullSpeed();
    const double sum = std::accumulate(real.begin(), real.end(), 0.0);
    if (!(sum > 0.0))
        return x0;
    // The start's own moving time, shared out the same way.
    double moving = 0.0;
    for (std::size_t v = 0; v < x0.size(); ++v)
        moving += m_base.columnSum(v) * x0[v];
    const double mean = moving / static_cast<double>(m_realCount);
    for (double &r : real)
        r = 0.5 * (r * moving / sum) + 0.5 * mean; // half-way to equal: no interval collapses
    fitTiming(real);
    return m_base.variables(real);
}

std::vector<double> Planner::travelAtFullSpeed() const
{
    std::vector<double> real(m_realCount, 0.0);
    for (std::size_t k = 0; k < m_realCount; ++k)
        for (int j = 0; j < kCylinders; ++j)
            real[k] = std::max(real[k], std::abs(m_in.viaPoints[k + 1][j] - m_in.viaPoints[k][j]) /
                                            m_in.limits.velocity[j]);
    return real;
}

std::vector<double> Planner::baseFromIntervals(const std::vector<double> &h) const
{
    if (!m_base.perInterval()) {
        std::vector<double> x;
        for (const auto &col : m_base.columns)
            x.push_back(h[col.front().first]);
        return x;
    }
    return m_layout.realIntervals(h);
}

double Planner::pieceWorst(std::size_t i) const
{
    double d[5], g = -1.0;
    for (int j = 0; j < kCylinders; ++j) {
        g = std::max(
            g, detail::limitValue(m_sys, {LimitConstraint::Velocity, j, i}, m_in.limits, 0.0, d));
        if (i >= 1)
            g = std::max(g, detail::limitValue(m_sys, {LimitConstraint::Acceleration, j, i},
                                               m_in.limits, 0.0, d));
        // The stroke's extremum (a quadratic's roots) only where its bound could be the largest.
        if (detail::positionBound(m_sys.piece(j, i), m_in.limits, 0.0) > g)
            g = std::max(g, detail::limitValue(m_sys, {LimitConstraint::Position, j, i},
                                               m_in.limits, 0.0, d));
    }
    return g;
}

bool Planner::newtonApplies(PolicyKind kind, std::size_t variables) const
{
    // Its step holds a column per stretch (H^-1 a_k): at most 4e6 numbers (32 MB), and solves
    // their Schur complement, dense: at most 500 stretches (500^3 / 3 flops). A session pinned
    // at every sample (a stretch per via point) goes to the windows.
    return m_in.solver.newton && (kind == PolicyKind::Fixed || kind == PolicyKind::Weighted) &&
           m_stretches.size() <= 500 &&
           static_cast<double>(m_stretches.size()) * static_cast<double>(variables) <= 4e6 &&
           std::none_of(m_in.timing.begin(), m_in.timing.end(),
                        [](const ViaPointTiming &t) { return t.bounded(); });
}

std::optional<Candidate> Planner::solve(PolicyKind kind, double total)
{
    m_stretches = stretchesFor(kind, total);
    const double holds = totalHold(m_in.timing);
    if (kind == PolicyKind::Equal)
        return candidate(equalIntervals(total - holds), kind, "none (equal intervals)");
    // Pins on every via point (a session's sampled signal) leave nothing to choose when the
    // virtual knots sit at their midpoints (eq. (9)): every real interval is its stretch.
    if (m_in.virtualKnots == VirtualKnots::Midpoint && m_stretches.size() == m_realCount &&
        std::all_of(m_stretches.begin(), m_stretches.end(),
                    [](const Stretch &st) { return st.last == st.first + 1; })) {
        std::vector<double> real(m_realCount);
        for (const Stretch &st : m_stretches)
            real[st.first] = st.budget;
        return candidate(m_layout.knotIntervals(real), kind, "none (every interval pinned)");
    }
    if (kind == PolicyKind::MinSpeed)
        m_caps = minSpeedCaps(m_in);
    // The moving time to start from: T less the holds, or for the policies without a given T a
    // feasible-looking start (the stretches then rescale the pinned part).
    const double moving = kind == PolicyKind::Fixed ? total - holds : startingTotalTime(kind);
    if (kind != PolicyKind::Fixed)
        total = moving + holds;
    const auto x0 = initialVariables(kind, moving);
    const bool windowed = static_cast<int>(x0.size()) > std::max(m_in.solver.windowThreshold, 2);
    std::optional<Candidate> best;
    // A probe of the shortest-time search (where time scaling does not apply: pins, interval
    // bounds, moving ends) that Newton's method answered "no" is not asked again of the
    // windows: on the scripts measured they never found a plan it did not, at 3 times the cost.
    bool answered = false;
    // The whole problem's optimum in O(n) per step; when it does not converge, the windows
    // (with its best plan that keeps the limits, if it had one, as a rival).
    auto runNewton = [&](std::vector<double> start, NewtonRun run) {
        m_newton = true;
        bool settled = false;
        auto plan = solveNewton(kind, total, std::move(start), settled, run);
        m_newton = false;
        m_sweepShare = 0.0;
        if (m_cancelled)
            return;
        if (plan && plan->verification.ok && better(*plan, best))
            best = std::move(plan);
        // Settled and verified, or a probe's answer either way.
        answered = m_probing || (settled && best);
    };
    const bool newton = windowed && newtonApplies(kind, x0.size());
    if (newton)
        runNewton(travelProportional(kind, x0), NewtonRun::Plain);
    if (m_cancelled)
        return best;
    // Where scaling time keeps the limits (fixed, not a probe) and no plan was found, the
    // shortest-time shape (shortestShape()) scaled to T keeps them for any T from its own time
    // on: the objective from there, so that every time the search reports plans. For a long
    // script right after Newton's method, for a short one after SLSQP and its fallbacks.
    auto fromShortest = [&] {
        if (m_probing || !timeScalingApplies(kind) || (best && best->verification.ok))
            return;
        double shortestTotal = 0.0;
        const auto shape = shortestShape(shortestTotal);
        if (!shape || total < shortestTotal)
            return;
        std::vector<double> start = *shape;
        for (double &v : start)
            v *= moving;
        runNewton(std::move(start), NewtonRun::FromFeasible);
    };
    if (newton)
        fromShortest();
    if (m_cancelled)
        return best;
    if (!answered) {
        auto other = windowed ? solveWindowed(kind, total, x0) : solveFull(kind, x0);
        if (m_cancelled)
            return best;
        if (other && better(*other, best))
            best = std::move(other);
    }
    // Windows that each keep their own share of time cannot always climb out of an
    // infeasible start. Then start where the motion needs time, and for problems the dense
    // solver still handles in seconds, solve the whole problem at once.
    // (A probe of a search tries the second start too, but not the dense solve: it would cost
    // seconds on every infeasible probe.)
    if (windowed && !answered && !(best && best->verification.ok)) {
        auto again = solveWindowed(kind, total, travelProportional(kind, x0));
        if (m_cancelled)
            return best;
        if (again && better(*again, best))
            best = std::move(again);
        if (!m_probing && !(best && best->verification.ok) && x0.size() <= 400) {
            auto full = solveFull(kind, x0);
            if (m_cancelled)
                return best;
            if (full && better(*full, best))
                best = std::move(full);
        }
    }
    // The whole problem at once, for a short script, found no plan either.
    if (!windowed && !answered) {
        fromShortest();
        if (m_cancelled)
            return best;
    }
    // The start itself is a candidate: the result is never worse than where it began
    // (for Fixed that is the equal-interval baseline).
    Candidate start = candidate(m_base.intervals(x0, m_n), kind, "none (starting point)");
    if (start.verification.ok &&
        (!best || !best->verification.ok || start.objective < best->objective))
        best = std::move(start);
    return best;
}

} // namespace bs::planner::detail
