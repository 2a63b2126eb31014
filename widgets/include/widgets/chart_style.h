// The look the window's charts (PlanCharts) and the --report pages share: the cylinder and pose
// colours, the playhead, the limit, via-point and violation colours, and the tick steps. Qt GUI
// only (QColor), so that the report renders without widgets.
#pragma once

#include "planner/types.h"

#include <QColor>

#include <algorithm>
#include <array>
#include <cmath>

namespace bs::widgets::chart_style {

//! Okabe-Ito colours, cylinder 1 first: distinct in print and for common colour-vision
//! deficiencies.
inline const std::array<QColor, planner::kCylinders> kCylinderColours{
    QColor(0x00, 0x72, 0xB2), QColor(0xE6, 0x9F, 0x00), QColor(0x00, 0x9E, 0x73),
    QColor(0xCC, 0x79, 0xA7), QColor(0x56, 0xB4, 0xE9), QColor(0xD5, 0x5E, 0x00)};

//! The platform pose's x, y, z (and roll, pitch, yaw, in the same order): Paul Tol's indigo,
//! olive and a near-black, none of them a cylinder's colour, so that x is never read as L1.
inline const std::array<QColor, 3> kPoseColours{QColor(0x33, 0x22, 0x88), QColor(0x88, 0x88, 0x22),
                                                QColor(0x40, 0x40, 0x40)};
//! The clock's cursor (the playhead): solid, 2 px, with a handle; no curve or mark has it.
inline const QColor kPlayheadColour(139, 0, 0);

//! The velocity, acceleration and stroke limits (dashed lines).
inline const QColor kLimitColour(170, 20, 20);
//! Via points: thin vertical lines (on white: rgb(195, 195, 195)).
inline const QColor kViaPointColour(0, 0, 0, 60);
//! Virtual knots of the smoothed ends: dashed vertical lines.
inline const QColor kVirtualKnotColour(40, 90, 200, 150);
//! A stretch of an infeasible plan that breaks a limit: of this chart's quantity (strong), or of
//! another one (weak).
inline const QColor kViolationStrongColour(220, 30, 30, 70);
inline const QColor kViolationWeakColour(220, 30, 30, 28);
//! The word "infeasible" on a report and in the summary.
inline const QColor kInfeasibleColour(176, 0, 0);

//! A round tick step (1, 2 or 5 times a power of ten) giving about `ticks` intervals over `span`.
inline double tickStep(double span, double ticks)
{
    const double raw = span / ticks;
    if (!(raw > 0) || !std::isfinite(raw))
        return 1.0;
    const double decade = std::pow(10.0, std::floor(std::log10(raw)));
    const double m = raw / decade;
    return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * decade;
}

//! Decimals that show every multiple of `step` exactly ("%.Nf").
inline int tickDecimals(double step)
{
    return std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
}

//! About eight time ticks across a chart (window and report alike).
inline constexpr double kTimeTicks = 8.0;
//! About six value ticks up a chart.
inline constexpr double kValueTicks = 6.0;

} // namespace bs::widgets::chart_style
