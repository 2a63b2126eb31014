// The trainee's estimated centre of gravity from the joints the IMUs give (the paper's section 5,
// eq. (24) and (25); issue 13; docs/recording-format.md and docs/assessment.md). Positions are in
// the platform's base axes (x forward, y left, z up) [mm]; the trunk tilt is roll about x and
// pitch about y [rad], as a workspace pose's.
#pragma once

#include <Eigen/Core>

#include <array>

namespace bs::planner {

//! The six joints a recording gives, in this order.
enum class Joint
{
    LeftHip,
    RightHip,
    LeftKnee,
    RightKnee,
    LeftAnkle,
    RightAnkle,
};
inline constexpr int kJoints = 6;

//! The four limbs of eq. (25), in this order (the order of LimbWeights::mu).
enum class Limb
{
    LeftThigh,
    RightThigh,
    LeftCalf,
    RightCalf,
};
inline constexpr int kLimbs = 4;

//! One instant of a recording: the joints' positions [mm] and the trunk's tilt [rad].
struct BodyFrame
{
    std::array<Eigen::Vector3d, kJoints> joints{};
    double trunkRoll = 0.0;  //!< [rad], about x: positive leans to the right (y towards z)
    double trunkPitch = 0.0; //!< [rad], about y: positive leans forwards (x towards -z)
};

//! Where a limb's centre of gravity lies between its joints, eq. (24): thigh = hip + thigh
//! (knee - hip), calf = knee + calf (ankle - knee).
struct SegmentFractions
{
    double thigh = 0.39;
    double calf = 0.42;
    bool operator==(const SegmentFractions &) const = default;
};
//! The paper's fractions (Vaughan et al., its ref. [16]).
inline constexpr SegmentFractions kPaperFractions{0.39, 0.42};
//! De Leva (1996), adjusted Zatsiorsky-Seluyanov parameters, male: thigh 0.4095 from the hip,
//! shank 0.4459 from the knee.
inline constexpr SegmentFractions kDeLevaFractions{0.4095, 0.4459};

//! The weights mu_i of eq. (25), one per Limb. Any non-negative values with a positive sum; they
//! are normalised to sum to 1, so that a body moving as one moves its centre of gravity by the
//! same amount. The default is de Leva's mass fractions (thigh 0.1416, shank 0.0433 of the body
//! mass), the same for both sides.
struct LimbWeights
{
    std::array<double, kLimbs> mu{0.1416, 0.1416, 0.0433, 0.0433};
    bool operator==(const LimbWeights &) const = default;
    //! mu / sum(mu). Precondition: valid().
    std::array<double, kLimbs> normalised() const;
    //! Every weight finite and >= 0, their sum > 0.
    bool valid() const;
};

//! The limbs' centres of gravity of eq. (24), in Limb order [mm].
std::array<Eigen::Vector3d, kLimbs> limbCentres(const BodyFrame &frame,
                                                const SegmentFractions &fractions);

//! The estimated centre of gravity of eq. (25): sum of the normalised mu_i times the limbs'
//! centres [mm]. Precondition: weights.valid().
Eigen::Vector3d centreOfGravity(const BodyFrame &frame, const SegmentFractions &fractions,
                                const LimbWeights &weights);

} // namespace bs::planner
