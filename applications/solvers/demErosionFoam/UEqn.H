// Momentum equation of the carrier, phase-weighted (doc/physics.md 4.1):
//   d(alpha U)/dt + div(alphaPhi U) - div(alpha tau)
//       = -alpha grad(p) + alpha g - F_pf/rho    (coupling model A)
//       = -grad(p) + g - F_pf/rho                (coupling model B)
// written in non-conservative form (the continuity residual is removed) so that
// a changing void fraction does not act as a momentum source.

fvVectorMatrix UEqn
(
    fvm::ddt(alphac, U) + fvm::div(alphaPhic, U)
  - fvm::Sp(fvc::ddt(alphac) + fvc::div(alphaPhic), U)
  + turbulence->divDevRhoReff(U)
);

// Momentum exchange with the particles: semi-implicit drag (model A: the drag
// law's; model B: drag/alpha)
if (cloud.valid())
{
    UEqn -= cloud->SU(U);
}

UEqn.relax();

// The assembly evaluated the boundary conditions: a value that is not
// finite stops the run here, naming its patch and face
carrierChecks::finiteBoundary
(
    U, "on its boundary (after the momentum equation's assembly)"
);

if (pimple.momentumPredictor())
{
    if (couplingModelB)
    {
        solve(UEqn == g - fvc::grad(p));
    }
    else
    {
        solve(UEqn == alphac*(g - fvc::grad(p)));
    }
    carrierChecks::finite
    (
        U, carrierChecks::stage::solved, "after the momentum predictor"
    );
}
