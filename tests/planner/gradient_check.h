// Analytic gradients of the jerk (eq. (15)) and of the limit constraints (eq. (17)-(19))
// against central finite differences, through the very evaluation the optimiser uses.
// Shared by tst_gradient (fixed cases) and tst_properties (seeded random scripts).
#pragma once

#include "optimizer.h"
#include "planner/spline.h"
#include "spline_problem.h"

#include <QString>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace testing_support {

struct GradientCase
{
    bool optimizedKnots = false;
    bool movingEnds = false;
    bool region = false; //!< a window in the middle instead of the whole spline (needs >= 22 via)
    double timeWeight = 0.0;
    unsigned seed = 5;
};

//! Empty when every derivative matches, else what did not. `checked` counts constraint entries.
inline QString checkGradients(const std::vector<bs::planner::CylinderValues> &via,
                              const GradientCase &gc, int *checked = nullptr)
{
    using namespace bs::planner;
    using namespace bs::planner::detail;
    const int viaPoints = static_cast<int>(via.size());
    Boundary bc;
    if (gc.movingEnds) {
        for (int j = 0; j < kCylinders; ++j) {
            bc.startVelocity[j] = 5.0 * (j - 2);
            bc.endVelocity[j] = -3.0 * (j - 3);
            bc.startAcceleration[j] = 20.0 * (j % 3 - 1);
            bc.endAcceleration[j] = 15.0 * (j % 2);
        }
    }
    SplineSystem system(via, bc);
    const std::size_t n = system.pieceCount();
    std::mt19937 rng(gc.seed);
    std::uniform_real_distribution<double> dur(0.4, 1.6);
    std::vector<double> real(viaPoints - 1);
    for (double &r : real)
        r = dur(rng);

    Subproblem sp;
    sp.limits.velocity = uniform(60.0); // low limits: many constraints near or past the limit
    sp.limits.acceleration = uniform(150.0);
    sp.timeWeight = gc.timeWeight;
    sp.jerkWeight = 1.0;
    std::vector<double> x;
    if (gc.optimizedKnots) {
        const auto h = midpointKnotIntervals(real);
        for (std::size_t p = 0; p < n; ++p) {
            sp.columns.push_back({{p, 1.0}});
            x.push_back(h[p] * (0.8 + 0.1 * static_cast<double>((p * 7) % 5)));
        }
    } else {
        for (std::size_t k = 0; k < real.size(); ++k) {
            Direction d;
            if (real.size() == 1)
                d = {{0, 1.0 / 3}, {1, 1.0 / 3}, {2, 1.0 / 3}};
            else if (k == 0)
                d = {{0, 0.5}, {1, 0.5}};
            else if (k + 1 == real.size())
                d = {{n - 2, 0.5}, {n - 1, 0.5}};
            else
                d = {{k + 1, 1.0}};
            sp.columns.push_back(d);
            x.push_back(real[k]);
        }
    }
    // Every interval gets a value first: pieces no variable touches keep theirs.
    system.h() = midpointKnotIntervals(real);
    if (!system.solveAll())
        return "the spline system is singular";
    sp.first = 0;
    sp.last = n;
    if (gc.region && viaPoints >= 22) {
        // A window: variables 8..15, region with a margin of 4 knots.
        std::vector<Direction> cols(sp.columns.begin() + 8, sp.columns.begin() + 16);
        std::vector<double> xs(x.begin() + 8, x.begin() + 16);
        sp.columns = cols;
        x = xs;
        std::size_t lo = n, hi = 0;
        for (const auto &c : sp.columns)
            for (const auto &[p, w] : c) {
                lo = std::min(lo, p);
                hi = std::max(hi, p);
            }
        sp.first = lo - 4;
        sp.last = hi + 1 + 4;
    }
    const auto constraints = limitConstraints(sp.first, sp.last, n);
    Evaluation at, plus, minus;
    SplineSystem::Sensitivity sens;
    if (!evaluate(system, sp, constraints, x.data(), true, at, sens))
        return "evaluation failed";
    const std::size_t nv = x.size();
    int count = 0;
    for (std::size_t v = 0; v < nv; ++v) {
        const double step = 1e-6 * x[v];
        std::vector<double> xp = x, xm = x;
        xp[v] += step;
        xm[v] -= step;
        evaluate(system, sp, constraints, xp.data(), false, plus, sens);
        evaluate(system, sp, constraints, xm.data(), false, minus, sens);
        const double fd = (plus.objective - minus.objective) / (2.0 * step);
        // Central differences with a relative step of 1e-6: truncation ~1e-12 relative,
        // cancellation ~1e-16/1e-6 = 1e-10 relative to the objective; 1e-6 is a wide margin.
        const double scale = std::abs(at.objective) / x[v] + std::abs(at.gradient[v]);
        if (std::abs(fd - at.gradient[v]) > 1e-6 * scale)
            return QString("d objective / d x%1: analytic %2, finite differences %3")
                .arg(v)
                .arg(at.gradient[v], 0, 'g', 12)
                .arg(fd, 0, 'g', 12);
        for (std::size_t c = 0; c < constraints.size(); ++c) {
            // The velocity constraint is a max over branches (ends, extremum): skip the rare
            // point where the step crosses a switch of branch (the difference is not linear).
            const double g0 = at.values[c];
            const double fdg = (plus.values[c] - minus.values[c]) / (2.0 * step);
            const double curvature = plus.values[c] - g0 - (g0 - minus.values[c]);
            if (std::abs(curvature) > 1e-6 * (1.0 + std::abs(g0)))
                continue;
            const double ag = at.jacobian[c * nv + v];
            if (std::abs(fdg - ag) > 1e-5 * (std::abs(ag) + (1.0 + std::abs(g0)) / x[v]))
                return QString("constraint %1 (%2, cylinder %3, index %4) / x%5: analytic %6, "
                               "finite differences %7")
                    .arg(c)
                    .arg(constraints[c].kind == LimitConstraint::Velocity
                             ? "velocity"
                             : (constraints[c].kind == LimitConstraint::Position ? "position"
                                                                                 : "acceleration"))
                    .arg(constraints[c].cylinder + 1)
                    .arg(constraints[c].index)
                    .arg(v)
                    .arg(ag, 0, 'g', 12)
                    .arg(fdg, 0, 'g', 12);
            ++count;
        }
    }
    if (!gc.region) {
        // The adjoint gradient (SplineSystem::adjointGradient, for Newton's method) of the
        // objective plus a weighted sum of every piece's start velocity, which unlike the jerk
        // also depends on the virtual knots' positions (eq. (9)), against central differences.
        auto scalar = [&](const std::vector<double> &xv, SplineSystem::Partials *f) {
            auto &h = system.h();
            for (const auto &col : sp.columns)
                for (const auto &[piece, c] : col)
                    h[piece] = 0.0;
            for (std::size_t v = 0; v < nv; ++v)
                for (const auto &[piece, c] : sp.columns[v])
                    h[piece] += c * xv[v];
            if (!system.solveAll())
                return std::nan("");
            if (f) {
                for (int j = 0; j < kCylinders; ++j) {
                    f->q[j].assign(n + 1, 0.0);
                    f->m[j].assign(n + 1, 0.0);
                }
                f->h.assign(n, 0.0);
            }
            double value = 0.0, d[5];
            for (std::size_t i = 0; i < n; ++i) {
                value += sp.timeWeight * h[i];
                if (f)
                    f->h[i] += sp.timeWeight;
                for (int j = 0; j < kCylinders; ++j) {
                    const double weight = 1e3 * std::sin(static_cast<double>(i) + 7.0 * j);
                    double dv[5];
                    value += jerkTerm(system.piece(j, i), d) +
                             weight * velocityAtStart(system.piece(j, i), dv);
                    if (!f)
                        continue;
                    f->q[j][i] += d[0] + weight * dv[0];
                    f->q[j][i + 1] += d[1] + weight * dv[1];
                    f->m[j][i] += d[2] + weight * dv[2];
                    f->m[j][i + 1] += d[3] + weight * dv[3];
                    f->h[i] += d[4] + weight * dv[4];
                }
            }
            return value;
        };
        SplineSystem::Partials partials;
        const double value = scalar(x, &partials);
        std::vector<double> adjoint;
        if (!system.adjointGradient(partials, sp.columns, adjoint))
            return "the adjoint solve failed";
        for (std::size_t v = 0; v < nv; ++v) {
            const double step = 1e-6 * x[v];
            std::vector<double> xp = x, xm = x;
            xp[v] += step;
            xm[v] -= step;
            const double fd = (scalar(xp, nullptr) - scalar(xm, nullptr)) / (2.0 * step);
            // As for the objective above.
            const double scale = std::abs(value) / x[v] + std::abs(adjoint[v]);
            if (!(std::abs(fd - adjoint[v]) <= 1e-6 * scale))
                return QString("adjoint d f / d x%1: %2, finite differences %3")
                    .arg(v)
                    .arg(adjoint[v], 0, 'g', 12)
                    .arg(fd, 0, 'g', 12);
            ++count;
        }
    }
    if (checked)
        *checked = count;
    return {};
}

} // namespace testing_support
