// Momentum equation of the carrier, phase-weighted, coupling model A:
//   d(alpha U)/dt + div(alphaPhi U) - div(alpha tau)
//       = -alpha grad(p) + alpha g - F_pf/rho
// written in non-conservative form (the continuity residual is removed) so that
// a changing void fraction does not act as a momentum source.

fvVectorMatrix UEqn
(
    fvm::ddt(alphac, U) + fvm::div(alphaPhic, U)
  - fvm::Sp(fvc::ddt(alphac) + fvc::div(alphaPhic), U)
  + turbulence->divDevRhoReff(U)
);

// Momentum exchange with the particles: semi-implicit drag (coupling model A)
if (cloud.valid())
{
    UEqn -= cloud->SU(U);
}

UEqn.relax();

if (pimple.momentumPredictor())
{
    solve(UEqn == alphac*(g - fvc::grad(p)));
}
