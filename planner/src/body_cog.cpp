// The estimated centre of gravity of the paper's section 5: the limbs' centres of eq. (24) and
// their weighted sum, eq. (25), with the weights normalised (docs/recording-format.md, "Import").
#include "planner/body_cog.h"

#include <cmath>

namespace bs::planner {

namespace {

const Eigen::Vector3d &joint(const BodyFrame &frame, Joint which)
{
    return frame.joints[static_cast<std::size_t>(which)];
}

//! A point `fraction` of the way from `from` to `to`: eq. (24)'s G_a + f (G_b - G_a).
Eigen::Vector3d between(const Eigen::Vector3d &from, const Eigen::Vector3d &to, double fraction)
{
    return from + fraction * (to - from);
}

} // namespace

bool LimbWeights::valid() const
{
    double sum = 0.0;
    for (const double m : mu) {
        if (!std::isfinite(m) || m < 0.0)
            return false;
        sum += m;
    }
    return std::isfinite(sum) && sum > 0.0;
}

std::array<double, kLimbs> LimbWeights::normalised() const
{
    double sum = 0.0;
    for (const double m : mu)
        sum += m;
    std::array<double, kLimbs> share{};
    for (int i = 0; i < kLimbs; ++i)
        share[i] = mu[i] / sum;
    return share;
}

std::array<Eigen::Vector3d, kLimbs> limbCentres(const BodyFrame &frame,
                                                const SegmentFractions &fractions)
{
    // eq. (24): thigh = hip + f_thigh (knee - hip), calf = knee + f_calf (ankle - knee).
    return {
        between(joint(frame, Joint::LeftHip), joint(frame, Joint::LeftKnee), fractions.thigh),
        between(joint(frame, Joint::RightHip), joint(frame, Joint::RightKnee), fractions.thigh),
        between(joint(frame, Joint::LeftKnee), joint(frame, Joint::LeftAnkle), fractions.calf),
        between(joint(frame, Joint::RightKnee), joint(frame, Joint::RightAnkle), fractions.calf),
    };
}

Eigen::Vector3d centreOfGravity(const BodyFrame &frame, const SegmentFractions &fractions,
                                const LimbWeights &weights)
{
    // eq. (25): q = sum_i mu_i G_i, with sum_i mu_i = 1.
    const std::array<Eigen::Vector3d, kLimbs> centres = limbCentres(frame, fractions);
    const std::array<double, kLimbs> mu = weights.normalised();
    Eigen::Vector3d q = Eigen::Vector3d::Zero();
    for (int i = 0; i < kLimbs; ++i)
        q += mu[i] * centres[i];
    return q;
}

} // namespace bs::planner
