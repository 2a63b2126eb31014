#include "planner/types.h"

namespace bs::planner {

const char *toString(PolicyKind kind)
{
    switch (kind) {
    case PolicyKind::Fixed:
        return "fixed";
    case PolicyKind::Weighted:
        return "weighted";
    case PolicyKind::MinSpeed:
        return "min_speed";
    case PolicyKind::Equal:
        return "equal";
    }
    return "?";
}

bool policyFromString(const std::string &text, PolicyKind &kind)
{
    for (PolicyKind k :
         {PolicyKind::Fixed, PolicyKind::Weighted, PolicyKind::MinSpeed, PolicyKind::Equal}) {
        if (text == toString(k)) {
            kind = k;
            return true;
        }
    }
    return false;
}

const char *toString(PlanStatus status)
{
    switch (status) {
    case PlanStatus::Ok:
        return "ok";
    case PlanStatus::Infeasible:
        return "infeasible";
    case PlanStatus::InputError:
        return "error";
    case PlanStatus::Cancelled:
        return "cancelled";
    }
    return "?";
}

const char *toString(Quantity quantity)
{
    switch (quantity) {
    case Quantity::Position:
        return "position";
    case Quantity::Velocity:
        return "velocity";
    case Quantity::Acceleration:
        return "acceleration";
    case Quantity::Interpolation:
        return "interpolation";
    case Quantity::Continuity:
        return "continuity";
    case Quantity::Boundary:
        return "boundary";
    case Quantity::Timing:
        return "timing";
    }
    return "?";
}

const char *toString(VirtualKnots knots)
{
    return knots == VirtualKnots::Midpoint ? "midpoint" : "optimized";
}

} // namespace bs::planner
