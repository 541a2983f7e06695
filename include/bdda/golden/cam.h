// CAM side of the contract (§1): a curve cut into points at a fixed parameter step du.
#pragma once

#include <vector>

#include "bdda/golden/nurbs.h"
#include "bdda/golden/types.h"

namespace bdda {

// u0 = u_min; u(m) = u(m-1) + du accumulated in double while u(m) < u_max (both measured on the
// normalised parameter [0, 1]); the last parameter is exactly u_max. Throws ValidationError for du
// outside (0, 1).
std::vector<double> cam_parameters(const NurbsCurve& curve, double du);

// mm -> BLU: times 1000, rounded half away from zero.
Point to_blu(const Eigen::Vector3d& mm);
// Rounds one coordinate given in BLU (um) half away from zero; throws ValidationError past int32.
std::int32_t round_blu(double um);

// Paper Fig. 7: distance (um) from C((u(m-1)+u(m))/2) to the line through C(u(m-1)), C(u(m)),
// on the unrounded curve; one value per segment m = 1..M.
std::vector<double> segment_chord_errors(const NurbsCurve& curve, const std::vector<double>& us);

// Distance from point p to the line through a and b (to a itself when a == b).
double distance_to_line(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                        const Eigen::Vector3d& b);

}  // namespace bdda
