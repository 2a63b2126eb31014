#include "planner/layout.h"

#include "planner/spline.h"

#include <algorithm>

namespace bs::planner {

KnotLayout::KnotLayout(std::size_t viaCount, const std::vector<ViaPointTiming> &timing)
    : m_viaCount(viaCount)
    , m_arrival(viaCount, 0)
{
    if (viaCount < 2)
        return;
    auto held = [&](std::size_t v) { return v < timing.size() && timing[v].hold > 0.0; };
    auto holdOf = [&](std::size_t v) { return held(v) ? timing[v].hold : 0.0; };
    auto push = [&](int via, bool fixed) {
        m_via.push_back(via);
        m_fixed.push_back(fixed);
        return m_via.size() - 1;
    };
    auto piece = [&](int hold, double length) {
        m_holdOf.push_back(hold);
        m_holdLength.push_back(length);
    };
    // The moves end at the held via points inside the motion.
    std::vector<std::size_t> ends{0};
    for (std::size_t v = 1; v + 1 < viaCount; ++v)
        if (held(v))
            ends.push_back(v);
    ends.push_back(viaCount - 1);

    if (held(0)) {
        push(0, true);
        piece(0, holdOf(0));
    }
    for (std::size_t m = 0; m + 1 < ends.size(); ++m) {
        Move move;
        move.firstVia = ends[m];
        move.lastVia = ends[m + 1];
        move.startsAtRest = m > 0 || held(0);
        move.endsAtRest = m + 2 < ends.size() || held(viaCount - 1);
        move.firstKnot = push(static_cast<int>(move.firstVia), true);
        const std::size_t startVirtual = push(-1, false);
        for (std::size_t v = move.firstVia + 1; v < move.lastVia; ++v)
            push(static_cast<int>(v), false);
        const std::size_t endVirtual = push(-1, false);
        move.lastKnot = push(static_cast<int>(move.lastVia), true);
        for (std::size_t p = move.firstKnot; p < move.lastKnot; ++p)
            piece(-1, 0.0);
        m_virtuals.push_back({startVirtual, move.firstKnot, move.firstKnot, true, m});
        m_virtuals.push_back({endVirtual, move.lastKnot - 1, move.lastKnot, false, m});
        m_moves.push_back(move);
        if (move.endsAtRest)
            piece(static_cast<int>(move.lastVia), holdOf(move.lastVia));
    }
    if (held(viaCount - 1))
        push(static_cast<int>(viaCount - 1), true);
    m_intervalOf.assign(pieceCount(), -1);
    for (const Move &move : m_moves) {
        const std::size_t r = move.realCount();
        for (std::size_t p = move.firstPiece(); p < move.lastKnot; ++p) {
            const std::size_t local = p - move.firstPiece();
            // The first and last real intervals are split by the virtual knots (eq. (9)); a
            // single interval holds both.
            std::size_t k = r == 1 ? 0 : (local <= 1 ? 0 : (local >= r ? r - 1 : local - 1));
            m_intervalOf[p] = static_cast<int>(move.firstVia + k);
        }
    }
    // A via point's arrival is the first of its knots.
    std::vector<bool> seen(viaCount, false);
    for (std::size_t k = 0; k < m_via.size(); ++k)
        if (m_via[k] >= 0 && !seen[static_cast<std::size_t>(m_via[k])]) {
            seen[static_cast<std::size_t>(m_via[k])] = true;
            m_arrival[static_cast<std::size_t>(m_via[k])] = k;
        }
}

std::size_t KnotLayout::moveOfInterval(std::size_t k) const
{
    for (std::size_t m = 0; m < m_moves.size(); ++m)
        if (k >= m_moves[m].firstVia && k < m_moves[m].lastVia)
            return m;
    return m_moves.empty() ? 0 : m_moves.size() - 1;
}

std::vector<double> KnotLayout::knotIntervals(const std::vector<double> &real) const
{
    std::vector<double> h(pieceCount(), 0.0);
    for (std::size_t p = 0; p < h.size(); ++p)
        h[p] = m_holdLength[p];
    for (const Move &move : m_moves) {
        const std::vector<double> part(real.begin() + static_cast<long>(move.firstVia),
                                       real.begin() + static_cast<long>(move.lastVia));
        const std::vector<double> split = midpointKnotIntervals(part);
        std::copy(split.begin(), split.end(), h.begin() + static_cast<long>(move.firstPiece()));
    }
    return h;
}

std::vector<double> KnotLayout::realIntervals(const std::vector<double> &h) const
{
    std::vector<double> real;
    real.reserve(m_viaCount > 0 ? m_viaCount - 1 : 0);
    for (const Move &move : m_moves) {
        const std::vector<double> part(h.begin() + static_cast<long>(move.firstPiece()),
                                       h.begin() + static_cast<long>(move.lastKnot));
        const std::vector<double> r = realIntervalsOf(part);
        real.insert(real.end(), r.begin(), r.end());
    }
    return real;
}

Boundary KnotLayout::moveBoundary(std::size_t m, const Boundary &motion) const
{
    Boundary b;
    const Move &move = m_moves[m];
    if (!move.startsAtRest) {
        b.startVelocity = motion.startVelocity;
        b.startAcceleration = motion.startAcceleration;
    }
    if (!move.endsAtRest) {
        b.endVelocity = motion.endVelocity;
        b.endAcceleration = motion.endAcceleration;
    }
    return b;
}

} // namespace bs::planner
