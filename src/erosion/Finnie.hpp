// Finnie's ductile cutting model for spheres (doc/physics.md section 2, seed eqs. 4-6).
// All formulas of the model live here; tests: tests/unit/erosion/FinnieTest.cpp.
#pragma once

#include <Eigen/Core>

namespace erosion {

//- f(alpha) for a sphere, alpha [rad] the angle between the approach velocity and
//  the wall surface (0 = grazing, pi/2 = normal), K = 1/mu with mu the
//  particle-wall friction coefficient:
//      f = 2/K [sin(2 alpha) - 7/K sin^2(alpha)]   if tan(alpha) <= K/7
//      f = 2/7 cos^2(alpha)                         otherwise
//  Written in mu (= 1/K) so that mu = 0 (K = inf) gives f = 0 without a division.
//  Throws erosion::Error if mu < 0 or alpha is outside [0, pi/2].
double finnieF(double alpha, double mu);

//- Angle [rad] between the approach velocity vRel (the particle's centre relative
//  to the wall, or its contact point: erosion::FinnieVelocity) and the wall surface with unit normal n pointing from the
//  wall towards the particle. A contact point that does not approach the wall
//  (vRel . n >= 0, e.g. a particle sliding onto the wall) gives 0.
double impactAngle(const Eigen::Vector3d& vRel, const Eigen::Vector3d& n);

//- E_Finnie = 1/4 (m v^2 / 2) f(alpha) [J]  (seed eq. 6); W_Finnie = E_Finnie / p.
double finnieEnergy(double mass, double speed, double alpha, double mu);

//- The same from the approach velocity vector and the wall normal.
double finnieEnergy
(
    double mass, const Eigen::Vector3d& vRel, const Eigen::Vector3d& n, double mu
);

} // namespace erosion
