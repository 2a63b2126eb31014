// Field-by-field comparison of two projects, naming the first difference for QVERIFY2.
#pragma once

#include "model/project.h"

#include <QString>

namespace bs::test {

inline QString firstDifference(const Project &a, const Project &b)
{
    const planner::Geometry &ga = a.platform.geometry;
    const planner::Geometry &gb = b.platform.geometry;
    const planner::Limits &la = a.platform.limits;
    const planner::Limits &lb = b.platform.limits;
    if (a.name != b.name)
        return QStringLiteral("name");
    if (a.platform.preset != b.platform.preset)
        return QStringLiteral("platform.preset");
    if (ga.baseJoints != gb.baseJoints)
        return QStringLiteral("platform.base_joints_mm");
    if (ga.platformJoints != gb.platformJoints)
        return QStringLiteral("platform.platform_joints_mm");
    if (ga.homeHeight != gb.homeHeight)
        return QStringLiteral("platform.home_height_mm");
    if (la.strokeMin != lb.strokeMin || la.strokeMax != lb.strokeMax)
        return QStringLiteral("platform.stroke_mm");
    if (la.velocity != lb.velocity)
        return QStringLiteral("platform.velocity_limit_mm_s");
    if (la.acceleration != lb.acceleration)
        return QStringLiteral("platform.acceleration_limit_mm_s2");
    if (la.minSpeed != lb.minSpeed)
        return QStringLiteral("platform.min_speed_mm_s");
    if (a.space != b.space)
        return QStringLiteral("via point space");
    if (a.viaPoints != b.viaPoints)
        return QStringLiteral("via points");
    if (a.boundary.startVelocity != b.boundary.startVelocity ||
        a.boundary.endVelocity != b.boundary.endVelocity ||
        a.boundary.startAcceleration != b.boundary.startAcceleration ||
        a.boundary.endAcceleration != b.boundary.endAcceleration)
        return QStringLiteral("boundary");
    if (a.policy.kind != b.policy.kind || a.policy.totalTime != b.policy.totalTime ||
        a.policy.timeWeight != b.policy.timeWeight || a.policy.jerkWeight != b.policy.jerkWeight)
        return QStringLiteral("time_policy");
    if (a.virtualKnots != b.virtualKnots)
        return QStringLiteral("virtual_knots");
    if (a.scene != b.scene)
        return QStringLiteral("scene");
    if (a.extra != b.extra)
        return QStringLiteral("extra keys");
    return {};
}

} // namespace bs::test
