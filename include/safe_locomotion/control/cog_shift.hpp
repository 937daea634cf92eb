// The COG shift of the foothold ascertainment balancer (paper Eq. 1): in a quasi-static motion the
// COG is the ZMP, so to carry a reference force f_ref on the swing sole the COG moves toward it.
// ROS-free.
#pragma once

#include <Eigen/Core>

namespace safe_locomotion::control {

/// Eq. 1, in x and y: x_G + dx_G = (x_G (M g - f_ref) + x_swg f_ref) / (M g).
/// `cog` x_G and `swing` x_swg are horizontal positions [m], `reference_force` f_ref [N] (>= 0),
/// `mass` M [kg] and `gravity` g [m/s^2] > 0. Returns the shifted COG x_G + dx_G [m].
Eigen::Vector2d shiftedCog(const Eigen::Vector2d& cog, const Eigen::Vector2d& swing, double reference_force, double mass,
                           double gravity);

/// The shift dx_G of Eq. 1 alone [m].
Eigen::Vector2d cogShift(const Eigen::Vector2d& cog, const Eigen::Vector2d& swing, double reference_force, double mass,
                         double gravity);

/// Where the support sole's centre of pressure lies when the swing sole carries `force` [N] at
/// `swing` and the COG is at `cog` (quasi-static moment balance about the ground):
/// p = (M g x_G - F x_swg) / (M g - F) [m]. With the COG of Eq. 1 and F = f_ref it is the COG before
/// the shift, i.e. the support sole's origin. Requires F < M g.
Eigen::Vector2d supportCentreOfPressure(const Eigen::Vector2d& cog, const Eigen::Vector2d& swing, double force,
                                        double mass, double gravity);

}  // namespace safe_locomotion::control
